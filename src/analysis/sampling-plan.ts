// Where the report card samples a noise, and the float64 twin's values there. The main thread
// sends these points to the GPU; the worker and the unit tests read the same points. Coordinates
// of the basis's points are in lattice cells (one octave, frequency 1).
import { fbm, type Fbm, type Offsets } from '../noise/fbm';
import { permutationTable } from '../noise/perlin';
import { precisionPoints, wrapPoints } from './precision';
import { slicePoints } from './slice';

/** The finest step of the lines across the walls (a power of two: exact in float32), and the
 * multiples of it the stencils use. Float32 rounding adds ~8·10⁻⁷/h² to a second difference:
 * at h = 1/64, 0.003, against second derivatives of order 10. */
export const STEP = 1 / 64;
export const MULTIPLES = [1, 2, 4] as const;
/** Points each side of the wall on a line: the line spans half a cell each way. */
export const HALF = 32;
export const LINE = 2 * HALF + 1;
export const LINES = 192;
/** The basis's three slices for its directions, on lattice planes: SLICE² samples over
 * SLICE_CELLS cells each. Over fewer cells a slice's few lattice values lean one way by chance
 * (16 cells: value noise up to 0.34; 32: 0.18). And its slice for the band, BAND_CELLS across at
 * 8 samples a cell, so that it resolves up to 4 cycles a cell. */
export const SLICE = 128;
export const SLICE_CELLS = 32;
/** Gabor's features are 1/F0 wide, not a cell: its slices are narrower, 4 samples a cycle at least. */
export const sliceCells = (s: Settings): number =>
  s.basis === 'gabor' ? Math.min(SLICE_CELLS, SLICE_CELLS / (s.gaborFrequency ?? 2)) : SLICE_CELLS;
const SLICE_PLANE = 5;
export const BAND_CELLS = 16;
const BAND_Z = 5.37;
export const LATTICE_POINTS = 1024;
export const RANGE_POINTS = 8192;
/** The noise's own slice for the slope, as the panel takes it: 2 units, what the planet sees. */
export const SLOPE_N = 128;
export const SLOPE_EXTENT = 2;
export const TILE_POINTS = 512;
/** Points along each of the two faces of a tile the Tiling picture draws. */
export const EDGE_POINTS = 64;

export type Settings = Omit<Fbm, 'perm'>;

/** A small LCG, so the same settings always sample the same points. */
function random(seed: number): () => number {
  let s = seed >>> 0;
  return () => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296;
}

/** The points of each measure: one octave of the basis at frequency 1 (the lines across the
 * walls, three slices, lattice points and points anywhere), and the noise as set (random points
 * for its range, its slice for the slope, and where a Period is set points and the same points a
 * period away along each axis). */
export interface Plan {
  lines: Float64Array;
  slices: Float64Array;
  band: Float64Array;
  lattice: Float64Array;
  elsewhere: Float64Array;
  range: Float64Array;
  slope: Float64Array;
  tiles: Float64Array;
  /** Where a Period is set: a line on the tile's face x = −shift/2, then the same line on its face x = +shift/2. */
  edges: Float64Array;
  /** The tiling's shift in units (the period over the frequency), or 0 for none. */
  shift: number;
  /** Far from the origin, for Precision (./precision.ts); and wrapped by the shift, where there is one. */
  precision: Float64Array;
  wrapped: Float64Array;
}

export const BASIS_PARTS = ['lines', 'slices', 'band', 'lattice', 'elsewhere'] as const;
export const NOISE_PARTS = ['range', 'slope', 'tiles', 'edges'] as const;
/** The noise as set, far out: against its own twin, not through the measures. */
export const PRECISION_PARTS = ['precision', 'wrapped'] as const;
type Measured = (typeof BASIS_PARTS)[number] | (typeof NOISE_PARTS)[number];
export type Part = Measured | (typeof PRECISION_PARTS)[number];
export type Values = Record<Measured, ArrayLike<number>>;

/** The last plan: its points are only read. */
let planned: { key: string; plan: Plan } | null = null;

