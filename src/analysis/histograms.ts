// What the Range and Lattice rows share: the samples' mean and spread, and their pictures' histograms.
import { binCounts } from './spectrum';

/** Counts in `bins` equal bins from `lo` to `hi`, for each of `series`. */
export interface Histograms {
  lo: number;
  hi: number;
  counts: number[][];
}

export const HISTOGRAM_BINS = 32;

export function histograms(series: ArrayLike<number>[], lo: number, hi: number): Histograms {
  return { lo, hi, counts: series.map((v) => binCounts(v, lo, hi, HISTOGRAM_BINS)) };
}

/** The smallest and largest value over all of `series`: one set of bins for them all. */
export function extremes(series: ArrayLike<number>[]): [number, number] {
  let lo = Infinity,
    hi = -Infinity;
  for (const v of series) for (let i = 0; i < v.length; i++) (lo = Math.min(lo, v[i]!)), (hi = Math.max(hi, v[i]!));
  return [lo, hi];
}

export function std(v: ArrayLike<number>): { mean: number; std: number } {
  let m = 0;
  for (let i = 0; i < v.length; i++) m += v[i]!;
  m /= v.length;
  let q = 0;
  for (let i = 0; i < v.length; i++) q += (v[i]! - m) ** 2;
  return { mean: m, std: Math.sqrt(q / v.length) };
}
