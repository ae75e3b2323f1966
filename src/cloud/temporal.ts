// Temporal reuse: which pixels a frame marches, and the resolve that fills in the rest from the
// last frame's result (resolve.frag).
import * as THREE from 'three';
import { shaders } from '../shaders';
import { draw, fullscreen, disposePass, type Pass } from './pass';

/** Under temporal reuse each frame marches one pixel of each STRIDE×STRIDE block. */
export const STRIDE = 4;

/** The order the block's pixels are marched in: a 4×4 Bayer matrix, so consecutive frames spread out. */
const BAYER_4 = [0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5];
const OFFSETS: readonly [number, number][] = BAYER_4.map((_, rank) => {
  const i = BAYER_4.indexOf(rank);
  return [i % STRIDE, Math.floor(i / STRIDE)];
});

/** Frame intervals, in scene seconds, between which the history's clamp widens (clipExpansion). */
const FAST_FRAME_S = 1 / 60, STEADY_FRAME_S = 1 / 30;

/**
 * How far past the range of its new neighbours a pixel's history may stay, at a frame interval of
 * `stepS` scene seconds (NaN: unknown). A pixel is marched once every STRIDE² frames; at 60 frames
 * a second its history is fresh, and clamping it to neighbours 4 pixels apart flattens the detail
 * between them (so the range is widened by half of itself, at 1/60 s and below); from 1/30 s the
 * history is stale enough for the clamp to earn its keep. Measured: README, Performance.
 */
export function clipExpansion(stepS: number): number {
  const s = Number.isFinite(stepS) ? Math.abs(stepS) : Infinity;
  return 0.5 * (1 - Math.min(1, Math.max(0, (s - FAST_FRAME_S) / (STEADY_FRAME_S - FAST_FRAME_S))));
}

/**
 * The march's stride and offset this frame, and the resolve: a pixel marched this frame takes its
 * new value, any other its reprojected history. Its output is the cloud at full cloud resolution.
 */
export class TemporalResolve {
  /** Shared with the march: 1, or STRIDE; and which pixel of each block it marches. */
  readonly stride = { value: 1 };
  readonly offset = { value: new THREE.Vector2(0, 0) };
  readonly blocks = new THREE.Vector2(1, 1);
  /** Takes a point where it is now to where it was at the last frame: the layer's turn with the planet. */
  readonly rotation = { value: new THREE.Matrix3() };
  private readonly pass: Pass;
  private readonly history: [THREE.WebGLRenderTarget, THREE.WebGLRenderTarget];
  private readonly viewProjection = new THREE.Matrix4();
  private cycle = 0;
  private valid = false;

  constructor(march: THREE.WebGLRenderTarget, resolution: { value: THREE.Vector2 }, inverseViewProjection: { value: THREE.Matrix4 }, options: THREE.RenderTargetOptions, private readonly canReuse: boolean) {
    this.history = [new THREE.WebGLRenderTarget(1, 1, options), new THREE.WebGLRenderTarget(1, 1, options)];
    this.pass = fullscreen('cloud-resolve', shaders.cloud.resolve, {
      uCurrent: { value: march.textures[0] },
      uCurrentDepth: { value: march.textures[1] },
      uHistory: { value: null },
      uStride: this.stride,
      uOffset: this.offset,
      uBlocks: { value: this.blocks },
      uResolution: resolution,
      uInverseViewProjection: inverseViewProjection,
      uPreviousViewProjection: { value: new THREE.Matrix4() },
      uHistoryRotation: this.rotation,
      uHistoryValid: { value: false },
      uStill: { value: false },
      uClipExpand: { value: 0 },
    });
  }

  /** The resolve's material, for tests' instrumentation defines. */
  get material(): THREE.ShaderMaterial {
    return this.pass.material;
  }

  setSize(width: number, height: number): void {
    for (const h of this.history) h.setSize(width, height);
    this.valid = false;
  }

  /** The history is gone (a context loss). */
  invalidate(): void {
    this.valid = false;
  }

  /** Start the cycle of marched pixels over, so a sequence of frames is the same whatever the loop drew before. */
  restartCycle(): void {
    this.cycle = 0;
  }

  /** Choose this frame's pixels: one of each block when `partial`, else all. */
  plan(resolution: THREE.Vector2, partial: boolean): void {
    const [ox, oy] = partial ? OFFSETS[this.cycle++ % OFFSETS.length]! : [0, 0];
    this.stride.value = partial ? STRIDE : 1;
    this.offset.value.set(ox, oy);
    this.blocks.set(Math.ceil(resolution.x / this.stride.value), Math.ceil(resolution.y / this.stride.value));
  }

  /**
   * Combine this frame's march with the history; returns the result. `still`: nothing changed
   * since the last frame but maybe the pixels marched; `stepS`: the scene time since it.
   */
  resolve(renderer: THREE.WebGLRenderer, camera: THREE.Camera, still: boolean, stepS: number): THREE.Texture {
    this.viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    const u = this.pass.material.uniforms;
    const [read, write] = this.history;
    const previous = u.uPreviousViewProjection!.value as THREE.Matrix4;
    u.uHistory!.value = read.texture;
    u.uHistoryValid!.value = this.valid;
    u.uStill!.value = this.valid && still && previous.equals(this.viewProjection);
    u.uClipExpand!.value = clipExpansion(stepS);
    renderer.setRenderTarget(write);
    draw(renderer, this.pass, camera);
    renderer.setRenderTarget(null);
    this.history.reverse();
    previous.copy(this.viewProjection);
    this.valid = this.canReuse;
    return write.texture;
  }

  dispose(): void {
    disposePass(this.pass);
    for (const h of this.history) h.dispose();
  }
}
