// Where float32 breaks: the GPU's noise against its float64 twin at the same points, at |p| from
// 10⁰ to 10⁶ along a few directions. The twin takes each point as it is; the GPU takes it as
// float32 holds it, 2⁻²⁴|p| away at worst, and computes on from there. Where the noise repeats,
// the same points wrapped by its period first, where float32 holds them closely. Pure: the
// report's worker runs it, the unit tests too.
import { octaveFrequency, type Fbm } from '../noise/fbm';

type Settings = Omit<Fbm, 'perm'>;

/** The error the row holds the noise to. */
export const PRECISION_THRESHOLD = 1e-3;
/** |p| from 10⁰ to 10⁶, eight to a decade. */
export const RADII: readonly number[] = Array.from({ length: 49 }, (_, k) => 10 ** (k / 8));
/** Directions away from the axes and from each other, and points a radius around each. */
const DIRECTIONS = [
  [0.8, 0.5, 0.33],
  [-0.35, 0.9, 0.26],
  [0.2, -0.4, 0.89],
  [-0.7, -0.6, -0.39],
  [0.55, 0.1, -0.83],
  [-0.15, -0.95, 0.27],
].map((d) => d.map((c) => c / Math.hypot(...d)));
export const CLUSTER = 8;
/** Points a radius: each direction's, spread over a unit around it. */
export const PER_RADIUS = DIRECTIONS.length * CLUSTER;

/** The points, radius by radius, direction by direction, in float64 (the GPU rounds them). */
export function precisionPoints(): Float64Array {
  let s = 7;
  const r = (): number => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296 - 0.5;
  const out = new Float64Array(3 * RADII.length * PER_RADIUS);
  let o = 0;
  for (const radius of RADII)
    for (const d of DIRECTIONS)
      for (let i = 0; i < CLUSTER; i++) for (let a = 0; a < 3; a++) out[o++] = radius * d[a]! + r();
  return out;
}

/** The points wrapped into [0, shift) on each axis: where a periodic noise is the same. */
export function wrapPoints(points: Float64Array, shift: number): Float64Array {
  return points.map((c) => c - shift * Math.floor(c / shift));
}

/**
 * The size of the noise's gradient in units of its basis's: the octaves' frequencies, weighted as
 * the sum weights them. float32 rounds p to 2⁻²³|p|, and each octave multiplies that by its
 * frequency and its weight.
 */
export function gradientScale(s: Settings): number {
  let sum = 0,
    norm = 0,
    amp = 1;
  for (let i = 0; i < s.octaves; i++) {
    sum += amp * octaveFrequency(s, i);
    norm += amp;
    amp *= s.persistence;
  }
  return sum / norm;
}

export interface Precision {
  /** |p| of each radius, and the largest error of its points against the twin. */
  radii: number[];
  error: number[];
  /** The same points wrapped by the period (where the noise has one), or null. */
  wrapped: number[] | null;
  /** The largest |p| out to which every radius's error is under the threshold (0: not even the first). */
  holds: number;
  holdsWrapped: number | null;
  /** The error at |p| = 10⁴. */
  at1e4: number;
  /** Where float32's spacing alone, 2⁻²³|p| times the gradient's scale, reaches the threshold. */
  predicted: number;
}

function worst(gpu: ArrayLike<number>, twin: ArrayLike<number>): number[] {
  return RADII.map((_, k) => {
    let m = 0;
    for (let i = k * PER_RADIUS; i < (k + 1) * PER_RADIUS; i++) {
      const e = Math.abs(gpu[i]! - twin[i]!);
      // A NaN or an infinity is as wrong as a value can be.
      m = Math.max(m, Number.isFinite(e) ? e : Infinity);
    }
    return m;
  });
}

function holds(error: readonly number[]): number {
  const first = error.findIndex((e) => !(e < PRECISION_THRESHOLD));
  return first === 0 ? 0 : RADII[(first < 0 ? RADII.length : first) - 1]!;
}

/** The measure, from the GPU's values at the points (and at them wrapped) and the twin's at the points. */
export function precision(
  s: Settings,
  gpu: ArrayLike<number>,
  twin: ArrayLike<number>,
  wrappedGpu: ArrayLike<number> | null,
): Precision {
  const error = worst(gpu, twin);
  const wrapped = wrappedGpu ? worst(wrappedGpu, twin) : null;
  return {
    radii: [...RADII],
    error,
    wrapped,
    holds: holds(error),
    holdsWrapped: wrapped ? holds(wrapped) : null,
    at1e4: error[RADII.indexOf(1e4)]!,
    predicted: PRECISION_THRESHOLD / (2 ** -23 * gradientScale(s)),
  };
}
