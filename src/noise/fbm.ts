// Fractal sums, the reference for src/shaders/noise/fbm.glsl. Same names, same order; each sum
// is divided by the sum of its octave amplitudes, so its range is the basis's.
import { improvedNoise3, improvedNoise3d } from './perlin';
import { gaborNoise3, gaborNoise3d } from './gabor';
import { simplexNoise3, simplexNoise3d } from './simplex';
import { valueNoise3, valueNoise3d, type Interpolation } from './value';
import { worleyNoise3, worleyNoise3d, type WorleyDistance, type WorleyReturn } from './worley';

export const BASES = ['perlin', 'value', 'simplex', 'worley', 'gabor', 'custom'] as const;
/** The bases with a float64 twin here; 'custom' is the user's GLSL (src/custom), which only the GPU runs. */
export const TWIN_BASES: readonly string[] = ['perlin', 'value', 'simplex', 'worley', 'gabor'];
export const FRACTALS = ['fbm', 'ridged', 'turbulence'] as const;
/** The bases that can repeat with a period (a wrapped lattice); simplex's skewed lattice cannot.
 * 'custom' repeats when its author says so, with the object's Period. */
export const PERIODIC_BASES: readonly string[] = ['perlin', 'value', 'worley', 'gabor', 'custom'];
export type Basis = (typeof BASES)[number];
export type Fractal = (typeof FRACTALS)[number];
type Jet = [number, number, number, number];

export interface Fbm {
  octaves: number;
  persistence: number;
  lacunarity: number;
  frequency: number;
  basis?: Basis;
  interpolation?: Interpolation;
  fractal?: Fractal;
  warp?: number;
  seed?: number;
  /** Worley only: which distance, in which metric, and how far feature points leave their cells' centres. */
  worleyReturn?: WorleyReturn;
  distance?: WorleyDistance;
  jitter?: number;
  /** Gabor only: F0 (cycles per lattice cell), ω's angle (radians), the bandwidth a, impulses per cell, isotropic or not. */
  gaborFrequency?: number;
  orientation?: number;
  bandwidth?: number;
  impulses?: number;
  isotropic?: boolean;
  /** Lattice cells after which the noise repeats at the first octave's frequency (0 for none). Each
   * octave's frequency is then a whole multiple of the first's (octaveFrequency), so the whole sum
   * repeats every period / frequency along each axis. Simplex wraps its hashes but does not tile. */
  period?: number;
  /** Whether the octaves are whole multiples (default: when a period is set). The cloud's lattice
   * always wraps, for its bake, but its fractal tiles only when its Period is set. */
  tile?: boolean;
  /** Perlin's table, permutationTable(seed); the reference table when absent. */
  perm?: Uint8Array;
}

/** Each octave drifts its own way, finer ones faster, so animated fBm billows rather than slides. */
export function octaveDrift(i: number): [number, number, number] {
  const speed = 0.35 + 0.25 * i;
  return [Math.sin(1.7 * i + 0.3) * speed, Math.cos(2.3 * i + 0.1) * speed, Math.sin(0.9 * i + 1.3) * speed];
}

/**
 * Octave i's offset in its own lattice at `time`: the drift times time, or with a loop (> 0, in
 * the same units) a circle of the drift's speed that closes every `loop`, so the noise at time t
 * and t + loop is the same and nothing jumps. The circle leaves along the drift, as the line does.
 */
export function octaveOffset(i: number, time: number, loop = 0): [number, number, number] {
  const d = octaveDrift(i);
  if (!(loop > 0)) return [d[0] * time, d[1] * time, d[2] * time];
  const speed = Math.hypot(...d);
  const u = d.map((c) => c / speed);
  // The circle's other axis: perpendicular to the drift, level (no drift is straight up).
  const e = normalize([u[1]!, -u[0]!, 0]);
  const phase = (2 * Math.PI * (time - loop * Math.floor(time / loop))) / loop;
  const r = (speed * loop) / (2 * Math.PI);
  const a = r * Math.sin(phase),
    b = r * (1 - Math.cos(phase));
  return [a * u[0]! + b * e[0], a * u[1]! + b * e[1], a * u[2]! + b * e[2]];
}

