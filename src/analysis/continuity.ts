// The Continuity row: the basis's jumps in f′ and f″ across the cells' walls, on lines through
// them, at three steps h: how a jump scales with h tells a real one from a smooth function's.
import { HALF, LINE, LINES, MULTIPLES, STEP } from './sampling-plan';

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
