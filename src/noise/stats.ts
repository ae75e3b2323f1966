import { fbm, fbmD, type Fbm } from './fbm';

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
  let sum = 0,
    squares = 0;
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
    const y = 1 - (2 * k + 1) / n,
      r = Math.sqrt(1 - y * y);
    points.set([r * Math.cos(turn * k), y, r * Math.sin(turn * k)], 3 * k);
  }
  return points;
}

/** How many equal shares of the surface `surfaceLevels` splits the heights into. */
export const LEVEL_SHARES = 16;

/** The heights of a noise over the unit sphere: at each sixteenth of its surface, and its extremes. */
export interface SurfaceHeights {
  /** The height below which 0, 1/16, …, all of the points lie, lowest first (the palettes' levels). */
  readonly levels: number[];
  /** The lowest and highest heights found: the points' extremes, each climbed to its peak (below). */
  readonly lowest: number;
  readonly highest: number;
}

/**
 * The planet's height at each sixteenth of its surface, lowest first: the values below which
 * 0, 1/16, …, all of `n` points spread evenly over the unit sphere (a Fibonacci spiral) lie.
 * The palettes colour by this share, not by the raw value, so sea level 0 is half sea and the
 * snow the highest few sixteenths, whatever the noise's range: ridged's [0, 1], Worley's
 * distances, Gabor's wide tails.
 *
 * The same points give the extremes that Amplitude is measured against (src/model/planet-heights.ts):
 * n points miss the true peaks (Simplex's by 12% at 512 points, Gabor's by 28% at 128), so where
 * there is a twin the 16 highest and 16 lowest points each climb the fractal's gradient along the
 * sphere to the peak or pit they stand on; without one (the GPU's values) they climb by the
 * caller's `search` (src/gpu/gpu-noise.ts: a compass search, a batch of points a step).
 */
export function surfaceHeights(
  s: Fbm | NoiseAt,
  n = 1024,
  { climbers = CLIMBERS, steps = CLIMB_STEPS, search }: { climbers?: number; steps?: number; search?: Search } = {},
): SurfaceHeights {
  const points = fibonacciSphere(n);
  const values = evaluate(s, points);
  const order = Array.from(values.keys()).sort((a, b) => values[a]! - values[b]!);
  const levels = Array.from(
    { length: LEVEL_SHARES + 1 },
    (_, i) => values[order[Math.min(n - 1, Math.round((i * (n - 1)) / LEVEL_SHARES))]!]!,
  );
  let lowest = levels[0]!,
    highest = levels[LEVEL_SHARES]!;
  const at = (k: number): [number, number, number] => [points[3 * k]!, points[3 * k + 1]!, points[3 * k + 2]!];
  const count = Math.min(climbers, n);
  if (typeof s !== 'function') {
    for (let i = 0; i < count; i++) {
      lowest = Math.min(lowest, -climb((p) => negate(fbmD(p[0], p[1], p[2], s)), at(order[i]!), steps));
      highest = Math.max(
        highest,
        climb((p) => fbmD(p[0], p[1], p[2], s), at(order[n - 1 - i]!), steps),
      );
    }
  } else if (search && count > 0) {
    // No gradient (the user's GLSL, on the GPU): the caller's search. The lowest climb as -f.
    const chosen = [...order.slice(0, count), ...order.slice(n - count)];
    const signs = chosen.map((_, i) => (i < count ? -1 : 1));
    const best = search(
      chosen.map(at),
      chosen.map((k, i) => signs[i]! * values[k]!),
      signs,
    );
    for (let i = 0; i < best.length; i++) {
      if (signs[i]! < 0) lowest = Math.min(lowest, -best[i]!);
      else highest = Math.max(highest, best[i]!);
    }
  }
  return { levels, lowest, highest };
}

/** A search for extremes without a gradient: the highest sign × f each start (where sign × f is `value`) reaches. */
export type Search = (starts: [number, number, number][], value: number[], signs: number[]) => number[];

/** The palettes' levels alone. */
export const surfaceLevels = (s: Fbm | NoiseAt, n = 1024): number[] => surfaceHeights(s, n).levels;

/** How many of the highest (and of the lowest) points climb to their peak, and in how many steps at most, by default. */
const CLIMBERS = 16,
  CLIMB_STEPS = 24;
type Jet = [number, number, number, number];
const negate = (j: Jet): Jet => [-j[0], -j[1], -j[2], -j[3]];

/**
 * The highest value of f found from p on the unit sphere: steps along f's gradient within the
 * sphere's tangent plane, a step longer after each rise and half as long after a fall, until it
 * is shorter than 1e-4 radians or `steps` steps were tried.
 */
function climb(f: (p: [number, number, number]) => Jet, p: [number, number, number], steps: number): number {
  let here = f(p),
    step = 0.05;
  for (let i = 0; i < steps && step > 1e-4; i++) {
    const along = here[1] * p[0] + here[2] * p[1] + here[3] * p[2];
    const t = [here[1] - along * p[0], here[2] - along * p[1], here[3] - along * p[2]];
    const length = Math.hypot(t[0]!, t[1]!, t[2]!);
    if (length === 0) break;
    const q = p.map((c, a) => c + (step * t[a]!) / length);
    const r = Math.hypot(q[0]!, q[1]!, q[2]!);
    const next: [number, number, number] = [q[0]! / r, q[1]! / r, q[2]! / r];
    const there = f(next);
    if (there[0] > here[0]) {
      p = next;
      here = there;
      step *= 1.2;
    } else step *= 0.5;
  }
  return here[0];
}
