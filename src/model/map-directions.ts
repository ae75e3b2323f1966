// Where each pixel of the planet's maps looks (src/exports/maps.ts): the equirectangular map as
// three's SphereGeometry lays its UVs, the cube's faces as OpenGL orients them.

/** The cube's faces in three's CubeTextureLoader order, each a function from (sc, tc) in [-1, 1] to its direction (OpenGL's table). */
export const CUBE_FACES: readonly [string, (s: number, t: number) => [number, number, number]][] = [
  ['px', (s, t) => [1, -t, -s]],
  ['nx', (s, t) => [-1, -t, s]],
  ['py', (s, t) => [s, 1, t]],
  ['ny', (s, t) => [s, -1, -t]],
  ['pz', (s, t) => [s, -t, 1]],
  ['nz', (s, t) => [-s, -t, -1]],
];

/**
 * The direction of the equirectangular pixel (i, j), j = 0 the top row, on a w × h map: three's
 * SphereGeometry's, so the maps wrap it as they come. u = (i + ½)/w, v = (j + ½)/h; the direction
 * (−cos 2πu sin πv, cos πv, sin 2πu sin πv): the north pole (+y) along the top, u = ½ at +x.
 */
export function equirectangularDirection(i: number, j: number, w: number, h: number): [number, number, number] {
  const phi = (2 * Math.PI * (i + 0.5)) / w,
    theta = (Math.PI * (j + 0.5)) / h;
  return [-Math.cos(phi) * Math.sin(theta), Math.cos(theta), Math.sin(phi) * Math.sin(theta)];
}

/** The unit directions of a w × h equirectangular map's pixels, row by row from the top. */
export function equirectangularUnits(w: number, h: number): Float32Array {
  const unit = new Float32Array(3 * w * h);
  for (let j = 0; j < h; j++)
    for (let i = 0; i < w; i++) unit.set(equirectangularDirection(i, j, w, h), 3 * (j * w + i));
  return unit;
}

/**
 * glTF's UV of a unit direction on the equirectangular map (equirectangularDirection's inverse,
 * v = 0 at the top row): u = φ / 2π in [0, 1), v = θ / π. At a pole u is NaN, for any serves.
 */
export function equirectangularUv(x: number, y: number, z: number): [number, number] {
  if (x * x + z * z < 1e-14) return [Number.NaN, y > 0 ? 0 : 1];
  const phi = Math.atan2(z, -x);
  const u = phi / (2 * Math.PI);
  return [u < 0 ? u + 1 : u, Math.acos(Math.min(1, Math.max(-1, y))) / Math.PI];
}

/**
 * An indexed unit sphere's UVs on the equirectangular map, with the vertices split where they
 * must be: a triangle across the date line takes its corners' u within half a turn of its centre's
 * (past 1 or below 0; the texture repeats across), and a pole takes the u of the triangle that
 * holds it. `from` gives each new vertex's original.
 */
export function seamlessUvs(
  unit: ArrayLike<number>,
  index: ArrayLike<number>,
): { uv: Float32Array; index: Uint32Array; from: Uint32Array } {
  const count = unit.length / 3;
  const base = new Float64Array(2 * count);
  for (let v = 0; v < count; v++) base.set(equirectangularUv(unit[3 * v]!, unit[3 * v + 1]!, unit[3 * v + 2]!), 2 * v);
  const from: number[] = Array.from({ length: count }, (_, v) => v);
  const uv: number[] = Array.from(base);
  const out = new Uint32Array(index.length);
  // A vertex moves one way only (up from u below ½, down from above), so one copy serves every
  // triangle that moves it.
  const turned = new Map<number, number>();
  for (let t = 0; t < index.length; t += 3) {
    const corners = [index[t]!, index[t + 1]!, index[t + 2]!];
    const c = [0, 1, 2].map((i) => corners.reduce((s, v) => s + unit[3 * v + i]!, 0));
    const centre = equirectangularUv(c[0]!, c[1]!, c[2]!)[0] || 0;
    corners.forEach((v, k) => {
      const u = base[2 * v]!;
      let at = v;
      if (Number.isNaN(u)) {
        // The first triangle at the pole keeps the vertex; each other takes a copy.
        if (Number.isNaN(uv[2 * v]!)) uv[2 * v] = centre;
        else {
          at = from.push(v) - 1;
          uv.push(centre, base[2 * v + 1]!);
        }
      } else {
        const turn = Math.round(centre - u);
        if (turn !== 0) {
          let moved = turned.get(v);
          if (moved === undefined) {
            moved = from.push(v) - 1;
            uv.push(u + turn, base[2 * v + 1]!);
            turned.set(v, moved);
          }
          at = moved;
        }
      }
      out[t + k] = at;
    });
  }
  return { uv: Float32Array.from(uv), index: out, from: Uint32Array.from(from) };
}
