// The cloud's baked noise (the lecture's explicit noise): its basis, and its erosion's Worley fBm,
// each over one period of its lattice in a tileable 3D texture, filtered trilinearly.
import * as THREE from 'three';
import { shaders } from '../shaders';
import { draw, fullscreen, disposePass, type Pass } from './pass';

/** A re-bake's share of each frame, in slices. */
const BAKE_SLICES_PER_FRAME = 24;
/**
 * The erosion's inverted Worley fBm repeats every EROSION_PERIOD of its cells (erosion.glsl), so
 * 64³ texels hold it at 16 texels a cell of its first octave, 4 of its third: 0.5 MiB.
 */
export const EROSION_PERIOD = 4;
const EROSION_SIZE = 64;

/** A tileable 3D texture, filtered trilinearly. */
function bakeTarget(size: number, name: string): THREE.WebGL3DRenderTarget {
  const target = new THREE.WebGL3DRenderTarget(size, size, size, {
    type: THREE.HalfFloatType,
    format: THREE.RedFormat,
    depthBuffer: false,
    generateMipmaps: false,
    minFilter: THREE.LinearFilter,
    magFilter: THREE.LinearFilter,
    wrapS: THREE.RepeatWrapping,
    wrapT: THREE.RepeatWrapping,
  });
  target.texture.wrapR = THREE.RepeatWrapping;
  target.texture.name = name;
  return target;
}

/** What a bake pass sets between its draws: the slice it writes, and its texels a lattice cell. */
interface SliceUniforms {
  uSlice: { value: number };
  uTexelsPerCell: { value: number };
}

/**
 * Bakes the cloud's basis and its erosion noise on the GPU, by the same GLSL the procedural march
 * calls. The first bake is done at once; a later one of the basis goes into a second texture,
 * BAKE_SLICES_PER_FRAME slices a frame, while the march reads the last one, and the two swap when
 * it is done. The erosion texture is small and always baked at once.
 */
export class NoiseBake {
  /** What the march and the shadow map read. */
  readonly uniforms = {
    uBakedNoise: { value: null as THREE.Data3DTexture | null },
    uBakedErosion: { value: null as THREE.Data3DTexture | null },
  };
  /** The bake passes, whose defines follow the cloud's. */
  readonly passes: readonly Pass[];
  /** The last finished bake of the basis: its drawing's wall time in ms (each frame's share ends
   * with a readback), and the GPU memory the baked textures hold. */
  lastBake: { ms: number; bytes: number } | null = null;
  private readonly basisPass: Pass<SliceUniforms>;
  private readonly erosionPass: Pass<SliceUniforms>;
  /** The baked basis the march reads, and the one the next bake goes into (made when needed). */
  private targets: [THREE.WebGL3DRenderTarget | null, THREE.WebGL3DRenderTarget | null] = [null, null];
  private erosion: THREE.WebGL3DRenderTarget | null = null;
  /** The next slice to bake, or null when no bake is under way. */
  private slice: number | null = null;
  private ms = 0;
  private dirty = true;
  private readonly camera = new THREE.Camera();

  constructor(
    private lattice: { period: number; size: number },
    uniforms: object,
    defines: Record<string, unknown>,
  ) {
    const slice = { uSlice: { value: 0 } };
    this.basisPass = fullscreen(
      'cloud-bake',
      shaders.cloud.bake,
      { ...uniforms, ...slice, uTexelsPerCell: { value: 1 } },
      { ...defines },
    );
    this.erosionPass = fullscreen(
      'cloud-bake-erosion',
      shaders.cloud.bake,
      { ...uniforms, ...slice, uTexelsPerCell: { value: EROSION_SIZE / EROSION_PERIOD } },
      { ...defines, BAKE_EROSION: '' },
    );
    this.passes = [this.basisPass, this.erosionPass];
    this.setLattice(lattice);
  }

  /** Its inputs changed: bake again before the next read. */
  invalidate(): void {
    this.dirty = true;
  }

  /** A new period (or size) drops the bakes: the next is made at once, so the march never reads a texture of another period. */
  setLattice(lattice: { period: number; size: number }): void {
    if (lattice.period !== this.lattice.period || lattice.size !== this.lattice.size) {
      for (const t of this.targets) t?.dispose();
      this.targets = [null, null];
      this.uniforms.uBakedNoise.value = null;
      this.dirty = true;
    }
    this.lattice = lattice;
    this.basisPass.material.uniforms.uTexelsPerCell.value = lattice.size / lattice.period;
  }

  /** Bake what is due: all of it when `finish` or when nothing is baked yet. True when a new bake was swapped in. */
  update(renderer: THREE.WebGLRenderer, finish: boolean): boolean {
    if (this.dirty) {
      this.dirty = false;
      this.slice = 0;
      this.ms = 0;
      this.erosion ??= bakeTarget(EROSION_SIZE, 'cloud-erosion');
      this.drawSlices(renderer, this.erosionPass, this.erosion, 0, EROSION_SIZE);
      this.uniforms.uBakedErosion.value = this.erosion.texture;
    }
    if (this.slice === null) return false;
    const size = this.lattice.size;
    const [front, back] = this.targets;
    const target = (this.targets[front ? 1 : 0] = back ?? bakeTarget(size, 'cloud-noise'));
    const until = finish || !front ? size : Math.min(size, this.slice + BAKE_SLICES_PER_FRAME);
    const start = performance.now();
    this.drawSlices(renderer, this.basisPass, target, this.slice, until);
    const gl = renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    this.ms += performance.now() - start;
    this.slice = until;
    if (until < size) return false;
    // Done: read the new one, bake the next into the old.
    this.targets = [target, front];
    this.uniforms.uBakedNoise.value = target.texture;
    this.slice = null;
    const bytes = this.targets.reduce((n, t) => n + (t ? size ** 3 * 2 : 0), 0) + EROSION_SIZE ** 3 * 2;
    this.lastBake = { ms: this.ms, bytes };
    return true;
  }

  private drawSlices(
    renderer: THREE.WebGLRenderer,
    pass: Pass<SliceUniforms>,
    target: THREE.WebGL3DRenderTarget,
    from: number,
    to: number,
  ): void {
    const slice = pass.material.uniforms.uSlice;
    for (let z = from; z < to; z++) {
      slice.value = z;
      renderer.setRenderTarget(target, z);
      draw(renderer, pass, this.camera);
    }
    renderer.setRenderTarget(null);
  }

  dispose(): void {
    for (const p of this.passes) disposePass(p);
    for (const t of [...this.targets, this.erosion]) t?.dispose();
  }
}
