// What "the planet's noise" and "the cloud's noise" are, in one place: the sampler, the noise
// view and the exports all ask here, so each shows exactly what the object's shaders compute.
import { cloudLattice } from './cloud-shape';
import { CLOUD_TIME_SCALE } from './clock';
import { octaveOffset } from '../noise/fbm';
import type { GlslNoise } from '../noise/glsl';
import { fbmOf, tilePeriod, type Params } from './params';

export const SOURCES = ['planet', 'cloud'] as const;
export type Source = (typeof SOURCES)[number];

/** An object's noise: what its GLSL is written from (the cloud's lattice always wraps, for its bake;
 * its offsets are its octaves' drift now, the planet has none). */
export type ObjectNoise = GlslNoise;

/** The object's code while its basis is custom, else none. */
export function codeOf(values: Record<string, unknown>): string | null {
  return values.basis === 'custom' ? (values.code as string) : null;
}

/** The object's noise at scene time `time` (seconds). */
export function objectNoise(params: Params, source: Source, time = 0): ObjectNoise {
  const values = params[source];
  const settings = fbmOf(values);
  const code = codeOf(values);
  if (source === 'planet')
    return {
      settings: { ...settings, tile: settings.period! > 0 },
      lattice: settings.period!,
      tile: settings.period! > 0,
      offsets: [],
      code,
    };
  const loop = (params.animation.loop as number) * CLOUD_TIME_SCALE;
  const offsets = Array.from({ length: values.octaves as number }, (_, i) =>
    octaveOffset(i, time * CLOUD_TIME_SCALE, loop),
  );
  const { period } = cloudLattice(values);
  const tile = tilePeriod(values) > 0;
  return { settings: { ...settings, period, tile }, lattice: period, tile, offsets, code };
}
