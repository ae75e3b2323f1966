// The Tiling row, where a Period is set: the noise at points and at the same points a period away.
import { TILE_POINTS } from './sampling-plan';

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
