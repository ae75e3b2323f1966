import * as THREE from 'three';
import { mergeVertices } from 'three/addons/utils/BufferGeometryUtils.js';
import { describe, expect, it } from 'vitest';
import { icosphere } from '../../src/planet/planet';

/** Three's own icosphere, merged as the planet used to make it. */
function threes(detail: number): THREE.BufferGeometry {
  const raw = new THREE.IcosahedronGeometry(1, detail);
  raw.deleteAttribute('normal');
  raw.deleteAttribute('uv');
  return mergeVertices(raw, 1e-6);
}

/** Each triangle as its corners' positions (rounded to 1e-6), in winding order from its least corner. */
function triangles(g: THREE.BufferGeometry): string[] {
  const p = g.getAttribute('position');
  const index = g.getIndex()!;
  const at = (i: number): string => [p.getX(i), p.getY(i), p.getZ(i)].map((v) => Math.round(v * 1e6)).join(',');
  const out: string[] = [];
  for (let t = 0; t < index.count; t += 3) {
    const c = [at(index.getX(t)), at(index.getX(t + 1)), at(index.getX(t + 2))];
    const first = c.indexOf([...c].sort()[0]!);
    out.push([0, 1, 2].map((k) => c[(first + k) % 3]).join(' '));
  }
  return out.sort();
}

describe('icosphere', () => {
  it.each([1, 7, 40])(
    "is three's icosahedron at detail %i: the same vertices, the same triangles wound the same way",
    (detail) => {
      const ours = icosphere(detail),
        theirs = threes(detail);
      const cols = detail + 1;
      expect(ours.getAttribute('position').count).toBe(10 * cols * cols + 2);
      expect(ours.getAttribute('position').count).toBe(theirs.getAttribute('position').count);
      expect(triangles(ours)).toEqual(triangles(theirs));
    },
  );

  it('puts every vertex on the unit sphere and uses each of them', () => {
    const g = icosphere(12);
    const p = g.getAttribute('position');
    for (let i = 0; i < p.count; i++) expect(Math.hypot(p.getX(i), p.getY(i), p.getZ(i))).toBeCloseTo(1, 6);
    expect(new Set(g.getIndex()!.array).size).toBe(p.count);
  });
});
