// One frame in flight at most: a GPU behind the page is a page whose every change shows late
// (two frames of the cloud on a software renderer), and a report waits for all of it.

export class FrameFence {
  /** The fence after the loop's last frame, until the GPU has passed it. */
  private inFlight: WebGLSync | null = null;

  constructor(private readonly gl: WebGL2RenderingContext) {}

  /** Mark the end of a frame. */
  set(): void {
    if (!this.gl.isContextLost()) this.inFlight = this.gl.fenceSync(this.gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
  }

  /** Whether the GPU is still on the loop's last frame (its fence not yet passed). */
  get busy(): boolean {
    const gl = this.gl;
    if (this.inFlight === null) return false;
    if (!gl.isContextLost() && gl.clientWaitSync(this.inFlight, 0, 0) === gl.TIMEOUT_EXPIRED) return true;
    gl.deleteSync(this.inFlight);
    this.inFlight = null;
    return false;
  }

  /** A lost context's fence is gone with it. */
  forget(): void {
    this.inFlight = null;
  }
}
