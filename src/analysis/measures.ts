// The report card's measures (issue 28): where to sample a noise, and what the samples say about
// it. Pure functions: the report's worker runs them on the GPU's samples, the unit tests on the
// float64 twins. Coordinates of the basis's points are in lattice cells (one octave, frequency 1).
import { documentedRange, fbm, type Fbm, type Offsets } from '../noise/fbm';
import { permutationTable } from '../noise/perlin';
import { analyse, binCounts, forEachBin, powerSpectrum2D } from './spectrum';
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
}

export const BASIS_PARTS = ['lines', 'slices', 'band', 'lattice', 'elsewhere'] as const;
export const NOISE_PARTS = ['range', 'slope', 'tiles', 'edges'] as const;
export type Part = (typeof BASIS_PARTS)[number] | (typeof NOISE_PARTS)[number];
export type Values = Record<Part, ArrayLike<number>>;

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
  };
  planned = { key, plan: made };
  return made;
}

/** The last plan: its points are only read. */
let planned: { key: string; plan: Plan } | null = null;

export type Order = 'C-1' | 'C0' | 'C1' | 'C2';

export interface Continuity {
  /** At each step h (STEP × MULTIPLES): the wall's jumps in f′ and f″ (rms over the lines), and
   * the largest same stencil's "jump" anywhere inside the cells (creases that are not on a wall). */
  steps: number[];
  wall1: number[];
  wall2: number[];
  inside1: number[];
  inside2: number[];
  /** The rms f′ and f″ inside the cells, by central differences: what a jump is measured against. */
  slope: number;
  curvature: number;
  /** The wall's jumps at the finest step, against those sizes. */
  jump1: number;
  jump2: number;
  /** How each jump scales with h (its exponent from the finest step to 4 × it): a jump that is
   * really there does not shrink (0, or < 0 for f′ across a step in f); a smooth function's does,
   * f′'s as h² or faster, f″'s as h. */
  order1: number;
  order2: number;
  verdict: Order;
  plot: LinePlot;
}

/**
 * The Continuity picture: one line across a wall (the one whose jump is largest, in f′ where
 * the verdict is C0 or worse, else in f″), its f′ between neighbouring samples and its f″ at the
 * inner ones, at positions in cells from the wall. A step is the largest change from one entry to
 * the next, where it is STEPPED times the line's median change; null where there is none.
 */
export interface LinePlot {
  /** Which of the plan's lines it is. */
  line: number;
  x1: number[];
  f1: number[];
  x2: number[];
  f2: number[];
  /** Where each step lies (halfway between its two entries), in cells from the wall. */
  step1: number | null;
  step2: number | null;
}

/** A change this many times the line's median change is a step: a smooth f′ changes by f″·h. */
const STEPPED = 10;

/** The largest change between neighbours of `f` at positions `x`, where it is a step. */
function stepOf(x: number[], f: number[]): number | null {
  const d = f.slice(1).map((v, i) => Math.abs(v - f[i]!));
  const sorted = [...d].sort((a, b) => a - b);
  const median = sorted[Math.floor(sorted.length / 2)]!;
  const k = d.indexOf(sorted[sorted.length - 1]!);
  return d[k]! > STEPPED * median && d[k]! > 0 ? (x[k]! + x[k + 1]!) / 2 : null;
}

function linePlot(values: ArrayLike<number>, l: number): LinePlot {
  const o = l * LINE;
  const x1: number[] = [],
    f1: number[] = [],
    x2: number[] = [],
    f2: number[] = [];
  for (let j = 0; j < LINE - 1; j++) {
    x1.push((j + 0.5 - HALF) * STEP);
    f1.push((values[o + j + 1]! - values[o + j]!) / STEP);
  }
  for (let j = 1; j < LINE - 1; j++) {
    x2.push((j - HALF) * STEP);
    f2.push((values[o + j + 1]! - 2 * values[o + j]! + values[o + j - 1]!) / (STEP * STEP));
  }
  return { line: l, x1, f1, x2, f2, step1: stepOf(x1, f1), step2: stepOf(x2, f2) };
}

