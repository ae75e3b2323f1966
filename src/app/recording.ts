// Frames drawn on request rather than by the loop: a still at a frozen time, a sequence as the
// loop would draw it, and a profile of the current state. The screenshot tests and the bench
// drive the app through these (window.noiseLab.app).
import type { Cloud } from '../cloud';
import { GpuTimer } from '../gpu/timer';
import type { ViewCamera } from './camera';

const MAX_SEQUENCE = 10_000;

/** What recording needs of the app. */
export interface Recorder {
  frozenTime: number | null;
  readonly reuse: boolean;
  readonly cloud: Cloud;
  readonly view: ViewCamera;
  readonly gl: WebGL2RenderingContext;
  /** Draw a frame and wait for it; its wall time in ms, and its GPU time on `timer` if given. */
  drawAndWait(reuse: boolean, timer?: GpuTimer<null>): number;
  /** The canvas shows what was drawn: the loop draws again only after a change. */
  hold(): void;
}

const nextFrame = (): Promise<void> => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));

/**
 * Draw one frame at frozen time t, every cloud pixel marched for t (the converged picture,
 * whatever came before); resolves once the GPU has finished it.
 */
export async function renderAt(app: Recorder, t: number): Promise<void> {
  if (typeof t !== 'number' || !Number.isFinite(t))
    throw new TypeError(`renderAt: t must be a finite number, not ${String(t)}`);
  app.frozenTime = t;
  app.drawAndWait(false);
  app.hold();
  await nextFrame();
}

/**
 * Draw n frames at times t0, t0 + dt, …, as the animation loop draws them while time runs
 * (temporal reuse included), turning the camera `orbit` degrees about the planet's vertical
 * axis between frames. Each frame's wall time ends with a 1-pixel readback. Time stays frozen
 * at the last frame's, so the loop leaves it on the canvas. Auto holds its level meanwhile, so
 * the frames measure that level.
 */
export async function renderSequence(
  app: Recorder,
  t0: number,
  dt: number,
  n: number,
  options: { orbit?: number } | null = {},
): Promise<number[]> {
  const orbit = options?.orbit ?? 0;
  for (const [name, v] of [
    ['t0', t0],
    ['dt', dt],
    ['orbit', orbit],
  ] as const) {
    if (typeof v !== 'number' || !Number.isFinite(v))
      throw new TypeError(`renderSequence: ${name} must be a finite number, not ${String(v)}`);
  }
  if (!Number.isInteger(n) || n < 1 || n > MAX_SEQUENCE)
    throw new RangeError(
      `renderSequence: n must be a whole number of frames from 1 to ${MAX_SEQUENCE}, not ${String(n)}`,
    );
  const wallMs: number[] = [];
  // The same sequence whatever the loop drew before it: its pixels in the cycle's order from the first.
  app.cloud.restartCycle();
  for (let i = 0; i < n; i++) {
    if (i > 0 && orbit !== 0) app.view.orbit(orbit);
    app.frozenTime = t0 + i * dt;
    wallMs.push(app.drawAndWait(app.reuse));
  }
  // Else the loop would go on converging a live picture and draw a full march over the last frame.
  app.hold();
  await nextFrame();
  return wallMs;
}

/**
 * Draw `frames` frames at the current state. Each one's wall time ends with a 1-pixel readback,
 * so the GPU has really finished (gl.finish returns early on SwiftShader); where the browser
 * offers EXT_disjoint_timer_query_webgl2, each frame's GPU time is measured too.
 */
export async function profile(app: Recorder, frames: number): Promise<{ wallMs: number[]; gpuMs: number[] | null }> {
  const timer = new GpuTimer<null>(app.gl);
  const wallMs: number[] = [];
  for (let i = 0; i < frames; i++) wallMs.push(app.drawAndWait(false, timer));
  if (!timer.available) return { wallMs, gpuMs: null };
  const gpuMs = await timer.settle();
  return { wallMs, gpuMs: gpuMs.every((ms) => ms === null) ? null : gpuMs.map((ms) => ms ?? NaN) };
}
