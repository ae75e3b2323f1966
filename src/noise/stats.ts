import { fbm, type Fbm } from './fbm';

/**
 * The mean and standard deviation of a fractal's values, from `n` points of a low-discrepancy
 * sequence (the R3 sequence) spread over 32 lattice cells of the first octave. The cloud
 * standardises its noise with them, so Coverage means the same share of the noise whatever the
 * basis, its return, metric and fractal, whose ranges differ (Worley's f2 in manhattan sits about
 * 1.1, its f2 − f1 about −0.6, Perlin's fBm about 0).
 */
export function fbmStats(s: Fbm | NoiseAt, n = 1024, frequency = (s as Fbm).frequency): { mean: number; std: number } {
  // R3: the additive recurrence with the inverse powers of the plastic number's cube analogue.
  const g = 1.2207440846057596;
  const a = [1 / g, 1 / g ** 2, 1 / g ** 3];
  const span = 32 / frequency;
  const points = new Float64Array(3 * n);
  for (let k = 1; k <= n; k++) for (let c = 0; c < 3; c++) points[3 * (k - 1) + c] = ((a[c]! * k) % 1) * span;
  let sum = 0, squares = 0;
  for (const v of evaluate(s, points)) {
    sum += v;
    squares += v * v;
  }
  const mean = sum / n;
  return { mean, std: Math.sqrt(Math.max(0, squares / n - mean * mean)) };
}

/** A fractal's values at x, y, z triples: where there is no twin (the custom basis), the GPU's. */
export type NoiseAt = (points: Float64Array) => Float32Array | Float64Array;

function evaluate(s: Fbm | NoiseAt, points: Float64Array): Float32Array | Float64Array {
  if (typeof s === 'function') return s(points);
  const out = new Float64Array(points.length / 3);
  for (let k = 0; k < out.length; k++) out[k] = fbm(points[3 * k]!, points[3 * k + 1]!, points[3 * k + 2]!, s);
  return out;
}

/** `n` points spread evenly over the unit sphere (a Fibonacci spiral), as x, y, z triples. */
export function fibonacciSphere(n: number): Float64Array {
  const points = new Float64Array(3 * n);
  const turn = Math.PI * (3 - Math.sqrt(5));
  for (let k = 0; k < n; k++) {
    const y = 1 - (2 * k + 1) / n, r = Math.sqrt(1 - y * y);
    points.set([r * Math.cos(turn * k), y, r * Math.sin(turn * k)], 3 * k);
  }
  return points;
}

/** How many equal shares of the surface `surfaceLevels` splits the heights into. */
export const LEVEL_SHARES = 16;

/**
 * The planet's height at each sixteenth of its surface, lowest first: the values below which
 * 0, 1/16, …, all of `n` points spread evenly over the unit sphere (a Fibonacci spiral) lie.
 * The palettes colour by this share, not by the raw value, so sea level 0 is half sea and the
 * snow the highest few sixteenths, whatever the noise's range: ridged's [0, 1], Worley's
 * distances, Gabor's wide tails.
 */
export function surfaceLevels(s: Fbm | NoiseAt, n = 1024): number[] {
  const heights = Float64Array.from(evaluate(s, fibonacciSphere(n))).sort();
  return Array.from({ length: LEVEL_SHARES + 1 }, (_, i) => heights[Math.min(n - 1, Math.round((i * (n - 1)) / LEVEL_SHARES))]!);
}
