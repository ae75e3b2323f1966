// The sampler's program (sample.frag) and how a request sets it up: the function and its
// options become defines (code paths) and uniforms, checked on the way with a clear error.
import * as THREE from 'three';
import { BASES, FRACTALS, type Basis, type Fractal, type Offsets } from '../noise/fbm';
import { INTERPOLATIONS, type Interpolation } from '../noise/value';
import { GABOR_DEFAULTS, MAX_IMPULSES, gaborShaderValues } from '../noise/gabor';
import { WORLEY_DISTANCES, WORLEY_RETURNS, type WorleyDistance, type WorleyReturn } from '../noise/worley';
import { MAX_OCTAVES } from '../noise/glsl';
import { CLIMATE_TABLE } from '../model/climate';
import { shaders } from '../shaders';
import { shaderMaterial, type TypedShaderMaterial } from './material';
import type { PermTextures } from './perm-texture';

export const SAMPLE_FUNCTIONS = [
  'perlin',
  'value',
  'value2',
  'fbm',
  'sineHash',
  'integerHash',
  'simplex',
  'worley',
  'gabor',
  'climate',
] as const;
export type SampleFunction = (typeof SAMPLE_FUNCTIONS)[number];

export interface SampleOptions {
  interpolation?: Interpolation;
  octaves?: number;
  persistence?: number;
  lacunarity?: number;
  frequency?: number;
  basis?: Basis;
  fractal?: Fractal;
  warp?: number;
  seed?: number;
  /** Worley: f1, f2 or f2-f1; euclidean, manhattan or chebyshev; jitter 0–1 (default 1). The
   * function 'worley' returns that distance itself (f1 the nearest feature point's, f2 the second
   * nearest's, f2-f1 their difference); as the basis of 'fbm' it is 2r - 1, as the fractals sum it. */
  return?: WorleyReturn;
  distance?: WorleyDistance;
  jitter?: number;
  /** Gabor: `frequency` is F0, the kernel's cosine frequency in cycles per unit; the orientation
   * in radians, the bandwidth a (1.5–4), impulses per cell (1–32), and isotropic or not. */
  orientation?: number;
  bandwidth?: number;
  impulses?: number;
  isotropic?: boolean;
  /** Gabor's F0 when it is the basis of 'fbm' (whose `frequency` is the fractal's). */
  gaborFrequency?: number;
  /** Lattice cells after which the noise repeats along each axis (1–256; 0 or absent for none): a
   * basis every `period`, a fractal every period / frequency (its octaves whole multiples). */
  period?: number;
  /** 'mediump' applies to the sine hash only: it is the function whose precision story matters. */
  precision?: 'highp' | 'mediump';
}

/** How a run lays out its lattice, and its timing lane (src/gpu/sample-timing.ts). */
export interface How {
  lattice: number;
  tile: boolean;
  offsets: Offsets;
  repeat?: number;
  lane?: number;
}

function sampleUniforms(perm: PermTextures) {
  return {
    uPoints: { value: null as THREE.DataTexture | null },
    ...perm.uniforms,
    uOctaves: { value: 1 },
    uRepeat: { value: 1 },
    uPersistence: { value: 0.5 },
    uLacunarity: { value: 2 },
    uFrequency: { value: 1 },
    uWarp: { value: 0 },
    uSeed: { value: 0 },
    uJitter: { value: 1 },
    uGaborFrequency: { value: GABOR_DEFAULTS.frequency as number },
    uGaborBandwidth: { value: GABOR_DEFAULTS.bandwidth as number },
    uGaborThreshold: { value: 0 },
    uGaborScale: { value: 1 },
    uGaborDirection: { value: new THREE.Vector3(1, 0, 0) },
    uOctaveOffset: { value: Array.from({ length: MAX_OCTAVES }, () => new THREE.Vector3()) },
    uClimate: { value: [...CLIMATE_TABLE] },
  };
}
export type SampleMaterial = TypedShaderMaterial<ReturnType<typeof sampleUniforms>>;

/** A sampler material reading Perlin's tables from `perm`; `mediump` for the sine hash's precision. */
export function sampleMaterial(perm: PermTextures, mediump: boolean): SampleMaterial {
  return shaderMaterial({
    name: mediump ? 'sample-mediump' : 'sample',
    glslVersion: THREE.GLSL3,
    vertexShader: shaders.sample.vertex,
    fragmentShader: shaders.sample.fragment,
    defines: mediump ? { MEDIUMP_HASH: '' } : {},
    uniforms: sampleUniforms(perm),
    depthTest: false,
    depthWrite: false,
    blending: THREE.NoBlending,
  });
}

