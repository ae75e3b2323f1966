// The cloud's shape as data: the lattice its noise repeats after, computed or baked alike
// (src/cloud/bake.ts bakes one period of it), and the layer's deck. Apart from the renderer, so
// what only needs the shape (which noise each object uses, the noise view) needs no GPU code.
import { tilePeriod, type Params } from './params';

/**
 * The basis over one period of its lattice at BAKE_TEXELS_PER_CELL texels a cell, in one
 * half-float channel, at most BAKE_MAX_SIZE a side: 192³ × 2 bytes = 13.5 MiB, twice that while a
 * re-bake is under way (27 MiB, within a phone's 32). The cloud's noise repeats after that period
 * either way, computed or baked, so the two are the same noise: the cloud's Period where set, else
 * BAKE_PERIOD (at frequency 1.2, every 27 units; the box is 2 across).
 */
export const BAKE_PERIOD = 32;
export const BAKE_TEXELS_PER_CELL = 6;
const BAKE_MAX_SIZE = 192;
/**
 * Gabor is always baked: its 27 cells of impulses cost a software renderer minutes at every
 * sample of a march. Over 8 cells (so 64³ texels) at 8 texels a cell (4 a cycle at F0 = 2), the
 * bake takes about a second there.
 */
const GABOR_BAKE_PERIOD = 8;
const GABOR_TEXELS_PER_CELL = 8;

/** The cloud's noise lattice: the cells it repeats after, and the bake's size a side. */
export function cloudLattice(values: Params['cloud']): { period: number; size: number } {
  const gabor = values.basis === 'gabor';
  const period = tilePeriod(values) || (gabor ? GABOR_BAKE_PERIOD : BAKE_PERIOD);
  return { period, size: Math.min(BAKE_MAX_SIZE, period * (gabor ? GABOR_TEXELS_PER_CELL : BAKE_TEXELS_PER_CELL)) };
}

/** The thinnest deck the layer keeps, whatever its top says. */
const MIN_THICKNESS = 0.01;

/**
 * The layer's deck as the march uses it, in planet radii: the controls' radii, the top at least
 * MIN_THICKNESS above the base. The terrain is not cleared: peaks above the base cut through the deck.
 */
export function layerShell(p: Params): { base: number; top: number } {
  const base = p.cloud.layerBase as number;
  return { base, top: Math.max(p.cloud.layerTop as number, base + MIN_THICKNESS) };
}