/** A jump counts where it is this large against the derivative's size inside the cells... */
const SIGNIFICANT = 0.02;
/** ...and shrinks more slowly than this exponent (a smooth f′'s shrinks as h², f″'s as h). */
const SHRINKS1 = 1;
const SHRINKS2 = 0.5;

const rms = (a: number[]): number => Math.sqrt(a.reduce((s, v) => s + v * v, 0) / Math.max(1, a.length));
const exponent = (fine: number, coarse: number): number =>
  Math.log2(Math.max(coarse, 1e-300) / Math.max(fine, 1e-300)) / Math.log2(MULTIPLES[2] / MULTIPLES[0]);

/** Jumps of f′ and f″ from one-sided stencils at index c of a line, step m: right minus left. */
function jumps(v: ArrayLike<number>, o: number, c: number, m: number, h: number): [number, number] {
  const f = v[o + c]!,
    l1 = v[o + c - m]!,
    l2 = v[o + c - 2 * m]!,
    r1 = v[o + c + m]!,
    r2 = v[o + c + 2 * m]!;
  const d = (-3 * f + 4 * r1 - r2 - (3 * f - 4 * l1 + l2)) / (2 * h);
  const s = (f - 2 * r1 + r2 - (f - 2 * l1 + l2)) / (h * h);
  return [Math.abs(d), Math.abs(s)];
}

export function continuity(values: ArrayLike<number>): Continuity {
  const steps = MULTIPLES.map((m) => m * STEP);
  const wall1: number[] = [],
    wall2: number[] = [],
    inside1: number[] = [],
    inside2: number[] = [];
  // Each line's jumps at the finest step: the picture's line is the one that jumps most.
  let fine1: number[] = [],
    fine2: number[] = [];
  for (const m of MULTIPLES) {
    const w1: number[] = [],
      w2: number[] = [];
    let i1 = 0,
      i2 = 0;
    for (let l = 0; l < LINES; l++) {
      const o = l * LINE;
      const [a, b] = jumps(values, o, HALF, m, m * STEP);
      w1.push(a);
      w2.push(b);
      for (let c = 2 * m; c <= 2 * HALF - 2 * m; c++) {
        if (Math.abs(c - HALF) <= 2 * m) continue;
        const [p, q] = jumps(values, o, c, m, m * STEP);
        i1 = Math.max(i1, p);
        i2 = Math.max(i2, q);
      }
    }
    if (m === MULTIPLES[0]) (fine1 = w1), (fine2 = w2);
    wall1.push(rms(w1));
    wall2.push(rms(w2));
    inside1.push(i1);
    inside2.push(i2);
  }
  const d1: number[] = [],
    d2: number[] = [];
  for (let l = 0; l < LINES; l++) {
    const o = l * LINE;
    for (let c = 2; c <= 2 * HALF - 2; c++) {
      if (Math.abs(c - HALF) <= 2) continue;
      d1.push((values[o + c + 1]! - values[o + c - 1]!) / (2 * STEP));
      d2.push((values[o + c + 2]! - 2 * values[o + c]! + values[o + c - 2]!) / (4 * STEP * STEP));
    }
  }
  const slope = rms(d1),
    curvature = rms(d2);
  const rel = (j: number, size: number): number => j / Math.max(size, 1e-12);
  // A jump at the wall, or a crease anywhere inside: whichever shrinks more slowly, if it is large enough to matter.
  const order = (wall: number[], inside: number[], size: number): number => {
    const candidates = [wall, inside].filter((j) => rel(j[0]!, size) > SIGNIFICANT).map((j) => exponent(j[0]!, j[2]!));
    return candidates.length ? Math.min(...candidates) : Infinity;
  };
  // Inside, f″'s largest "jump" (2h f‴ where smooth) shrinks too unevenly to judge by: the walls' alone.
  const o1 = order(wall1, inside1, slope),
    o2 = order(wall2, [0, 0, 0], curvature);
  const verdict: Order = o1 < -0.5 ? 'C-1' : o1 < SHRINKS1 ? 'C0' : o2 < SHRINKS2 ? 'C1' : 'C2';
  const by = verdict === 'C-1' || verdict === 'C0' ? fine1 : fine2;
  const line = by.indexOf(Math.max(...by));
  return {
    steps,
    wall1,
    wall2,
    inside1,
    inside2,
    slope,
    curvature,
    jump1: rel(wall1[0]!, slope),
    jump2: rel(wall2[0]!, curvature),
    order1: exponent(wall1[0]!, wall1[2]!),
    order2: exponent(wall2[0]!, wall2[2]!),
    verdict,
    plot: linePlot(values, line),
  };
}

