// Work that waits for the GPU to drain, the app's loop drawing nothing meanwhile: a readback waits
// for all the GPU was given before it, and on a software renderer that is a frame or two of the
// cloud, so a report's sampling and timing run here, a piece at a time, the page free meanwhile.
import type * as THREE from 'three';

/** How often it asks whether the GPU has drained, and the most it waits for that (ms). */
const DRAIN_POLL_MS = 2;
const DRAIN_MS = 1000;
/** Work that comes within this long of the loop's being let go waits for a frame first (ms). */
const FAIR_MS = 100;

/** Run `fn` in a task of its own, soon: the page's input and frames may come first. (A chain of
 * zero timeouts waits 4 ms a link after the fifth; a message does not.) */
const soonQueue: Array<() => void> = [];
let soonChannel: MessageChannel | null = null;
function soon(fn: () => void): void {
  if (!soonChannel) {
    soonChannel = new MessageChannel();
    soonChannel.port1.onmessage = () => soonQueue.shift()?.();
  }
  soonQueue.push(fn);
  soonChannel.port2.postMessage(null);
}

/** The queue of work for a drained GPU, and whether the app's loop must hold its frames for it. */
export class GpuDrain {
  /** Work waiting for the GPU to drain, in the order it came. */
  private readonly waiting: Array<() => void> = [];
  /** The app's loop draws nothing: the GPU drains, or has drained for work that runs. */
  private held = false;
  /** When the loop was last let go (ms). */
  private releasedAt = -Infinity;

  constructor(private readonly renderer: THREE.WebGLRenderer) {}

  /** Run `work` once the GPU has finished every frame queued before it, the loop drawing none meanwhile. */
  between<T>(work: () => T): Promise<T> {
    return new Promise<T>((resolve, reject) => {
      this.waiting.push(() => {
        try {
          resolve(work());
        } catch (err) {
          reject(err instanceof Error ? err : new Error(String(err)));
        }
      });
      if (this.waiting.length === 1) this.start();
    });
  }

  /** Whether the app's loop is held: work waits for the GPU to drain, or has just run. */
  get holding(): boolean {
    return this.held;
  }

  /** Work that follows at once (a report's next piece) finds the GPU still drained and the loop
   * held: it waits only for the page to run. Work that comes just after the loop was let go waits
   * for a frame first, so that reports back to back (a slider dragged) let the scene move. */
  private start(): void {
    if (this.held) {
      soon(() => this.runWaiting());
    } else if (performance.now() - this.releasedAt < FAIR_MS) {
      let started = false;
      const go = (): void => {
        if (!started) (started = true), this.drain();
      };
      // After the frame's callbacks (the app's loop among them); a hidden tab draws none.
      requestAnimationFrame(() => setTimeout(go, 0));
      setTimeout(go, FAIR_MS);
    } else this.drain();
  }

  /** A fence after what the GPU has, polled without blocking; once it has passed, the work that waits. */
  private drain(): void {
    this.held = true;
    const gl = this.renderer.getContext() as WebGL2RenderingContext;
    const fence = gl.isContextLost() ? null : gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    gl.flush();
    const since = performance.now();
    const poll = (): void => {
      const status = fence === null ? gl.WAIT_FAILED : gl.clientWaitSync(fence, 0, 0);
      if (status === gl.TIMEOUT_EXPIRED && performance.now() - since < DRAIN_MS) {
        setTimeout(poll, DRAIN_POLL_MS);
        return;
      }
      if (fence !== null) gl.deleteSync(fence);
      this.runWaiting();
    };
    setTimeout(poll, 0);
  }

  private runWaiting(): void {
    for (const run of this.waiting.splice(0)) run();
    // Held until the page has run once: the work's continuation may queue the next piece.
    soon(() => {
      if (this.waiting.length > 0) return;
      this.held = false;
      this.releasedAt = performance.now();
    });
  }
}