/** The cloud layer's weather turns about the planet's axis against the ground at this rate
 * (radians per unit of noise time), all of it at once, so the systems keep their shape. */
export const LAYER_FLOW = 0.3;
/** How fast the layer's octaves drift within the flow, against the box's billowing: weather on a
 * planet's scale changes more slowly than it travels. */
export const LAYER_EVOLUTION = 0.25;

/** A looped angle: the nearest whole number of turns a loop (at least one), as the planet's spin
 * makes. The loop's phase, 0 to 2π. */
const loopPhase = (time: number, loop: number): number =>
  (2 * Math.PI * (time - loop * Math.floor(time / loop))) / loop;

/**
 * The cloud layer's flow at `time`: its angle about the planet's axis against the ground. With a
 * loop (> 0, in the same units), the nearest whole number of turns a loop, at least one.
 */
export function layerFlow(time: number, loop = 0): number {
  if (!(loop > 0)) return LAYER_FLOW * time;
  return Math.max(1, Math.round((LAYER_FLOW * loop) / (2 * Math.PI))) * loopPhase(time, loop);
}

/**
 * The cloud layer's octave i: its own drift angle about the planet's axis within the flow, at
 * `time`. It drifts along its lines of latitude at LAYER_EVOLUTION times octaveDrift's speed in its
 * own lattice cells, east and west in turn, so the sum changes as it goes as the box's does, and
 * fine octaves do not race through their cells. `cellsPerRadian`: the octave's cells along a radian of the layer's
 * equator (its radius times its frequency). With a loop, it swings out at that speed and back (a
 * sine closing every loop).
 */
export function octaveSpin(i: number, time: number, loop: number, cellsPerRadian: number): number {
  const rate = (LAYER_EVOLUTION * (i % 2 === 0 ? 1 : -1) * Math.hypot(...octaveDrift(i))) / cellsPerRadian;
  return loop > 0 ? (rate * loop * Math.sin(loopPhase(time, loop))) / (2 * Math.PI) : rate * time;
}

function normalize(v: [number, number, number]): [number, number, number] {
  const n = Math.hypot(...v);
  return [v[0] / n, v[1] / n, v[2] / n];
}

/**
 * Octave i's frequency. Without a period, frequency × lacunarity^i. With one, the multiple is
 * rounded to a whole number (at least 1), so each octave's lattice repeats a whole number of
 * times within the first octave's period, whatever the lacunarity.
 */
export function octaveFrequency(s: Pick<Fbm, 'frequency' | 'lacunarity' | 'period' | 'tile'>, i: number): number {
  const multiple = s.lacunarity ** i;
  return s.frequency * ((s.tile ?? !!s.period) ? Math.max(1, Math.floor(multiple + 0.5)) : multiple);
}

const gaborOf = (s: Fbm) => ({
  frequency: s.gaborFrequency,
  orientation: s.orientation,
  bandwidth: s.bandwidth,
  impulses: s.impulses,
  isotropic: s.isotropic,
  seed: s.seed,
  period: s.period,
});
const worleyOf = (s: Fbm) => ({
  return: s.worleyReturn,
  distance: s.distance,
  jitter: s.jitter,
  seed: s.seed,
  period: s.period,
});

function noTwin(s: Fbm): never {
  throw new RangeError(`the ${String(s.basis)} basis has no float64 twin: it runs on the GPU only (noiseLab.sample)`);
}

export function basisNoise3d(x: number, y: number, z: number, s: Fbm): Jet {
  if (s.basis === 'custom') noTwin(s);
  if (s.basis === 'value') return valueNoise3d(x, y, z, s.interpolation ?? 'quintic', s.seed ?? 0, s.period);
  if (s.basis === 'worley') return worleyNoise3d(x, y, z, worleyOf(s));
  if (s.basis === 'gabor') return gaborNoise3d(x, y, z, gaborOf(s));
  return s.basis === 'simplex' ? simplexNoise3d(x, y, z, s.perm, s.period) : improvedNoise3d(x, y, z, s.perm, s.period);
}

