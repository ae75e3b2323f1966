import { permutationTable } from './noise/perlin';
import { LEVEL_SHARES, surfaceLevels } from './noise/stats';
import { objectNoise } from './object-noise';
import { gpuNoise } from './custom/gpu';
import { NOISE_INPUTS } from './params';
import { timedIf } from './boot-timing';
import { all, type ParamStore, type Unsubscribe } from './store';

export { LEVEL_SHARES };

/**
 * `uHeightLevels` for the palettes (src/shaders/planet/levels.glsl): the object's height at each
 * sixteenth of the planet's surface, from its float64 twin (the custom basis: from the GPU). Measured when a frame first needs it
 * after a noise control changed, so a preset that sets ten controls measures once.
 */
export function paletteLevels(store: ParamStore, source: 'planet' | 'cloud'): { uniforms: { uHeightLevels: { readonly value: number[] } }; prepare: () => void; stop: Unsubscribe } {
  let levels: number[] | null = null;
  /** The last levels measured: what a custom basis shows until prepare() measures it. */
  let last: number[] = Array.from({ length: LEVEL_SHARES + 1 }, (_, i) => (2 * i) / LEVEL_SHARES - 1);
  const custom = (): boolean => store.params[source].basis === 'custom';
  let measured = false;
  // The first measurement is timed: it is part of the first frame.
  const measure = (): number[] => timedIf(!measured, `palette-levels-${source}`, () => ((measured = true), measureNow()));
  const measureNow = (): number[] => {
    const noise = objectNoise(store.params, source);
    const { settings } = noise;
    if (noise.code !== null) return surfaceLevels(gpuNoise(noise), 512);
    // Gabor's kernels cost twenty times a lattice noise's: fewer points keep a change within about 50 ms.
    return surfaceLevels({ ...settings, perm: permutationTable(settings.seed) }, settings.basis === 'gabor' ? 128 : 512);
  };
  const uniforms = {
    uHeightLevels: {
      get value(): number[] {
        // Read while three uploads uniforms: the GPU cannot be asked then, so a custom basis waits for prepare().
        if (levels === null && !custom()) last = levels = measure();
        return levels ?? last;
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
