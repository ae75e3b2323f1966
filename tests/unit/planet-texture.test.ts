// The .glb's texture (src/model/planet-texture.ts) and its UVs (src/model/map-directions.ts): the
// icosphere split where the equirectangular map wraps and pinches, and the view's colours baked
// texel by texel; the sRGB bytes glTF's textures hold. planet-export.spec.ts checks the file.
import { describe, expect, it } from 'vitest';
import {
  equirectangularDirection,
  equirectangularUnits,
  equirectangularUv,
  seamlessUvs,
} from '../../src/model/map-directions';
import { linearAlbedo, planetAlbedo, srgbBytes, type SurfaceFrame } from '../../src/model/planet-surface';
import { bakeTexture } from '../../src/model/planet-texture';
import { icosphere } from '../../src/planet/planet';

const FRAME: SurfaceFrame = {
  amplitude: 0.1,
  centre: 0,
  scale: 1,
  levels: Array.from({ length: 17 }, (_, i) => -1 + i / 8),
  seaLevel: 0,
  palette: 'cosine',
};

describe("the texture's UVs", () => {
  it('invert the map: a texel centre’s direction gives back its UV, the poles any u', () => {
    const [w, h] = [40, 20];
    for (let j = 0; j < h; j++)
      for (let i = 0; i < w; i++) {
        const [u, v] = equirectangularUv(...equirectangularDirection(i, j, w, h));
        expect(u * w - 0.5, `${i}, ${j}`).toBeCloseTo(i, 9);
        expect(v * h - 0.5, `${i}, ${j}`).toBeCloseTo(j, 9);
      }
    expect(equirectangularUv(0, 1, 0)).toEqual([Number.NaN, 0]);
    expect(equirectangularUv(0, -1, 0)).toEqual([Number.NaN, 1]);
    // The date line (−x) is u = 0, never 1.
    expect(equirectangularUv(-1, 0, 0)).toEqual([0, 0.5]);
    expect(equirectangularUv(-1, 0, -1e-9)[0]).toBeCloseTo(1, 9);
  });

  it("lists a map's directions row by row from the top, each its pixel's", () => {
    const [w, h] = [12, 6];
    const units = equirectangularUnits(w, h);
    expect(units).toHaveLength(3 * w * h);
    for (let j = 0; j < h; j++)
      for (let i = 0; i < w; i++) {
        const d = equirectangularDirection(i, j, w, h);
        for (let k = 0; k < 3; k++) expect(units[3 * (j * w + i) + k]).toBeCloseTo(d[k]!, 6);
      }
  });

  for (const detail of [6, 7]) {
    it(`split the icosphere at detail ${detail} (${detail % 2 ? 'a vertex' : 'an edge'} at each pole) where the map wraps: no triangle spans it, each vertex keeps its own UV but a turn`, () => {
      const g = icosphere(detail);
      const unit = g.getAttribute('position').array as Float32Array;
      const index = g.getIndex()!.array as Uint32Array;
      const count = unit.length / 3;
      const { uv, index: out, from } = seamlessUvs(unit, index);
      expect(out).toHaveLength(index.length);
      expect(uv).toHaveLength(2 * from.length);
      // The originals first, as they were; the copies after.
      expect(Array.from(from.subarray(0, count))).toEqual(Array.from({ length: count }, (_, v) => v));
      let poles = 0,
        turned = 0;
      for (let k = 0; k < from.length; k++) {
        const v = from[k]!;
        const [u0, v0] = equirectangularUv(unit[3 * v]!, unit[3 * v + 1]!, unit[3 * v + 2]!);
        expect(uv[2 * k + 1]).toBeCloseTo(v0, 6);
        if (Number.isNaN(u0)) poles++;
        else if (k >= count) {
          turned++;
          expect(Math.abs(uv[2 * k]! - u0)).toBeCloseTo(1, 6);
        } else expect(uv[2 * k]).toBeCloseTo(u0, 6);
      }
      // Each triangle names the same vertices as before. One across the date line would span
      // nearly a whole turn: away from the poles none spans a tenth, and none more than half at them.
      for (let t = 0; t < index.length; t++) expect(from[out[t]!]).toBe(index[t]);
      for (let t = 0; t < out.length; t += 3) {
        const corners = [0, 1, 2].map((c) => out[t + c]!);
        const us = corners.map((k) => uv[2 * k]!);
        const polar = corners.some((k) => uv[2 * k + 1]! < 0.1 || uv[2 * k + 1]! > 0.9);
        expect(Math.max(...us) - Math.min(...us), `triangle ${t / 3}`).toBeLessThanOrEqual(polar ? 0.5 : 0.1);
      }
      // One copy a vertex moved a turn, whichever triangles move it.
      const copies = Array.from(from.subarray(count)).filter(
        (v) => !Number.isNaN(equirectangularUv(unit[3 * v]!, unit[3 * v + 1]!, unit[3 * v + 2]!)[0]),
      );
      expect(new Set(copies).size).toBe(copies.length);
      // A vertex at a pole: one copy for each of its triangles but the first; none at an edge.
      expect(poles).toBe(detail % 2 ? 2 * 6 : 0);
      // The date line's vertices, copied a turn along for the triangles past it.
      expect(turned).toBeGreaterThan(2 * detail);
      expect(turned).toBeLessThan(8 * (detail + 1));
    });
  }
});

