import * as THREE from 'three';
import { permutationTable } from '../noise/perlin';
import { objectNoise, type Source } from '../model/object-noise';
import { all, type ParamStore, type Unsubscribe } from '../model/store';

/**
 * Perlin's table p[] for perlin.glsl, laid out so a cell's 14 lookups take 5 texelFetches:
 * `cell` (256x256 RGBA8) holds p[A], p[A+1], p[B], p[B+1] for each lattice (X, Y), with
 * A = p[X] + Y and B = p[X+1] + Y; `pair` (512x1 RG8) holds p[i], p[i+1]. Seed 0 is Perlin's.
 *
 * With a period P (1 to 256), the noise repeats every P cells: each lattice coordinate is
 * taken mod P before it is hashed, so the corner after P - 1 is 0. Then `cell` holds the same
 * four entries with X + 1 and Y + 1 wrapped, and `pair` (256xP RG8) holds p[i + Z] and
 * p[i + (Z + 1) mod P] at (i, Z): still 5 fetches.
 */
export class PermTextures {
  readonly cell = texture(new Uint8Array(256 * 256 * 4), 256, 256, THREE.RGBAFormat);
  private pairTexture!: THREE.DataTexture;
  private periodCells = -1;
  private seed: number;
  /** The materials' uniforms: they follow a change of period. */
  readonly uniforms: { uPermCell: { value: THREE.DataTexture }; uPermPair: { value: THREE.DataTexture } };

  constructor(seed = 0, period = 0) {
    this.seed = seed;
    this.uniforms = { uPermCell: { value: this.cell }, uPermPair: { value: this.cell } };
    this.setPeriod(period);
  }

  get period(): number {
    return this.periodCells;
  }

  get pair(): THREE.DataTexture {
    return this.pairTexture;
  }

  /** Lay the tables out for another period (0 for none). */
  setPeriod(period: number): void {
    if (period !== 0 && !(Number.isInteger(period) && period >= 1 && period <= 256))
      throw new RangeError(`PermTextures: the period must be a whole number of cells from 1 to 256, not ${period}`);
    if (period === this.periodCells) return;
    this.pairTexture?.dispose();
    this.periodCells = period;
    this.pairTexture = period
      ? texture(new Uint8Array(256 * period * 2), 256, period, THREE.RGFormat)
      : texture(new Uint8Array(512 * 2), 512, 1, THREE.RGFormat);
    this.uniforms.uPermPair.value = this.pairTexture;
    this.reseed(this.seed);
  }

  reseed(seed: number): void {
    this.seed = seed;
    const p = permutationTable(seed);
    const P = this.periodCells || 256;
    const cell = this.cell.image.data as Uint8Array;
    for (let Y = 0; Y < 256; Y++) {
      for (let X = 0; X < 256; X++) {
        const x = X % P,
          y = Y % P,
          y1 = (y + 1) % P;
        const a = p[x]!,
          b = p[(x + 1) % P]!,
          o = (Y * 256 + X) * 4;
        // Unwrapped (P = 256) these are p[A], p[A + 1], p[B], p[B + 1] as Perlin indexes them.
        cell[o] = p[a + y]!;
        cell[o + 1] = p[a + y1]!;
        cell[o + 2] = p[b + y]!;
        cell[o + 3] = p[b + y1]!;
      }
    }
    const pair = this.pairTexture.image.data as Uint8Array;
    if (this.periodCells) {
      for (let Z = 0; Z < P; Z++) {
        for (let i = 0; i < 256; i++) {
          pair[2 * (Z * 256 + i)] = p[i + Z]!;
          pair[2 * (Z * 256 + i) + 1] = p[i + ((Z + 1) % P)]!;
        }
      }
    } else {
      for (let i = 0; i < 512; i++) {
        pair[2 * i] = p[i]!;
        pair[2 * i + 1] = p[(i + 1) & 511]!;
      }
    }
    this.cell.needsUpdate = true;
    this.pairTexture.needsUpdate = true;
  }

  dispose(): void {
    this.cell.dispose();
    this.pairTexture.dispose();
  }
}

function texture(data: Uint8Array, width: number, height: number, format: THREE.PixelFormat): THREE.DataTexture {
  const t = new THREE.DataTexture(data, width, height, format, THREE.UnsignedByteType);
  t.name = 'permutation';
  t.unpackAlignment = 1;
  return t;
}

/**
 * Set a material's period defines: NOISE_PERIOD, the cells the basis's lattice wraps after (0:
 * none), and TILE_OCTAVES, which makes every octave a whole multiple of the first so the fractal
 * repeats too (src/shaders/noise/fbm.glsl). Recompiles only on a change.
 */
export function setPeriodDefines(material: DefinedMaterial, lattice: number, tileOctaves: boolean): void {
  setDefine(material, 'NOISE_PERIOD', lattice || undefined);
  setDefine(material, 'TILE_OCTAVES', tileOctaves ? '' : undefined);
}

type DefinedMaterial = { defines: Record<string, unknown>; needsUpdate: boolean };

/** Set a material's define (undefined removes it); it recompiles only on a change. */
export function setDefine(material: DefinedMaterial, name: string, value: unknown): void {
  const d = material.defines;
  if (d[name] === value) return;
  if (value === undefined) delete d[name];
  else d[name] = value;
  material.needsUpdate = true;
}

/**
 * Keep Perlin's tables and a material's period defines on the object's lattice as its Period and
 * Basis change (simplex does not tile; the cloud's lattice always wraps). The cloud's own passes
 * do this in Cloud.chooseNoise, with their bake.
 */
export function followPeriod(
  store: ParamStore,
  source: Source,
  perm: PermTextures,
  material: { defines: Record<string, unknown>; needsUpdate: boolean },
): Unsubscribe {
  const follow = (): void => {
    const { lattice, tile } = objectNoise(store.params, source);
    perm.setPeriod(lattice);
    setPeriodDefines(material, lattice, tile);
  };
  follow();
  return all([store.on(`${source}.period`, follow), store.on(`${source}.basis`, follow)]);
}