export function basisNoise3(x: number, y: number, z: number, s: Fbm): number {
  if (s.basis === 'custom') noTwin(s);
  if (s.basis === 'value') return valueNoise3(x, y, z, s.interpolation ?? 'quintic', s.seed ?? 0, s.period);
  if (s.basis === 'worley') return worleyNoise3(x, y, z, worleyOf(s));
  if (s.basis === 'gabor') return gaborNoise3(x, y, z, gaborOf(s));
  return s.basis === 'simplex' ? simplexNoise3(x, y, z, s.perm, s.period) : improvedNoise3(x, y, z, s.perm, s.period);
}

/** The basis's documented range (±1, its README and its GLSL's header), under the fractal: ridged and turbulence sum |n|-shaped octaves, [0, 1]. */
export function documentedRange(s: { fractal?: string }): [number, number] {
  return s.fractal === 'ridged' || s.fractal === 'turbulence' ? [0, 1] : [-1, 1];
}

export function shapeOctave(n: number, fractal: Fractal = 'fbm'): number {
  if (fractal === 'fbm') return n;
  const a = Math.abs(n);
  return fractal === 'turbulence' ? a : (1 - a) * (1 - a);
}

export function shapeOctaveD(n: Jet, fractal: Fractal = 'fbm'): Jet {
  if (fractal === 'fbm') return n;
  const sg = n[0] < 0 ? -1 : 1;
  const a = Math.abs(n[0]);
  if (fractal === 'turbulence') return [a, sg * n[1], sg * n[2], sg * n[3]];
  const k = -2 * (1 - a) * sg;
  return [(1 - a) * (1 - a), k * n[1], k * n[2], k * n[3]];
}

/** Each octave's offset in its lattice: none, or octaveOffset(i, time, loop) for moving noise. */
export type Offsets = readonly (readonly [number, number, number])[];

export function fbmSum(x: number, y: number, z: number, s: Fbm, offsets: Offsets = []): number {
  let sum = 0,
    norm = 0,
    amp = 1;
  for (let i = 0; i < s.octaves; i++) {
    const freq = octaveFrequency(s, i);
    const [dx, dy, dz] = offsets[i] ?? [0, 0, 0];
    sum += amp * shapeOctave(basisNoise3(x * freq + dx, y * freq + dy, z * freq + dz, s), s.fractal);
    norm += amp;
    amp *= s.persistence;
  }
  return sum / norm;
}

export function fbmSumD(x: number, y: number, z: number, s: Fbm): Jet {
  const sum: Jet = [0, 0, 0, 0];
  let norm = 0,
    amp = 1;
  for (let i = 0; i < s.octaves; i++) {
    const freq = octaveFrequency(s, i);
    const n = shapeOctaveD(basisNoise3d(x * freq, y * freq, z * freq, s), s.fractal);
    sum[0] += amp * n[0];
    for (let a = 1; a < 4; a++) sum[a]! += amp * n[a]! * freq;
    norm += amp;
    amp *= s.persistence;
  }
  return sum.map((v) => v / norm) as Jet;
}

/** The fractal sum at (x, y, z), domain-warped when s.warp is non-zero: f(p + k f(p)). */
export function fbm(x: number, y: number, z: number, s: Fbm, offsets: Offsets = []): number {
  const k = s.warp ?? 0;
  if (k !== 0) {
    const w = k * fbmSum(x, y, z, s, offsets);
    x += w;
    y += w;
    z += w;
  }
  return fbmSum(x, y, z, s, offsets);
}

/** fbm and its gradient (still). */
export function fbmD(x: number, y: number, z: number, s: Fbm): Jet {
  const k = s.warp ?? 0;
  if (k === 0) return fbmSumD(x, y, z, s);
  const w = fbmSumD(x, y, z, s);
  const f = fbmSumD(x + k * w[0], y + k * w[0], z + k * w[0], s);
  const dot = f[1] + f[2] + f[3];
  return [f[0], f[1] + k * w[1] * dot, f[2] + k * w[2] * dot, f[3] + k * w[3] * dot];
}