describe("the texture's bake", () => {
  it('paints each texel whose centre a triangle holds with the palette at the height and direction interpolated there, across the date line, in the first and last rows, through a copied vertex; the rest NaN', () => {
    const [w, h] = [8, 4];
    // In texels (x = u w − ½, y = v h − ½): the first triangle crosses u = 1, its corners (6.5,
    // 0.5), (9.9, 0.5), (6.5, 2.9), the first of them a copy (12) of vertex 0; the second lies
    // inside, (1.9, 0.7), (4.3, 0.7), (1.9, 2.5); the third reaches the last row, (2.5, 2.5),
    // (5.7, 2.5), (2.5, 3.5); the fourth the first, (4.5, −0.5), (6.8, −0.5), (4.5, 0.6). The
    // fifth and sixth share the edge x + y = 7 through the centres (6, 1) and (5, 2): (4.6, 0.6),
    // (6.4, 0.6), (4.6, 2.4) and (6.4, 0.6), (6.4, 2.4), (4.6, 2.4). The last has no area, on (2, 1).
    // biome-ignore format: a triangle's corners a line
    const uv = [
      [0.5, 0.5], [1.3, 0.25], [7 / 8, 0.85],
      [0.3, 0.3], [0.6, 0.3], [0.3, 0.75],
      [0.375, 0.75], [0.775, 0.75], [0.375, 1],
      [0.625, 0], [0.7875, 0], [0.625, 0.275],
      [7 / 8, 0.25],
      [0.6375, 0.275], [0.8625, 0.275], [0.6375, 0.725], [0.8625, 0.725],
      [0.3125, 0.375],
    ].flat();
    // biome-ignore format: six vertices a line
    const unit = [
      [1, 0, 0], [0, 1, 0], [0, 0, 1], [0.6, 0.8, 0], [0, 0.6, 0.8], [0.8, 0, 0.6],
      [0, -0.8, 0.6], [0.6, -0.8, 0], [-1, 0, 0], [0, 0, -1], [0.8, -0.6, 0], [0, 0.8, -0.6],
    ].flat();
    const height = [-0.6, 0.7, 0.2, 0.9, -0.9, 0.1, 0.4, -0.3, 0.8, -0.7, 0.3, 0.5];
    const index = [12, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 14, 15, 14, 16, 15, 17, 17, 17];
    // The copies: 12 of vertex 0; 13–16 of 3, 4, 6, 7; 17 of 1.
    const from = [...Array.from({ length: 12 }, (_, v) => v), 0, 3, 4, 6, 7, 1];
    const mesh = { unit, height, uv, index, from };
    for (const palette of ['cosine', 'gas giant'] as const) {
      const frame = { ...FRAME, palette };
      const rgb = bakeTexture(mesh, frame, w, h);
      const painted = new Set<number>();
      for (const [t, texels] of [
        // Columns 8 and 9 are 0 and 1, past the date line.
        [
          0,
          [
            [7, 1],
            [8, 1],
            [9, 1],
            [7, 2],
          ],
        ],
        [
          1,
          [
            [2, 1],
            [3, 1],
            [2, 2],
          ],
        ],
        [
          2,
          [
            [3, 3],
            [4, 3],
          ],
        ],
        [3, [[5, 0]]],
        [
          4,
          [
            [5, 1],
            [6, 1],
            [5, 2],
          ],
        ],
        [5, [[6, 2]]],
      ] as const)
        for (const [x, y] of texels) {
          const corners = index.slice(3 * t, 3 * t + 3);
          // Weights by Cramer's rule on (x, y) = A + s (B − A) + t (C − A).
          const p = (k: number) => [uv[2 * k]! * w - 0.5, uv[2 * k + 1]! * h - 0.5];
          const [a, b, c] = corners.map(p) as [number[], number[], number[]];
          const det = (b[0]! - a[0]!) * (c[1]! - a[1]!) - (c[0]! - a[0]!) * (b[1]! - a[1]!);
          const s = ((x - a[0]!) * (c[1]! - a[1]!) - (c[0]! - a[0]!) * (y - a[1]!)) / det;
          const r = ((b[0]! - a[0]!) * (y - a[1]!) - (x - a[0]!) * (b[1]! - a[1]!)) / det;
          const weights = [1 - s - r, s, r];
          // On the shared edge a weight is 0 to rounding.
          expect(Math.min(...weights), `${x}, ${y} lies in its triangle`).toBeGreaterThan(-1e-12);
          // The vertices' own heights and directions: a copy reads its original's.
          const original = corners.map((k) => from[k]!);
          const hh = weights.reduce((sum, wt, q) => sum + wt * height[original[q]!]!, 0);
          const dir = [0, 1, 2].map((d) => weights.reduce((sum, wt, q) => sum + wt * unit[3 * original[q]! + d]!, 0));
          const texel = (y * w + (x % w)) * 3;
          painted.add(texel);
          const want = linearAlbedo(planetAlbedo(hh, dir, frame));
          for (let k = 0; k < 3; k++) expect(rgb[texel + k], `${palette} ${x}, ${y}`).toBeCloseTo(want[k]!, 6);
        }
      expect(painted.size).toBe(14);
      for (let k = 0; k < 3 * w * h; k += 3) if (!painted.has(k)) expect(rgb[k], `texel ${k / 3}`).toBeNaN();
    }
  });

  for (const detail of [6, 7])
    it(`covers the map from an icosphere at detail ${detail}: every texel but those nearer a pole than its first ring`, () => {
      const g = icosphere(detail);
      const unit = g.getAttribute('position').array as Float32Array;
      const split = seamlessUvs(unit, g.getIndex()!.array);
      const [w, h] = [64, 32];
      const rgb = bakeTexture({ unit, height: new Float32Array(unit.length / 3), ...split }, FRAME, w, h);
      const missing = Array.from(
        { length: h },
        (_, j) => Array.from({ length: w }, (_, i) => Number.isNaN(rgb[3 * (j * w + i)]!)).filter(Boolean).length,
      );
      // The first ring lies 1.107 / (detail + 1) radians from the pole: a row and a half here.
      expect(missing.slice(2, h - 2).every((n) => n === 0)).toBe(true);
      expect(missing[0]! + missing[h - 1]!).toBeGreaterThan(0);
    });

  it('says how far it is every 16,384 triangles', () => {
    const g = icosphere(40);
    const unit = g.getAttribute('position').array as Float32Array;
    const split = seamlessUvs(unit, g.getIndex()!.array);
    const seen: number[] = [];
    bakeTexture({ unit, height: new Float32Array(unit.length / 3), ...split }, FRAME, 64, 32, (f) => seen.push(f));
    const triangles = split.index.length / 3;
    expect(seen).toEqual(Array.from({ length: Math.ceil(triangles / 16384) }, (_, k) => (16384 * k) / triangles));
  });
});

describe("sRGB's bytes", () => {
  it('encode linear colour as IEC 61966-2-1 does: the linear toe, the 2.4 power, clamped', () => {
    // Mid-grey 128 begins at 0.2159; 0.5 is 188.
    expect(Array.from(srgbBytes([0, 1, -0.5, 2, 0.001, 0.0031308, 0.5, 0.214, 0.2159, 0.05]))).toEqual([
      0, 255, 0, 255, 3, 10, 188, 127, 128, 63,
    ]);
  });
});
