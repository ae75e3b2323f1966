import * as THREE from 'three';
import { permutationTable } from './noise/perlin';

/**
 * Perlin's table p[] for perlin.glsl, laid out so a cell's 14 lookups take 5 texelFetches:
 * `cell` (256x256 RGBA8) holds p[A], p[A+1], p[B], p[B+1] for each lattice (X, Y), with
 * A = p[X] + Y and B = p[X+1] + Y; `pair` (512x1 RG8) holds p[i], p[i+1]. Seed 0 is Perlin's.
 */
export class PermTextures {
  readonly cell = texture(new Uint8Array(256 * 256 * 4), 256, 256, THREE.RGBAFormat);
  readonly pair = texture(new Uint8Array(512 * 2), 512, 1, THREE.RGFormat);

  constructor(seed = 0) {
    this.reseed(seed);
  }

  get uniforms(): { uPermCell: { value: THREE.DataTexture }; uPermPair: { value: THREE.DataTexture } } {
    return { uPermCell: { value: this.cell }, uPermPair: { value: this.pair } };
  }

  reseed(seed: number): void {
    const p = permutationTable(seed);
    const cell = this.cell.image.data as Uint8Array;
    for (let Y = 0; Y < 256; Y++) {
      for (let X = 0; X < 256; X++) {
        const A = p[X]! + Y, B = p[X + 1]! + Y, o = (Y * 256 + X) * 4;
        cell[o] = p[A]!;
        cell[o + 1] = p[A + 1]!;
        cell[o + 2] = p[B]!;
        cell[o + 3] = p[B + 1]!;
      }
    }
    const pair = this.pair.image.data as Uint8Array;
    for (let i = 0; i < 512; i++) {
      pair[2 * i] = p[i]!;
      pair[2 * i + 1] = p[(i + 1) & 511]!;
    }
    this.cell.needsUpdate = true;
    this.pair.needsUpdate = true;
  }

  dispose(): void {
    this.cell.dispose();
    this.pair.dispose();
  }
}

function texture(data: Uint8Array, width: number, height: number, format: THREE.PixelFormat): THREE.DataTexture {
  const t = new THREE.DataTexture(data, width, height, format, THREE.UnsignedByteType);
  t.name = 'permutation';
  t.unpackAlignment = 1;
  return t;
}