export interface Isotropy {
  /** The power's share in each of eight 22.5° sectors of direction, the first centred on the
   * slice's first axis, averaged over the three slices (xy, xz, yz). */
  sectors: number[];
  /** The share in the sectors on the axes (0° and 90°): a quarter for an isotropic noise. */
  axes: number;
  /** The share along each of x, y and z (its sector in the two slices that hold it): 1/8 each
   * for an isotropic noise; gradients with no z make z's next to nothing. */
  along: [number, number, number];
  /** Per slice: how much the power leans one way (0 round, 1 one line) and that way's angle in degrees. */
  anisotropy: number[];
  angle: number[];
  verdict: 'isotropic' | 'axis-aligned' | 'directional';
  /** For axis-aligned: the axis whose share is furthest from 1/8; for directional: the slice's plane and angle. */
  detail: string;
  /**
   * The Isotropy picture: the three slices' power, each as a share of its own within the measured
   * ring (3 ≤ r ≤ n/2), averaged; n × n, row by row, frequency 0 at column and row n/2 − 1 (kx =
   * column − n/2 + 1, ky = row − n/2 + 1). Its share on the axes' sectors within the ring is `axes`.
   */
  plot: { n: number; power: number[] };
}

/** Below this lean in every slice, a noise is round; Improved Noise's is about 0.1. */
const ROUND = 0.25;
/** The lean's angle within this of an axis (degrees) is the axis's. */
const ON_AXIS = 11.25;
const PLANES = ['xy', 'xz', 'yz'] as const;

/** The power spectrum's sectors and lean, of one n × n slice. */
/** Within the ring the directions are measured over: the first rings carry the window's leakage, and a disc, not the square (its corners are all diagonal). */
const inRing = (r: number, n: number): boolean => r >= 3 && r <= n / 2;

function directions(power: Float64Array, n: number): { shares: number[]; lean: number; angle: number; total: number } {
  const sectors = new Array<number>(8).fill(0);
  let total = 0,
    xx = 0,
    yy = 0,
    xy = 0;
  forEachBin(n, (kx, ky, r, index) => {
    if (!inRing(r, n)) return;
    const p = power[index]!;
    const s = Math.round((Math.atan2(ky, kx) + Math.PI) / (Math.PI / 8)) % 8;
    sectors[s]! += p;
    total += p;
    xx += (p * kx * kx) / (r * r);
    yy += (p * ky * ky) / (r * r);
    xy += (p * kx * ky) / (r * r);
  });
  const lean = Math.hypot(xx - yy, 2 * xy) / (xx + yy || 1);
  const angle = ((0.5 * Math.atan2(2 * xy, xx - yy) * 180) / Math.PI + 180) % 180;
  return { shares: sectors.map((p) => p / (total || 1)), lean, angle, total };
}

/** The slices' power as shares of their own totals, averaged, with frequency 0 in the middle. */
function meanSpectrum(spectra: Float64Array[], totals: number[], n: number): number[] {
  const out = new Array<number>(n * n).fill(0);
  spectra.forEach((p, k) =>
    forEachBin(n, (kx, ky, _r, index) => {
      out[(ky + n / 2 - 1) * n + kx + n / 2 - 1]! += p[index]! / (totals[k]! || 1) / spectra.length;
    }),
  );
  return out.map((v) => Number(v.toPrecision(4)));
}

