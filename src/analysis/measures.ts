// The report card's six measures at once, on the values at a sampling plan's points. Pure
// functions: the report's worker runs them on the GPU's samples, the unit tests on the float64
// twins. Each measure has its own file; this one re-exports them and the plan, so that one import
// reaches the whole card.
import { band, type Band } from './band';
import { continuity, type Continuity } from './continuity';
import { isotropy, type Isotropy } from './isotropy';
import { lattice, type Lattice } from './lattice';
import { range, type Range } from './range';
import { SLICE, type Plan, type Settings, type Values } from './sampling-plan';
import { powerSpectrum2D } from './spectrum';
import { tiling, type Tiling } from './tiling';

export {
  BAND_CELLS,
  BASIS_PARTS,
  EDGE_POINTS,
  HALF,
  LATTICE_POINTS,
  LINE,
  LINES,
  MULTIPLES,
  NOISE_PARTS,
  RANGE_POINTS,
  SLICE,
  SLICE_CELLS,
  SLOPE_EXTENT,
  SLOPE_N,
  STEP,
  TILE_POINTS,
  basisSettings,
  plan,
  sliceCells,
  twinValues,
  type Part,
  type Plan,
  type Settings,
  type Values,
} from './sampling-plan';
export { HISTOGRAM_BINS, type Histograms } from './histograms';
export { band, continuity, isotropy, lattice, range, tiling };
export type { Band, Continuity, Isotropy, Lattice, Range, Tiling };
export type { LinePlot, Order } from './continuity';

export interface Measures {
  range: Range;
  continuity: Continuity;
  isotropy: Isotropy;
  band: Band;
  lattice: Lattice;
  tiling: Tiling | null;
}

/** Every measure, from the values at the plan's points. */
export function measure(s: Settings, p: Plan, v: Values): Measures {
  const slice = SLICE * SLICE;
  const spectra = [0, 1, 2].map((k) =>
    powerSpectrum2D(
      Float64Array.from({ length: slice }, (_, i) => v.slices[k * slice + i]!),
      SLICE,
    ),
  );
  return {
    range: range(v.range, s),
    continuity: continuity(v.lines),
    isotropy: isotropy(spectra),
    band: band(v.band, v.slope, s),
    lattice: lattice(v.lattice, v.elsewhere),
    tiling: p.shift ? tiling(v.tiles, 0, p.shift, v.edges, p.edges) : null,
  };
}
