// Value noise, the reference for src/shaders/noise/value.glsl. Same names, same order.
import { latticeValue } from './hash';
import { fade, fadeDerivative } from './perlin';

export const INTERPOLATIONS = ['linear', 'cosine', 'cubic', 'quintic'] as const;
export type Interpolation = (typeof INTERPOLATIONS)[number];
type Jet = [number, number, number, number];

export const linearInterpolate = (a: number, b: number, t: number): number => a * (1 - t) + b * t;

/** cos(pi t). The GLSL side uses a Taylor series here, since built-in cos may be inaccurate. */
export const cosPi = (t: number): number => Math.cos(Math.PI * t);

export function cosineInterpolate(a: number, b: number, t: number): number {
  return linearInterpolate(a, b, (1 - cosPi(t)) * 0.5);
}

/** The lecture's cubic_interpolate, with its P read as (v0 - v1) - A. */
export function cubicInterpolate(v0: number, v1: number, v2: number, v3: number, t: number): number {
  const A = v3 - v2 - (v0 - v1);
  const B = v0 - v1 - A;
  const C = v2 - v0;
  const D = v1;
  return A * t * t * t + B * t * t + C * t + D;
}

/** Two-point weight and its derivative. */
export function weight(t: number, interpolation: Interpolation): [number, number] {
  if (interpolation === 'cosine') return [(1 - cosPi(t)) * 0.5, Math.sin(t * Math.PI) * (Math.PI / 2)];
  if (interpolation === 'quintic') return [fade(t), fadeDerivative(t)];
  return [t, 1];
}

function interpolate2(a: Jet, b: Jet, t: number, axis: number, interpolation: Interpolation): Jet {
  const [w, dw] = weight(t, interpolation);
  const r = a.map((ai, i) => ai * (1 - w) + b[i]! * w) as Jet;
  r[axis + 1]! += dw * (b[0] - a[0]);
  return r;
}

function interpolate4(v0: Jet, v1: Jet, v2: Jet, v3: Jet, t: number, axis: number): Jet {
  const A = v0.map((_, i) => v3[i]! - v2[i]! - (v0[i]! - v1[i]!)) as Jet;
  const B = v0.map((_, i) => v0[i]! - v1[i]! - A[i]!) as Jet;
  const C = v0.map((_, i) => v2[i]! - v0[i]!) as Jet;
  const r = A.map((_, i) => A[i]! * t * t * t + B[i]! * t * t + C[i]! * t + v1[i]!) as Jet;
  r[axis + 1]! += 3 * A[0] * t * t + 2 * B[0] * t + C[0];
  return r;
}

const jet = (v: number): Jet => [v, 0, 0, 0];

export function valueNoise2(x: number, y: number, interpolation: Interpolation, seed = 0): number {
  const cx = Math.floor(x),
    cy = Math.floor(y);
  const fx = x - cx,
    fy = y - cy;
  const v = (i: number, j: number): number => latticeValue(cx + i, cy + j, 0, seed);
  if (interpolation === 'cubic') {
    const row = [0, 1, 2, 3].map((j) => cubicInterpolate(v(-1, j - 1), v(0, j - 1), v(1, j - 1), v(2, j - 1), fx));
    return cubicInterpolate(row[0]!, row[1]!, row[2]!, row[3]!, fy);
  }
  const w0 = weight(fx, interpolation)[0],
    w1 = weight(fy, interpolation)[0];
  return linearInterpolate(linearInterpolate(v(0, 0), v(1, 0), w0), linearInterpolate(v(0, 1), v(1, 1), w0), w1);
}

/** Value noise in 3D and its gradient: [n, dn/dx, dn/dy, dn/dz]. */
/** With a period (lattice cells, 0 for none) it repeats every `period` along each axis. */
export function valueNoise3d(x: number, y: number, z: number, interpolation: Interpolation, seed = 0, period = 0): Jet {
  const cx = Math.floor(x),
    cy = Math.floor(y),
    cz = Math.floor(z);
  const fx = x - cx,
    fy = y - cy,
    fz = z - cz;
  const v = (i: number, j: number, k: number): Jet => jet(latticeValue(cx + i, cy + j, cz + k, seed, period));
  if (interpolation === 'cubic') {
    const plane = [0, 1, 2, 3].map((k) => {
      const row = [0, 1, 2, 3].map((j) =>
        interpolate4(v(-1, j - 1, k - 1), v(0, j - 1, k - 1), v(1, j - 1, k - 1), v(2, j - 1, k - 1), fx, 0),
      );
      return interpolate4(row[0]!, row[1]!, row[2]!, row[3]!, fy, 1);
    });
    return interpolate4(plane[0]!, plane[1]!, plane[2]!, plane[3]!, fz, 2);
  }
  const face = [0, 1].map((k) => {
    const edge = [0, 1].map((j) => interpolate2(v(0, j, k), v(1, j, k), fx, 0, interpolation));
    return interpolate2(edge[0]!, edge[1]!, fy, 1, interpolation);
  });
  return interpolate2(face[0]!, face[1]!, fz, 2, interpolation);
}

export function valueNoise3(
  x: number,
  y: number,
  z: number,
  interpolation: Interpolation,
  seed = 0,
  period = 0,
): number {
  return valueNoise3d(x, y, z, interpolation, seed, period)[0];
}