/** From the power spectra (powerSpectrum2D) of three slices on the lattice's planes: xy, xz, yz, each n × n. */
export function isotropy(spectra: Float64Array[], n = SLICE): Isotropy {
  const d = spectra.map((p) => directions(p, n));
  const sectors = [0, 1, 2, 3, 4, 5, 6, 7].map((k) => d.reduce((sum, x) => sum + x.shares[k]! / d.length, 0));
  const [xy, xz, yz] = d.map((x) => x.shares) as [number[], number[], number[]];
  const along: [number, number, number] = [(xy[0]! + xz[0]!) / 2, (xy[4]! + yz[0]!) / 2, (xz[4]! + yz[4]!) / 2];
  // A slice that leans off the axes is one direction (an axis-aligned one leans on them in its
  // slices); one that leans on an axis, with none off them, is the lattice's.
  const onAxis = (angle: number): boolean => Math.min(angle, Math.abs(angle - 90), 180 - angle) <= ON_AXIS;
  const leaning = d
    .map((x, i) => ({ ...x, i }))
    .filter((x) => x.lean >= ROUND)
    .sort((a, b) => b.lean - a.lean);
  const off = leaning.find((x) => !onAxis(x.angle));
  const far = [0, 1, 2].reduce(
    (b, i) => (Math.abs(Math.log(along[i]! * 8)) > Math.abs(Math.log(along[b]! * 8)) ? i : b),
    0,
  );
  const verdict = off ? 'directional' : leaning.length ? 'axis-aligned' : 'isotropic';
  const detail = off
    ? `${off.angle.toFixed(0)}° in ${PLANES[off.i]}`
    : leaning.length
      ? `${'xyz'[far]} ${along[far]! < 1 / 8 ? 'lacks' : 'holds'} power (${(along[far]! * 100).toFixed(0)}%, 12.5% round)`
      : '';
  return {
    sectors,
    axes: sectors[0]! + sectors[4]!,
    along,
    anisotropy: d.map((x) => x.lean),
    angle: d.map((x) => x.angle),
    verdict,
    detail,
    plot: {
      n,
      power: meanSpectrum(
        spectra,
        d.map((x) => x.total),
        n,
      ),
    },
  };
}

export interface Band {
  /** The noise's spectrum slope over its octaves' band (as the panel fits it), and the theory's. */
  slope: number;
  theory: number | null;
  /** One octave of the basis: the power's share above twice its lattice frequency. */
  high: number;
  verdict: 'band-limited' | 'broadband';
  /** The Band picture, the Spectrum view's plot: the noise's radial power by frequency (cycles across its slice), and the octaves' band. */
  plot: { k: number[]; power: number[]; band: [number, number] };
}

/** Above twice the lattice frequency, a basis should have next to nothing: the next octave's band. */
const HIGH_SHARE = 0.05;

/** From the basis's band slice (n × n over BAND_CELLS cells) and the noise's own slice. */
export function band(slice: ArrayLike<number>, noiseSlice: ArrayLike<number>, s: Settings, n = SLICE): Band {
  const power = powerSpectrum2D(Float64Array.from(slice), n);
  // Bins are cycles across the slice: twice the lattice frequency is 2 × BAND_CELLS.
  const cut = 2 * BAND_CELLS;
  let high = 0,
    total = 0;
  forEachBin(n, (_kx, _ky, r, index) => {
    if (r < 1) return;
    total += power[index]!;
    if (r > cut) high += power[index]!;
  });
  const a = analyse({ ...s }, SLOPE_N, SLOPE_EXTENT, [0, 0, 0], [], Float64Array.from(noiseSlice));
  const share = high / (total || 1);
  return {
    slope: a.slope,
    theory: a.theory,
    high: share,
    verdict: share < HIGH_SHARE ? 'band-limited' : 'broadband',
    plot: { k: Array.from(a.k), power: Array.from(a.power, (p) => Number(p.toPrecision(4))), band: a.band },
  };
}

export interface Lattice {
  /** The standard deviation of the basis at lattice points, and at points anywhere. */
  atLattice: number;
  elsewhere: number;
  ratio: number;
  verdict: 'zero at the lattice' | 'peaks at the lattice' | 'no lattice signature';
  /** The Lattice picture: histograms of the values at lattice points and elsewhere, over the same bins. */
  plot: Histograms;
}

