// The planet's colour baked into its equirectangular texture as the view draws it: planet.frag
// colours each fragment by the palette at the height and direction its triangle interpolates, so
// each texel inside a triangle's UVs takes the palette at the same interpolation. A viewer that
// reads the texture then shows the view's colours, sea and coast included, where vertex colours
// would blend them across the triangle.
import { linearAlbedo, planetAlbedo, type SurfaceFrame } from './planet-surface';

/** The mesh to bake: its vertices' unit directions and heights, and the UV-split triangles (seamlessUvs). */
export interface BakeMesh {
  /** Unit directions, a vertex each, before the split. */
  unit: ArrayLike<number>;
  /** The noise's height a vertex, before the sea is flattened (planet.vert's vHeight). */
  height: ArrayLike<number>;
  /** The split vertices' UVs, their triangles, and each one's original vertex. */
  uv: ArrayLike<number>;
  index: ArrayLike<number>;
  from: ArrayLike<number>;
}

/**
 * The w × h texture's linear colours, rows from the top (v = 0), three a texel. A texel whose
 * centre no triangle holds (between the poles' triangles) is NaN, for the caller to fill.
 */
export function bakeTexture(
  mesh: BakeMesh,
  frame: SurfaceFrame,
  w: number,
  h: number,
  onProgress?: (fraction: number) => void,
): Float32Array {
  const rgb = new Float32Array(3 * w * h).fill(Number.NaN);
  const { unit, height, uv, index, from } = mesh;
  const corner = (k: number) => {
    const s = index[k]!,
      v = from[s]!;
    return { x: uv[2 * s]! * w - 0.5, y: uv[2 * s + 1]! * h - 0.5, v };
  };
  const surface = [0, 0, 0];
  for (let t = 0; t < index.length; t += 3) {
    if (onProgress && t % (3 << 14) === 0) onProgress(t / index.length);
    const [a, b, c] = [corner(t), corner(t + 1), corner(t + 2)];
    const area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (Math.abs(area) < 1e-12) continue;
    const top = Math.max(0, Math.ceil(Math.min(a.y, b.y, c.y)));
    const bottom = Math.min(h - 1, Math.floor(Math.max(a.y, b.y, c.y)));
    const left = Math.ceil(Math.min(a.x, b.x, c.x));
    const right = Math.floor(Math.max(a.x, b.x, c.x));
    for (let j = top; j <= bottom; j++)
      for (let i = left; i <= right; i++) {
        // Barycentric weights of the texel's centre; a centre on an edge belongs to both.
        const wb = ((i - a.x) * (c.y - a.y) - (c.x - a.x) * (j - a.y)) / area;
        const wc = ((b.x - a.x) * (j - a.y) - (i - a.x) * (b.y - a.y)) / area;
        const wa = 1 - wb - wc;
        if (wa < -1e-9 || wb < -1e-9 || wc < -1e-9) continue;
        const hh = wa * height[a.v]! + wb * height[b.v]! + wc * height[c.v]!;
        for (let d = 0; d < 3; d++)
          surface[d] = wa * unit[3 * a.v + d]! + wb * unit[3 * b.v + d]! + wc * unit[3 * c.v + d]!;
        // Past the date line the texture repeats: u beyond 1 or below 0 wraps round.
        const column = ((i % w) + w) % w;
        rgb.set(linearAlbedo(planetAlbedo(hh, surface, frame)), 3 * (j * w + column));
      }
  }
  return rgb;
}
