// GpuDrain.between(): a report's work runs once the GPU has drained, the app's loop drawing
// nothing meanwhile (holding), and a frame goes through between reports given back to back.
// A stand-in WebGL2 context whose fence passes when the test says, and a stand-in display.
import type * as THREE from 'three';
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { GpuDrain } from '../../src/gpu/drain';

const TIMEOUT_EXPIRED = 0x911b,
  CONDITION_SATISFIED = 0x911c,
  WAIT_FAILED = 0x911d;

/** A GPU that is busy until drain() is called; each fence made before then passes at drain(). */
function standInGpu() {
  let busy = true;
  const log: string[] = [];
  const gl = {
    TIMEOUT_EXPIRED,
    CONDITION_SATISFIED,
    WAIT_FAILED,
    SYNC_GPU_COMMANDS_COMPLETE: 0x9117,
    isContextLost: () => false,
    fenceSync: () => (log.push('fence'), {}),
    flush: () => void log.push('flush'),
    clientWaitSync: () => (busy ? TIMEOUT_EXPIRED : CONDITION_SATISFIED),
    deleteSync: () => {},
  };
  const renderer = { getContext: () => gl } as unknown as THREE.WebGLRenderer;
  return { renderer, log, drain: () => void (busy = false), busy: () => void (busy = true) };
}

/** The display: requestAnimationFrame callbacks run when frame() says, as a browser's would. */
let callbacks: FrameRequestCallback[] = [];
const frame = (): void => {
  const now = callbacks.splice(0);
  for (const c of now) c(performance.now());
};
beforeEach(() => {
  callbacks = [];
  globalThis.requestAnimationFrame = (c: FrameRequestCallback): number => callbacks.push(c);
});
afterEach(() => {
  delete (globalThis as { requestAnimationFrame?: unknown }).requestAnimationFrame;
});

const turn = (ms = 0): Promise<void> => new Promise((resolve) => setTimeout(resolve, ms));
/** Until `done()` or `ms` pass, letting timers and message ports run. */
async function until(done: () => boolean, ms = 500): Promise<void> {
  const end = performance.now() + ms;
  while (!done() && performance.now() < end) await turn(1);
}

describe('GpuDrain.between()', () => {
  it('runs work only once the GPU has drained, holding the loop from the call until the page has run once after it', async () => {
    const gpu = standInGpu();
    const drain = new GpuDrain(gpu.renderer);
    const order: string[] = [];
    expect(drain.holding).toBe(false);
    const done = drain.between(() => (order.push('work'), 42));
    // Held at once: the loop's next frame must not join the GPU's queue.
    expect(drain.holding).toBe(true);
    await turn(30);
    // The fence has not passed: the work waits, and the loop stays held.
    expect(order).toEqual([]);
    expect(drain.holding).toBe(true);
    expect(gpu.log.slice(0, 2)).toEqual(['fence', 'flush']);
    order.push('drained');
    gpu.drain();
    expect(await done).toBe(42);
    expect(order).toEqual(['drained', 'work']);
    // Still held right after the work: its continuation may queue the next piece.
    expect(drain.holding).toBe(true);
    await until(() => !drain.holding);
    expect(drain.holding).toBe(false);
  });

  it('runs the next piece at once while still held: no frame, and no second wait for the GPU', async () => {
    const gpu = standInGpu();
    gpu.drain();
    const drain = new GpuDrain(gpu.renderer);
    const pieces: number[] = [];
    let frames = 0;
    // The app's loop: a frame is drawn only while the drain does not hold it (app.ts tick()).
    const loop = (): void => {
      if (!drain.holding) frames++;
    };
    await drain.between(() => pieces.push(1));
    const fences = gpu.log.filter((e) => e === 'fence').length;
    // A report's next piece, queued from the last's continuation: it runs in a task of its own,
    // so the page runs first, but with no wait for a frame or the GPU.
    const next = drain.between(() => pieces.push(2));
    expect(pieces).toEqual([1]);
    await next;
    loop();
    expect(pieces).toEqual([1, 2]);
    expect(frames).toBe(0);
    expect(gpu.log.filter((e) => e === 'fence').length).toBe(fences);
  });

  it("lets a frame through between reports given back to back: the second waits for the display's next frame", async () => {
    const gpu = standInGpu();
    gpu.drain();
    const drain = new GpuDrain(gpu.renderer);
    const order: string[] = [];
    await drain.between(() => order.push('first'));
    await until(() => !drain.holding);
    // Within 100 ms of the loop being let go, another report comes (a slider dragged).
    const second = drain.between(() => order.push('second'));
    expect(drain.holding).toBe(false);
    await turn(10);
    expect(order).toEqual(['first']);
    // The display's frame: the loop's callback, even where it comes after the drain's, finds
    // the drain not holding and draws (the drain drains a task after the frame's callbacks).
    let drew = false;
    callbacks.push(() => (drew = !drain.holding));
    frame();
    await second;
    expect(drew).toBe(true);
    expect(order).toEqual(['first', 'second']);
  });

  it('does not wait on a display that draws no frames (a hidden tab): 100 ms at most', async () => {
    const gpu = standInGpu();
    gpu.drain();
    const drain = new GpuDrain(gpu.renderer);
    await drain.between(() => 0);
    await until(() => !drain.holding);
    const t0 = performance.now();
    await drain.between(() => 0);
    const waited = performance.now() - t0;
    expect(waited).toBeGreaterThanOrEqual(90);
    // Loose above: the timers of a busy 2-core machine run late.
    expect(waited).toBeLessThan(1000);
  });

  it("runs the work after a second at most where the GPU never signals its fence, and rejects with the work's error", async () => {
    const gpu = standInGpu();
    const drain = new GpuDrain(gpu.renderer);
    const t0 = performance.now();
    await expect(
      drain.between(() => {
        throw new Error('lost');
      }),
    ).rejects.toThrow('lost');
    const waited = performance.now() - t0;
    expect(waited).toBeGreaterThanOrEqual(990);
    expect(waited).toBeLessThan(2500);
    await until(() => !drain.holding);
    expect(drain.holding).toBe(false);
  });
});
