// Temporal reuse: which pixels a frame marches (the cycle, src/shaders/cloud/cycle.glsl), and the
// passes that fill in the rest from the last frame's result (correct.frag, resolve.frag).
import * as THREE from 'three';
import { CYCLES, type Cycle } from '../model/quality';
import { shaders } from '../shaders';
import { draw, fullscreen, disposePass, type Pass } from './pass';

export { CYCLES, type Cycle };
/** The block's side for a cycle: one pixel of each stride × stride block a frame. */
export const strideOf = (cycle: Cycle): number => Math.round(Math.sqrt(cycle));

/** Frame intervals, in scene seconds, between which the history goes from fresh to stale (freshness). */
const FAST_FRAME_S = 1 / 60,
  STEADY_FRAME_S = 1 / 30;

/**
 * How fresh the history is at a frame interval of `stepS` scene seconds (NaN: unknown): 1 at
 * 1/60 s and below, 0 from 1/30 s, linear between. Time paused (0) is fresh: only the camera moves.
 */
export function freshness(stepS: number): number {
  const s = Number.isFinite(stepS) ? Math.abs(stepS) : Infinity;
  return 1 - Math.min(1, Math.max(0, (s - FAST_FRAME_S) / (STEADY_FRAME_S - FAST_FRAME_S)));
}

/**
 * How far past the range of its new neighbours a pixel's history may stay, as a share of that
 * range: at 60 frames a second the history is fresh, and clamping it to neighbours a block apart
 * flattens the detail between them (so the range is widened by half of itself, at 1/60 s and
 * below); from 1/30 s the history is stale enough for the clamp to earn its keep.
 */
export const clipExpansion = (stepS: number): number => 0.5 * freshness(stepS);

/**
 * How much of the change the new samples saw (correct.frag) moves the history: half of it while
 * the history is fresh, where the change is partly the samples' own detail against a resampled
 * history and spreading all of it only blurs; all of it from 1/30 s, where the history's coarse
 * shape has gone stale. Measured: README, Performance.
 */
export const correctionShare = (stepS: number): number => 1 - 0.5 * freshness(stepS);

/**
 * The march's block and this frame's step in the cycle, and the resolve: a pixel marched this
 * frame takes its new value, any other its reprojected history, moved by the change the new
 * samples around it saw. Its output is the cloud at full cloud resolution.
 */
export class TemporalResolve {
  /** Shared with the march: the block's side (1, 2 or 4) and this frame's step in the cycle. */
  readonly stride = { value: 1 };
  readonly cycle = { value: 0 };
  readonly blocks = new THREE.Vector2(1, 1);
  /** Takes a point where it is now to where it was at the last frame: the layer's turn with the planet. */
  readonly rotation = { value: new THREE.Matrix3() };
  private readonly pass;
  private readonly correction: Pass;
  private readonly correctionTarget: THREE.WebGLRenderTarget;
  private readonly history: [THREE.WebGLRenderTarget, THREE.WebGLRenderTarget];
  private readonly viewProjection = new THREE.Matrix4();
  private step = 0;
  private valid = false;

  constructor(
    march: THREE.WebGLRenderTarget,
    resolution: { value: THREE.Vector2 },
    inverseViewProjection: { value: THREE.Matrix4 },
    options: THREE.RenderTargetOptions,
    private readonly canReuse: boolean,
  ) {
    this.history = [new THREE.WebGLRenderTarget(1, 1, options), new THREE.WebGLRenderTarget(1, 1, options)];
    // The change and the samples squared, read through the resolve's spline (bilinear fetches).
    this.correctionTarget = new THREE.WebGLRenderTarget(1, 1, { ...options, count: 2 });
    const shared = {
      uCurrent: { value: march.textures[0] },
      uCurrentDepth: { value: march.textures[1] },
      uHistory: { value: null as THREE.Texture | null },
      uStride: this.stride,
      uCycle: this.cycle,
      uResolution: resolution,
      uInverseViewProjection: inverseViewProjection,
      uPreviousViewProjection: { value: new THREE.Matrix4() },
      uHistoryRotation: this.rotation,
      uHistoryValid: { value: false },
    };
    this.correction = fullscreen('cloud-correct', shaders.cloud.correct, shared);
    this.pass = fullscreen('cloud-resolve', shaders.cloud.resolve, {
      ...shared,
      uCorrection: { value: this.correctionTarget.textures[0] },
      uSquare: { value: this.correctionTarget.textures[1] },
      uBlocks: { value: this.blocks },
      uStill: { value: false },
      uClipExpand: { value: 0 },
      uCorrect: { value: 1 },
    });
  }

  /** The resolve's material, for tests' instrumentation defines. */
  get material(): THREE.ShaderMaterial {
    return this.pass.material;
  }

  /** The resolve's and the correction's materials: both reproject the history, so both take its instrumentation defines. */
  get materials(): THREE.ShaderMaterial[] {
    return [this.pass.material, this.correction.material];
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
    this.step = 0;
  }

  /** Choose this frame's pixels: one of each block of the cycle, or (cycle 1, or not `partial`) all. */
  plan(resolution: THREE.Vector2, cycle: Cycle, partial: boolean): void {
    const stride = partial ? strideOf(cycle) : 1;
    this.stride.value = stride;
    this.cycle.value = stride > 1 ? this.step++ % (stride * stride) : 0;
    this.blocks.set(Math.ceil(resolution.x / stride), Math.ceil(resolution.y / stride));
    if (this.correctionTarget.width !== this.blocks.x || this.correctionTarget.height !== this.blocks.y)
      this.correctionTarget.setSize(this.blocks.x, this.blocks.y);
  }

  /**
   * Combine this frame's march with the history; returns the result. `still`: nothing changed
   * since the last frame but maybe the pixels marched; `stepS`: the scene time since it.
   */
  resolve(renderer: THREE.WebGLRenderer, camera: THREE.Camera, still: boolean, stepS: number): THREE.Texture {
    this.viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    const u = this.pass.material.uniforms;
    const [read, write] = this.history;
    const previous = u.uPreviousViewProjection.value;
    u.uHistory.value = read.texture;
    u.uHistoryValid.value = this.valid;
    u.uStill.value = this.valid && still && previous.equals(this.viewProjection);
    u.uClipExpand.value = clipExpansion(stepS);
    u.uCorrect.value = correctionShare(stepS);
    // Every pixel marched: nothing to correct, nor a range to clamp to.
    if (this.stride.value > 1 && !u.uStill.value) {
      renderer.setRenderTarget(this.correctionTarget);
      draw(renderer, this.correction, camera);
    }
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
    disposePass(this.correction);
    this.correctionTarget.dispose();
    for (const h of this.history) h.dispose();
  }
}