function indexOf<T extends string>(list: readonly T[], value: T | undefined, fallback: T, what: string): number {
  const i = list.indexOf(value ?? fallback);
  if (i < 0)
    throw new RangeError(`sample: unknown ${what} ${JSON.stringify(value)}; expected one of ${list.join(', ')}`);
  return i;
}

/**
 * Set `material` up for `fn` under these options: its defines and uniforms. Returns the seed the
 * caller lays Perlin's tables out with (over `how.lattice`).
 */
export function applyOptions(material: SampleMaterial, fn: SampleFunction, options: SampleOptions, how: How): number {
  const { lattice: period, tile, repeat = 1 } = how;
  const u = material.uniforms;
  u.uOctaves.value = options.octaves ?? 8;
  u.uRepeat.value = Math.max(1, Math.trunc(repeat));
  u.uPersistence.value = options.persistence ?? 0.5;
  u.uLacunarity.value = options.lacunarity ?? 2;
  u.uFrequency.value = options.frequency ?? 1;
  const variant = {
    SAMPLE_FUNCTION: SAMPLE_FUNCTIONS.indexOf(fn),
    NOISE_BASIS: indexOf(BASES, options.basis, 'perlin', 'basis'),
    NOISE_INTERPOLATION: indexOf(INTERPOLATIONS, options.interpolation, 'quintic', 'interpolation'),
    NOISE_FRACTAL: indexOf(FRACTALS, options.fractal, 'fbm', 'fractal'),
    WORLEY_RETURN: indexOf(WORLEY_RETURNS, options.return, 'f1', 'return'),
    WORLEY_DISTANCE: indexOf(WORLEY_DISTANCES, options.distance, 'euclidean', 'distance'),
    NOISE_PERIOD: period || undefined,
    TILE_OCTAVES: tile ? '' : undefined,
    GABOR_DIRECTIONS: (options.isotropic ?? GABOR_DEFAULTS.isotropic) ? 0 : 1,
  };
  // F0 is `frequency` for the Gabor function itself, `gaborFrequency` under a fractal (whose own frequency that is).
  if (fn === 'gabor' || options.basis === 'gabor')
    setGabor(material, { ...options, frequency: fn === 'gabor' ? options.frequency : options.gaborFrequency });
  for (const [name, value] of Object.entries(variant)) {
    if (material.defines[name] !== value) {
      if (value === undefined) delete material.defines[name];
      else material.defines[name] = value;
      material.needsUpdate = true;
    }
  }
  u.uWarp.value = options.warp ?? 0;
  u.uOctaveOffset.value.forEach((o, i) => o.fromArray(how.offsets[i] ?? [0, 0, 0]));
  const jitter = options.jitter ?? 1;
  if (typeof jitter !== 'number' || !(jitter >= 0 && jitter <= 1))
    throw new RangeError(`sample: jitter must be a number from 0 to 1, not ${String(jitter)}`);
  u.uJitter.value = jitter;
  const seed = Math.trunc(options.seed ?? 0);
  u.uSeed.value = seed;
  return seed;
}

function setGabor(material: SampleMaterial, options: SampleOptions): void {
  const g = { ...GABOR_DEFAULTS, ...Object.fromEntries(Object.entries(options).filter(([, v]) => v !== undefined)) };
  const check = (name: string, v: unknown, lo: number, hi: number): number => {
    if (typeof v !== 'number' || !(v >= lo && v <= hi))
      throw new RangeError(`sample: gabor ${name} must be a number from ${lo} to ${hi}, not ${String(v)}`);
    return v;
  };
  const frequency = check('frequency', g.frequency, 0, 16),
    bandwidth = check('bandwidth', g.bandwidth, 1.5, 4);
  const impulses = check('impulses', g.impulses, 1, MAX_IMPULSES),
    orientation = check('orientation', g.orientation, -1e3, 1e3);
  const u = material.uniforms;
  u.uGaborFrequency.value = frequency;
  u.uGaborBandwidth.value = bandwidth;
  const { threshold, scale, direction } = gaborShaderValues({ frequency, bandwidth, impulses, orientation });
  u.uGaborThreshold.value = threshold;
  u.uGaborScale.value = scale;
  u.uGaborDirection.value.fromArray(direction);
}
