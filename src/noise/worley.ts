// Worley (cellular) noise, the float64 reference for src/shaders/noise/worley.glsl. Same names,
// same order. Each lattice cell holds one feature point, at its centre moved by `jitter` times a
// hashed offset in [-1/2, 1/2)³; the noise is the distance from p to the nearest feature point
// (f1), the second nearest (f2), or their difference (f2 - f1: the cells' borders).
// worleyDistance3 is that distance, raw (noiseLab.sample('worley') returns it); worleyNoise3 is
// the basis the fractals sum, 2r - 1.
import { integerHashBits, latticeBits } from './hash';

export const WORLEY_RETURNS = ['f1', 'f2', 'f2-f1'] as const;
export const WORLEY_DISTANCES = ['euclidean', 'manhattan', 'chebyshev'] as const;
export type WorleyReturn = (typeof WORLEY_RETURNS)[number];
export type WorleyDistance = (typeof WORLEY_DISTANCES)[number];
type Jet = [number, number, number, number];

export interface WorleyOptions {
  return?: WorleyReturn;
  distance?: WorleyDistance;
  jitter?: number;
  seed?: number;
  /** Lattice cells after which the cells repeat along each axis; 0 for none. */
  period?: number;
}

/** The cell's feature point offset, each coordinate in [0, 1): its lattice bits, hashed on twice. */
export function featurePoint(x: number, y: number, z: number, seed = 0, period = 0): [number, number, number] {
  const hx = latticeBits(x, y, z, seed, period),
    hy = integerHashBits(hx),
    hz = integerHashBits(hy);
  // float32 holds 24 bits: round as the GPU's float(uint) does, then divide exactly.
  return [Math.fround(hx) / 2147483648, Math.fround(hy) / 2147483648, Math.fround(hz) / 2147483648];
}

/** The distance |d| in the metric, and its gradient with respect to p (d = p - q). */
export function metric(dx: number, dy: number, dz: number, distance: WorleyDistance): Jet {
  if (distance === 'manhattan')
    return [Math.abs(dx) + Math.abs(dy) + Math.abs(dz), Math.sign(dx), Math.sign(dy), Math.sign(dz)];
  if (distance === 'chebyshev') {
    const ax = Math.abs(dx),
      ay = Math.abs(dy),
      az = Math.abs(dz);
    if (ax >= ay && ax >= az) return [ax, Math.sign(dx), 0, 0];
    if (ay >= az) return [ay, 0, Math.sign(dy), 0];
    return [az, 0, 0, Math.sign(dz)];
  }
  const l = Math.sqrt(dx * dx + dy * dy + dz * dz);
  return l > 0 ? [l, dx / l, dy / l, dz / l] : [0, 0, 0, 0];
}

/** f1 and f2 with their gradients: the two nearest feature points among the 27 cells around p. */
export function worleyDistances(x: number, y: number, z: number, o: WorleyOptions = {}): { f1: Jet; f2: Jet } {
  const jitter = o.jitter ?? 1,
    seed = o.seed ?? 0,
    distance = o.distance ?? 'euclidean';
  const cx = Math.floor(x),
    cy = Math.floor(y),
    cz = Math.floor(z);
  const fx = x - cx,
    fy = y - cy,
    fz = z - cz;
  let f1: Jet = [1e9, 0, 0, 0],
    f2: Jet = [1e9, 0, 0, 0];
  for (let k = -1; k <= 1; k++) {
    for (let j = -1; j <= 1; j++) {
      for (let i = -1; i <= 1; i++) {
        const h = featurePoint(cx + i, cy + j, cz + k, seed, o.period ?? 0);
        const qx = i + 0.5 + jitter * (h[0] - 0.5),
          qy = j + 0.5 + jitter * (h[1] - 0.5),
          qz = k + 0.5 + jitter * (h[2] - 0.5);
        const d = metric(fx - qx, fy - qy, fz - qz, distance);
        if (d[0] < f1[0]) {
          f2 = f1;
          f1 = d;
        } else if (d[0] < f2[0]) {
          f2 = d;
        }
      }
    }
  }
  return { f1, f2 };
}

/** The chosen distance r (f1, f2 or f2 - f1, in lattice cells of the metric) with its gradient. */
export function worleyDistance3d(x: number, y: number, z: number, o: WorleyOptions = {}): Jet {
  const { f1, f2 } = worleyDistances(x, y, z, o);
  return o.return === 'f2' ? f2 : o.return === 'f2-f1' ? (f2.map((v, a) => v - f1[a]!) as Jet) : f1;
}

export function worleyDistance3(x: number, y: number, z: number, o: WorleyOptions = {}): number {
  return worleyDistance3d(x, y, z, o)[0];
}

/** As a basis for the fractals: the distance r mapped to 2r - 1 (so 0 to 1 spans ±1), with its gradient. */
export function worleyNoise3d(x: number, y: number, z: number, o: WorleyOptions = {}): Jet {
  const r = worleyDistance3d(x, y, z, o);
  return [2 * r[0] - 1, 2 * r[1], 2 * r[2], 2 * r[3]];
}

export function worleyNoise3(x: number, y: number, z: number, o: WorleyOptions = {}): number {
  return worleyNoise3d(x, y, z, o)[0];
}