/** Where to sample; `tile`: the whole fractal repeats (a Period is set). */
export function plan(s: Settings, tile: boolean): Plan {
  // The same settings, the same points: a report again after a change of basis or code reuses them.
  const key = JSON.stringify([s.frequency, s.period, tile, sliceCells(s)]);
  if (planned?.key === key) return planned.plan;
  const r = random(28);
  const lines = new Float64Array(3 * LINES * LINE);
  for (let l = 0, o = 0; l < LINES; l++) {
    const axis = l % 3;
    // A wall at a whole number, the other coordinates well inside their cells (no other wall near the line).
    const p = [0, 1, 2].map((a) =>
      a === axis ? Math.floor(r() * 16) - 8 : Math.floor(r() * 16) - 8 + 0.15 + 0.7 * r(),
    );
    for (let j = -HALF; j <= HALF; j++, o += 3)
      for (let a = 0; a < 3; a++) lines[o + a] = a === axis ? p[a]! + j * STEP : p[a]!;
  }
  // On a lattice plane: there the noise is its gradients' (or values') own 2D pattern, and a set
  // of gradients with no z has no power along z.
  const slices = new Float64Array(9 * SLICE * SLICE);
  const cells = sliceCells(s);
  for (let plane = 0, o = 0; plane < 3; plane++) {
    for (let j = 0; j < SLICE; j++) {
      for (let i = 0; i < SLICE; i++, o += 3) {
        const a = ((i + 0.5) / SLICE) * cells,
          b = ((j + 0.5) / SLICE) * cells;
        slices[o + (plane === 2 ? 1 : 0)] = a;
        slices[o + (plane === 0 ? 1 : 2)] = b;
        slices[o + 2 - plane] = SLICE_PLANE;
      }
    }
  }
  const band = new Float64Array(3 * SLICE * SLICE);
  for (let j = 0, o = 0; j < SLICE; j++) {
    for (let i = 0; i < SLICE; i++, o += 3) {
      band[o] = ((i + 0.5) / SLICE) * BAND_CELLS;
      band[o + 1] = ((j + 0.5) / SLICE) * BAND_CELLS;
      band[o + 2] = BAND_Z;
    }
  }
  // The lines, then these parts, draw from the one sequence r in this order: reordered, the points move.
  const points = (n: number, f: () => number): Float64Array => Float64Array.from({ length: 3 * n }, f);
  const lattice = points(LATTICE_POINTS, () => Math.floor(r() * 128) - 64);
  const elsewhere = points(LATTICE_POINTS, () => r() * 128 - 64);
  const unit = 8 / s.frequency;
  const range = points(RANGE_POINTS, () => (2 * r() - 1) * unit);
  const shift = tile && s.period ? s.period / s.frequency : 0;
  const tiles: number[] = [];
  if (shift) {
    // p, then p moved a period towards the origin along each axis: float32 keeps both near the origin.
    const base = Array.from({ length: TILE_POINTS }, () => [0, 1, 2].map(() => (2 * r() - 1) * Math.min(4, shift)));
    for (const p of base) tiles.push(...p);
    for (let a = 0; a < 3; a++)
      for (const p of base) tiles.push(...p.map((c, b) => (b === a ? c - Math.sign(c) * shift : c)));
  }
  const edges = new Float64Array(shift ? 6 * EDGE_POINTS : 0);
  for (let face = 0, o = 0; shift && face < 2; face++) {
    for (let i = 0; i < EDGE_POINTS; i++, o += 3) {
      edges[o] = (face - 0.5) * shift;
      edges[o + 1] = (i / (EDGE_POINTS - 1) - 0.5) * Math.min(4, shift);
      edges[o + 2] = 0.37 * Math.min(4, shift);
    }
  }
  const made = {
    lines,
    slices,
    band,
    lattice,
    elsewhere,
    range,
    slope: slicePoints(SLOPE_N, SLOPE_EXTENT),
    tiles: Float64Array.from(tiles),
    edges,
    shift,
    precision: precisionPoints(),
    wrapped: shift ? wrapPoints(precisionPoints(), shift) : new Float64Array(0),
  };
  planned = { key, plan: made };
  return made;
}

/** One octave of the basis at frequency 1, as the basis's points are sampled. */
export function basisSettings(s: Settings): Settings {
  return { ...s, octaves: 1, frequency: 1, fractal: 'fbm', warp: 0 };
}

/** A twin's values at the plan's points (src/noise): the basis's parts one octave, the noise's as set. */
export function twinValues(s: Settings, p: Plan, offsets: Offsets = []): Values {
  const perm = permutationTable(s.seed ?? 0);
  const at = (points: Float64Array, spec: Fbm, o: Offsets): Float64Array =>
    Float64Array.from({ length: points.length / 3 }, (_, i) =>
      fbm(points[3 * i]!, points[3 * i + 1]!, points[3 * i + 2]!, spec, o),
    );
  const values = {} as Values;
  for (const part of BASIS_PARTS) values[part] = at(p[part], { ...basisSettings(s), perm }, []);
  for (const part of NOISE_PARTS) values[part] = at(p[part], { ...s, perm }, offsets);
  return values;
}
