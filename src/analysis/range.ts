// The Range row: the noise's values at random points, against the range its basis and fractal document.
import { documentedRange } from '../noise/fbm';
import { histograms, std, type Histograms } from './histograms';
import type { Settings } from './sampling-plan';

export interface Range {
  min: number;
  max: number;
  mean: number;
  std: number;
  /** The range the basis and fractal document, and the share of samples outside it. */
  documented: [number, number];
  outside: number;
  inside: boolean;
  /** The Range picture: the samples' histogram over the documented range and the samples' own, whichever is wider. */
  plot: Histograms;
}

export function range(v: ArrayLike<number>, s: Settings): Range {
  let min = Infinity,
    max = -Infinity,
    out = 0;
  const [lo, hi] = documentedRange(s);
  for (let i = 0; i < v.length; i++) {
    const x = v[i]!;
    if (x < min) min = x;
    if (x > max) max = x;
    if (x < lo || x > hi) out++;
  }
  const m = std(v);
  return {
    min,
    max,
    mean: m.mean,
    std: m.std,
    documented: [lo, hi],
    outside: out / v.length,
    inside: out === 0,
    plot: histograms([v], Math.min(lo, min), Math.max(hi, max)),
  };
}
