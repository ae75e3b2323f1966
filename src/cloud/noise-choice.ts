// Which noise the cloud's march reads: its baked 3D texture or the noise computed per sample.
import { PERIODIC_BASES } from '../noise/fbm';
import { tilePeriod, type Params } from '../model/params';

/**
 * Whether the march reads baked noise: possible (float targets, a basis that tiles), asked for,
 * and at a level that does not compute it (Ultra, Reference). Gabor is baked wherever it can be,
 * even for Reference: computed, it is too slow to march.
 */
export function readsBaked(controls: Params['cloud'], canBake: boolean, computed: boolean): boolean {
  if (!canBake) return false;
  if (controls.basis === 'gabor') return true;
  // The user's noise is baked only where they say it repeats.
  if (controls.basis === 'custom' && tilePeriod(controls) === 0) return false;
  return controls.noiseSource === 'baked' && !computed && PERIODIC_BASES.includes(controls.basis as string);
}

/**
 * The march's and the shadow map's noise defines: BAKED_NOISE (the bake's period) when it reads
 * the bake; BAKED_EROSION when the erosion is read from its bake too, which a computing level
 * skips (with Gabor baked there it is the basis that is too slow, not the erosion).
 */
export function noiseDefines(baked: boolean, computed: boolean, period: number): Record<string, unknown> {
  return { BAKED_NOISE: baked ? period : undefined, BAKED_EROSION: baked && !computed ? '' : undefined };
}
