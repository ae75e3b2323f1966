import { permutationTable } from '../noise/perlin';
import { LEVEL_SHARES, surfaceHeights, type SurfaceHeights } from '../noise/stats';
import type { Fbm } from '../noise/fbm';
import { heightFrame, heightKind, type HeightRule } from '../model/planet-heights';
import { objectNoise } from '../model/object-noise';
import { compass, gpuNoise } from './gpu-noise';
import { NOISE_INPUTS } from '../model/params';
import { timedIf } from './boot-timing';
import { all, type ParamStore, type Unsubscribe } from '../model/store';

export { LEVEL_SHARES };

/** The object's heights on the sphere from its float64 twin, as the palettes and the planet measure them. */
export function twinHeights(settings: Omit<Fbm, 'perm'> & { seed?: number }): SurfaceHeights {
  // Gabor's kernels cost twenty times a lattice noise's: fewer points, and shorter climbs, keep a change within about 80 ms.
  const gabor = settings.basis === 'gabor';
  return surfaceHeights(
    { ...settings, perm: permutationTable(settings.seed ?? 0) },
    gabor ? 128 : 512,
    gabor ? { climbers: 8, steps: 8 } : {},
  );
}

/**
 * `uHeightLevels` for the palettes (src/shaders/planet/levels.glsl): the object's height at each
 * sixteenth of the planet's surface, from its float64 twin (the custom basis: from the GPU). Measured when a frame first needs it
 * after a noise control changed, so a preset that sets ten controls measures once. The same
 * measure gives the planet's `uHeightFrame` (planet.vert): Amplitude against the noise's reach.
 */
export function paletteLevels(
  store: ParamStore,
  source: 'planet' | 'cloud',
): {
  uniforms: { uHeightLevels: { readonly value: number[] }; uHeightFrame: { readonly value: number[] } };
  prepare: () => void;
  stop: Unsubscribe;
} {
  let levels: SurfaceHeights | null = null;
  /** The last levels measured: what a custom basis shows until prepare() measures it. */
  let last: SurfaceHeights = {
    levels: Array.from({ length: LEVEL_SHARES + 1 }, (_, i) => (2 * i) / LEVEL_SHARES - 1),
    lowest: -1,
    highest: 1,
  };
  const custom = (): boolean => store.params[source].basis === 'custom';
  let measured = false;
  // The first measurement is timed: it is part of the first frame.
  const measure = (): SurfaceHeights =>
    timedIf(!measured, `palette-levels-${source}`, () => ((measured = true), measureNow()));
  const measureNow = (): SurfaceHeights => {
    const noise = objectNoise(store.params, source);
    const { settings } = noise;
    if (noise.code !== null) {
      const gpu = gpuNoise(noise);
      return surfaceHeights(gpu, 512, { search: compass(gpu) });
    }
    return twinHeights(settings);
  };
  // Read while three uploads uniforms: the GPU cannot be asked then, so a custom basis waits for prepare().
  const current = (): SurfaceHeights => {
    if (levels === null && !custom()) last = levels = measure();
    return levels ?? last;
  };
  const frame = [0, 1];
  const uniforms = {
    uHeightLevels: {
      get value(): number[] {
        return current().levels;
      },
    },
    uHeightFrame: {
      get value(): number[] {
        const p = store.params[source];
        const { centre, scale } = heightFrame(
          current(),
          heightKind(p as { basis?: string; fractal?: string }),
          (p.heights ?? 'normalised') as HeightRule,
        );
        frame[0] = centre;
        frame[1] = scale;
        return frame;
      },
    },
  };
  /** Measure a custom basis on the GPU: call it before a frame is drawn, not during. */
  const prepare = (): void => {
    if (levels === null && custom()) last = levels = measure();
  };
  const stop = all(NOISE_INPUTS.map((k) => store.on(`${source}.${k}`, () => (levels = null))));
  return { uniforms, prepare, stop };
}
