import * as THREE from 'three';
import { permutationTable } from './noise/perlin';

/** Perlin's p[0..511] as a 512x1 R8 texture, for texelFetch in perlin.glsl. Seed 0 is Perlin's table. */
export function createPermTexture(seed: number): THREE.DataTexture {
  const texture = new THREE.DataTexture(permutationTable(seed), 512, 1, THREE.RedFormat, THREE.UnsignedByteType);
  texture.name = 'permutation';
  texture.needsUpdate = true;
  return texture;
}

export function reseedPermTexture(texture: THREE.DataTexture, seed: number): void {
  (texture.image.data as Uint8Array).set(permutationTable(seed));
  texture.needsUpdate = true;
}
