// The noise's public face: what the package (packages/noise) exports, in float64. Each basis by
// the name a user looks for, its seed and period as plain arguments, and the fractal over any
// basis; the modules beside this one hold the definitions, which the app uses directly.
import { fbm, fbmD, type Fbm, type Offsets } from './fbm';
import { gaborNoise3, gaborNoise3d, type GaborOptions } from './gabor';
import { improvedNoise3, improvedNoise3d, permutationTable } from './perlin';
import { simplexNoise3, simplexNoise3d } from './simplex';
import { valueNoise3, valueNoise3d, type Interpolation } from './value';
import { worleyNoise3, worleyNoise3d, type WorleyOptions } from './worley';

export {
  BASES,
  FRACTALS,
  documentedRange,
  octaveFrequency,
  type Basis,
  type Fbm,
  type Fractal,
  type Offsets,
} from './fbm';
export { GABOR_DEFAULTS, MAX_IMPULSES, type GaborOptions } from './gabor';
export { PERMUTATION, fade, improvedNoise3, permutationTable } from './perlin';
export { simplexNoise3 } from './simplex';
export { INTERPOLATIONS, valueNoise3, type Interpolation } from './value';
export {
  WORLEY_DISTANCES,
  WORLEY_RETURNS,
  worleyNoise3,
  type WorleyDistance,
  type WorleyOptions,
  type WorleyReturn,
} from './worley';

/** Perlin's tables by seed: a shuffle costs 256 random numbers, a sample a few dozen operations. */
const tables = new Map<number, Uint8Array>();
function table(seed: number): Uint8Array {
  let t = tables.get(seed);
  if (!t) tables.set(seed, (t = permutationTable(seed)));
  return t;
}

/** A basis whose seed picks Perlin's table (Improved Noise and simplex), as (x, y, z, seed?, period?). */
const seeded =
  <T>(f: (x: number, y: number, z: number, p: Uint8Array, period: number) => T) =>
  (x: number, y: number, z: number, seed = 0, period = 0): T =>
    f(x, y, z, table(seed), period);

/** Improved Noise (Perlin 2002), about −1 to 1; seed 0 is Perlin's own table; `period` cells, 0 for none. */
export const perlin = /* @__PURE__ */ seeded(improvedNoise3);

/** Value noise, −1 to 1: random values at the lattice points, blended by `interpolation`. */
export const value = (
  x: number,
  y: number,
  z: number,
  interpolation: Interpolation = 'quintic',
  seed = 0,
  period = 0,
): number => valueNoise3(x, y, z, interpolation, seed, period);

/** Simplex noise, about −1 to 1 (its hashes wrap at `period`, but it does not tile). */
export const simplex = /* @__PURE__ */ seeded(simplexNoise3);

/** Worley's cellular noise as 2r − 1, r the chosen distance (f1, f2 or f2 − f1) in lattice cells. */
export const worley = (x: number, y: number, z: number, options: WorleyOptions = {}): number =>
  worleyNoise3(x, y, z, options);

/** Gabor noise (Lagae et al. 2009), about −1 to 1: sparse convolution of Gabor kernels. */
export const gabor = (x: number, y: number, z: number, options: GaborOptions = {}): number =>
  gaborNoise3(x, y, z, options);

/** The settings of `fractal`: a basis (Perlin by default) and its octaves, without Perlin's table, which the seed makes. */
export type FractalSettings = Omit<Fbm, 'perm'>;

/**
 * fBm, ridged or turbulence over any basis, with domain warp and a period, as the app draws it:
 * the octaves' sum divided by the sum of their weights. `offsets` move each octave (the cloud's drift).
 */
export const fractal = (x: number, y: number, z: number, settings: FractalSettings, offsets: Offsets = []): number =>
  fbm(x, y, z, { ...settings, perm: table(settings.seed ?? 0) }, offsets);

/**
 * A value and its gradient, [f, df/dx, df/dy, df/dz], from the same arithmetic as the value: the
 * `…D` functions below. Where the gradient is undefined (ridged's fold at n = 0, turbulence's at
 * n = 0, Worley's cell borders where the nearest point changes) it is the one-sided gradient of
 * the side the point falls on, as the GLSL's is.
 */
export type ValueAndGradient = [number, number, number, number];

/** `perlin` with its analytic gradient. */
export const perlinD = /* @__PURE__ */ seeded<ValueAndGradient>(improvedNoise3d);

/** `value` with its analytic gradient (cubic's Catmull–Rom and cosine's included). */
export const valueD = (
  x: number,
  y: number,
  z: number,
  interpolation: Interpolation = 'quintic',
  seed = 0,
  period = 0,
): ValueAndGradient => valueNoise3d(x, y, z, interpolation, seed, period);

/** `simplex` with its analytic gradient. */
export const simplexD = /* @__PURE__ */ seeded<ValueAndGradient>(simplexNoise3d);

/** `worley` with its gradient: the chosen distance's, times 2. */
export const worleyD = (x: number, y: number, z: number, options: WorleyOptions = {}): ValueAndGradient =>
  worleyNoise3d(x, y, z, options);

/** `gabor` with its analytic gradient. */
export const gaborD = (x: number, y: number, z: number, options: GaborOptions = {}): ValueAndGradient =>
  gaborNoise3d(x, y, z, options);

/** `fractal` (without moving octaves) with its gradient, warp included: the chain rule through f(p + k f(p)). */
export const fractalD = (x: number, y: number, z: number, settings: FractalSettings): ValueAndGradient =>
  fbmD(x, y, z, { ...settings, perm: table(settings.seed ?? 0) });
