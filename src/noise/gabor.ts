// Sparse Gabor convolution noise (Lagae, Lefebvre, Drettakis, Dutré 2009), the float64
// reference for src/shaders/noise/gabor.glsl. Same names, same order of operations.
// Each lattice cell holds a Poisson number of impulses (mean `impulses`) at random positions with
// random weights in [-1, 1]; the noise is the sum over the 27 cells around p of each impulse's
// kernel exp(-π a² |d|²) cos(2π F0 ω·d): a Gaussian of bandwidth a times a cosine of frequency F0
// along ω. So its power spectrum is a pair of Gaussians at ±F0 ω, of width a: a band.
import { integerHashBits, latticeBits } from './hash';

export interface GaborOptions {
  /** F0: the kernel's cosine frequency, in cycles per lattice unit. */
  frequency?: number;
  /** ω's angle in the xy plane, in radians (anisotropic only). */
  orientation?: number;
  /** a: the Gaussian's bandwidth, per lattice unit; at least 1.5, so one ring of cells holds the kernel. */
  bandwidth?: number;
  /** The mean number of impulses per cell, 1 to MAX_IMPULSES. */
  impulses?: number;
  /** A random ω per impulse (a ring of frequencies), or ω from the orientation (one direction). */
  isotropic?: boolean;
  seed?: number;
  period?: number;
}
type Jet = [number, number, number, number];

/** Isotropic: a random ω per impulse; anisotropic: ω from the orientation. */
export const GABOR_DIRECTIONS = ['isotropic', 'anisotropic'] as const;
export type GaborDirections = (typeof GABOR_DIRECTIONS)[number];

/** Poisson counts are cut at this many impulses a cell (at a mean of 16, past the 99.99th percentile). */
export const MAX_IMPULSES = 32;
/** An odd step between the counter's hash inputs. */
const STRIDE = 0x27d4eb2d;
export const GABOR_DEFAULTS = { frequency: 2, orientation: 0, bandwidth: 2, impulses: 8, isotropic: true } as const;

/** The options with every absent (or undefined) one at its default. */
function settings(o: GaborOptions): Required<Omit<GaborOptions, 'seed' | 'period'>> {
  const pick = <K extends keyof typeof GABOR_DEFAULTS>(k: K) =>
    (o[k] ?? GABOR_DEFAULTS[k]) as (typeof GABOR_DEFAULTS)[K] extends boolean ? boolean : number;
  return {
    frequency: pick('frequency'),
    orientation: pick('orientation'),
    bandwidth: pick('bandwidth'),
    impulses: pick('impulses'),
    isotropic: pick('isotropic'),
  };
}

/** cos(2π c), exactly as the GLSL computes it from cos(π t) on [0, 1]. */
const cos2pi = (c: number): number => {
  const u = 2 * (c - Math.floor(c));
  return Math.cos(Math.PI * (u <= 1 ? u : 2 - u));
};

/**
 * The sum's scale: its standard deviation is sqrt(λ E[w²] ∫g²), with E[w²] = 1/3 for weights
 * uniform in [-1, 1] and ∫g² = (1 + exp(-2π F0² / a²)) / (4√2 a³); three of them map to about ±1.
 */
export function gaborScale(o: GaborOptions = {}): number {
  const { frequency: f, bandwidth: a, impulses: l } = settings(o);
  const energy = (1 + Math.exp((-2 * Math.PI * f * f) / (a * a))) / (4 * Math.SQRT2 * a * a * a);
  return 3 * Math.sqrt((l / 3) * energy);
}

/** The threshold of Knuth's Poisson draw, e^-λ, in float32: the GPU takes this very number. */
export const poissonThreshold = (impulses: number): number => Math.fround(Math.exp(-impulses));

/** What gabor.glsl takes besides F0 and a, computed once here: e^-λ, the scale, and ω. */
export function gaborShaderValues(o: GaborOptions = {}): {
  threshold: number;
  scale: number;
  direction: [number, number, number];
} {
  const { frequency, bandwidth, impulses, orientation } = settings(o);
  return {
    threshold: poissonThreshold(impulses),
    scale: gaborScale({ frequency, bandwidth, impulses }),
    direction: [Math.cos(orientation), Math.sin(orientation), 0],
  };
}

/** Gabor noise and its analytic gradient: [n, dn/dx, dn/dy, dn/dz], n about ±1. */
export function gaborNoise3d(x: number, y: number, z: number, o: GaborOptions = {}): Jet {
  const { frequency, orientation, bandwidth, impulses, isotropic } = settings(o);
  const seed = o.seed ?? 0,
    period = o.period ?? 0;
  const threshold = poissonThreshold(impulses);
  const a2 = Math.PI * bandwidth * bandwidth;
  const fixed = [Math.fround(Math.cos(orientation)), Math.fround(Math.sin(orientation)), 0];
  const cx = Math.floor(x),
    cy = Math.floor(y),
    cz = Math.floor(z);
  const fx = x - cx,
    fy = y - cy,
    fz = z - cz;
  const out: Jet = [0, 0, 0, 0];
  for (let k = -1; k <= 1; k++) {
    for (let j = -1; j <= 1; j++) {
      for (let i = -1; i <= 1; i++) {
        // The cell's random numbers: its lattice bits plus a counter, hashed (a hash chained on
        // itself falls into short cycles).
        const base = latticeBits(cx + i, cy + j, cz + k, seed, period);
        let counter = 0;
        const next = (): number => integerHashBits((base + Math.imul(++counter, STRIDE)) | 0) / 2147483648;
        // Knuth: multiply uniforms until the product falls under e^-λ; the count is a Poisson draw.
        let product = Math.fround(next());
        for (let n = 0; n < MAX_IMPULSES && product > threshold; n++) {
          const dx = fx - (i + Math.fround(next())),
            dy = fy - (j + Math.fround(next())),
            dz = fz - (k + Math.fround(next()));
          const w = 2 * Math.fround(next()) - 1;
          let wx = fixed[0]!,
            wy = fixed[1]!,
            wz = fixed[2]!;
          if (isotropic) {
            // A direction uniform on the sphere: its z uniform in [-1, 1], its azimuth in [0, 2π).
            const c = 2 * Math.fround(next()) - 1,
              phi = Math.fround(next());
            const r = Math.sqrt(Math.max(0, 1 - c * c));
            wx = r * cos2pi(phi);
            wy = r * cos2pi(phi - 0.25);
            wz = c;
          }
          const gauss = Math.exp(-a2 * (dx * dx + dy * dy + dz * dz));
          const phase = frequency * (wx * dx + wy * dy + wz * dz);
          const cs = cos2pi(phase),
            sn = cos2pi(phase - 0.25);
          const g = w * gauss;
          out[0] += g * cs;
          // d/dp of e^(-π a² d²) cos(2π F0 ω·d) = e^(..) (-2π a² d cos(..) - 2π F0 ω sin(..))
          out[1] += g * (-2 * a2 * dx * cs - 2 * Math.PI * frequency * wx * sn);
          out[2] += g * (-2 * a2 * dy * cs - 2 * Math.PI * frequency * wy * sn);
          out[3] += g * (-2 * a2 * dz * cs - 2 * Math.PI * frequency * wz * sn);
          product = Math.fround(product * Math.fround(next()));
        }
      }
    }
  }
  const scale = gaborScale({ frequency, bandwidth, impulses });
  return out.map((v) => v / scale) as Jet;
}

export function gaborNoise3(x: number, y: number, z: number, o: GaborOptions = {}): number {
  return gaborNoise3d(x, y, z, o)[0];
}