/** Counts in `bins` equal bins from `lo` to `hi`, for each of `series`. */
export interface Histograms {
  lo: number;
  hi: number;
  counts: number[][];
}

export const HISTOGRAM_BINS = 32;

function histograms(series: ArrayLike<number>[], lo: number, hi: number): Histograms {
  return { lo, hi, counts: series.map((v) => binCounts(v, lo, hi, HISTOGRAM_BINS)) };
}

function extremes(series: ArrayLike<number>[]): [number, number] {
  let lo = Infinity,
    hi = -Infinity;
  for (const v of series) for (let i = 0; i < v.length; i++) (lo = Math.min(lo, v[i]!)), (hi = Math.max(hi, v[i]!));
  return [lo, hi];
}

function std(v: ArrayLike<number>): { mean: number; std: number } {
  let m = 0;
  for (let i = 0; i < v.length; i++) m += v[i]!;
  m /= v.length;
  let q = 0;
  for (let i = 0; i < v.length; i++) q += (v[i]! - m) ** 2;
  return { mean: m, std: Math.sqrt(q / v.length) };
}

export function lattice(at: ArrayLike<number>, elsewhere: ArrayLike<number>): Lattice {
  const a = std(at).std,
    b = std(elsewhere).std;
  const ratio = a / (b || 1);
  const [lo, hi] = extremes([at, elsewhere]);
  return {
    atLattice: a,
    elsewhere: b,
    ratio,
    verdict: ratio < 0.25 ? 'zero at the lattice' : ratio > 1.25 ? 'peaks at the lattice' : 'no lattice signature',
    plot: histograms([at, elsewhere], lo, hi),
  };
}

export interface Range {
  min: number;
  max: number;
  mean: number;
  std: number;
  /** The range the basis and fractal document, and the share of samples outside it. */
  documented: [number, number];
  outside: number;
  inside: boolean;
  /** The Range picture: the samples' histogram over the documented range and the samples' own, whichever is wider. */
  plot: Histograms;
}

export function range(v: ArrayLike<number>, s: Settings): Range {
  let min = Infinity,
    max = -Infinity,
    out = 0;
  const [lo, hi] = documentedRange(s);
  for (let i = 0; i < v.length; i++) {
    const x = v[i]!;
    if (x < min) min = x;
    if (x > max) max = x;
    if (x < lo || x > hi) out++;
  }
  const m = std(v);
  return {
    min,
    max,
    mean: m.mean,
    std: m.std,
    documented: [lo, hi],
    outside: out / v.length,
    inside: out === 0,
    plot: histograms([v], Math.min(lo, min), Math.max(hi, max)),
  };
}

export interface Tiling {
  /** The period along each axis, in units; the largest |f(p) − f(p ± period)| over three axes. */
  period: number;
  largest: number;
  verdict: 'tiles' | 'seams';
  /** The Tiling picture: the noise along one line on each of two opposite faces of a tile (x = ∓ period/2), by y in units. */
  plot: { y: number[]; a: number[]; b: number[] };
}

/** A seam a user could see is far above float32's error on the shifted points (≤ 10⁻⁴). */
const SEAM = 1e-3;

export function tiling(
  v: ArrayLike<number>,
  from: number,
  shift: number,
  edges: ArrayLike<number> = [],
  along: ArrayLike<number> = [],
): Tiling {
  let largest = 0;
  for (let a = 1; a <= 3; a++)
    for (let i = 0; i < TILE_POINTS; i++)
      largest = Math.max(largest, Math.abs(v[from + a * TILE_POINTS + i]! - v[from + i]!));
  const face = (k: number): number[] =>
    Array.from({ length: edges.length / 2 }, (_, i) => edges[k * (edges.length / 2) + i]!);
  const y = Array.from({ length: edges.length / 2 }, (_, i) => along[3 * i + 1]!);
  return { period: shift, largest, verdict: largest <= SEAM ? 'tiles' : 'seams', plot: { y, a: face(0), b: face(1) } };
}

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
