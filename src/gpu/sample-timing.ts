// The bench's and the report card's timing of a noise on the GPU: wall ms for a draw over many
// points and a one-pixel readback, on points and targets kept per count, so a timed run only draws.
import type * as THREE from 'three';
import type { SampleMaterial } from './sample-material';

/** What timing needs of the sampler: its points as a texture and a target, and a draw into it. */
export interface SampleDraw {
  upload(points: Float32Array): { input: THREE.DataTexture; target: THREE.WebGLRenderTarget };
  draw(material: SampleMaterial, input: THREE.DataTexture, target: THREE.WebGLRenderTarget): void;
  readonly renderer: THREE.WebGLRenderer;
}

/** The timing points: the same pseudo-random ones every time, out to ±32. */
export function timingPoints(count: number): Float32Array {
  let s = 7;
  return Float32Array.from(
    { length: count * 3 },
    () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296) * 64 - 32,
  );
}

/** A few counts at most are kept (a report times each of its two noises at its own). */
const KEPT_COUNTS = 4;

export class SampleTiming {
  /** The points and targets, by count. */
  private readonly kept = new Map<number, { input: THREE.DataTexture; target: THREE.WebGLRenderTarget }>();

  constructor(private readonly gpu: SampleDraw) {}

  /** One run's wall ms through `material` (set up) on `count` points: its draw and the wait for it, nothing else. */
  run(material: SampleMaterial, count: number): number {
    let kept = this.kept.get(count);
    if (!kept) {
      if (this.kept.size >= KEPT_COUNTS) this.dispose();
      this.kept.set(count, (kept = this.gpu.upload(timingPoints(count))));
      // A first draw uploads the points: the timed one only draws.
      this.gpu.draw(material, kept.input, kept.target);
    }
    const start = performance.now();
    this.gpu.draw(material, kept.input, kept.target);
    this.gpu.renderer.readRenderTargetPixels(kept.target, 0, 0, 1, 1, new Uint8Array(4));
    return performance.now() - start;
  }

  dispose(): void {
    for (const { input, target } of this.kept.values()) input.dispose(), target.dispose();
    this.kept.clear();
  }
}
