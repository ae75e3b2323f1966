// GPU time per frame from EXT_disjoint_timer_query_webgl2, read back frames later without waiting.

interface TimerExt {
  TIME_ELAPSED_EXT: number;
  GPU_DISJOINT_EXT: number;
}

export interface GpuTime<T> {
  ms: number;
  /** What the caller said the frame was (Auto tags each with its quality level). */
  tag: T;
}

/** One query per timed frame; results come back in order once the GPU has them. */
export class GpuTimer<T> {
  private readonly ext: TimerExt | null;
  private pending: { query: WebGLQuery; tag: T }[] = [];
  private open = false;

  constructor(private readonly gl: WebGL2RenderingContext) {
    this.ext = gl.getExtension('EXT_disjoint_timer_query_webgl2') as TimerExt | null;
  }

  get available(): boolean {
    return this.ext !== null;
  }

  begin(tag: T): void {
    if (!this.ext || this.open || this.gl.isContextLost()) return;
    const query = this.gl.createQuery();
    if (!query) return;
    this.gl.beginQuery(this.ext.TIME_ELAPSED_EXT, query);
    this.pending.push({ query, tag });
    this.open = true;
  }

  end(): void {
    if (!this.ext || !this.open) return;
    this.gl.endQuery(this.ext.TIME_ELAPSED_EXT);
    this.open = false;
  }

  /** The frames whose times have come in since the last call, oldest first. A disjoint event voids them all. */
  poll(): GpuTime<T>[] {
    if (!this.ext || this.pending.length === 0) return [];
    const gl = this.gl;
    if (gl.isContextLost()) {
      this.pending = [];
      return [];
    }
    const done: GpuTime<T>[] = [];
    let n = 0;
    for (const { query, tag } of this.pending) {
      if (this.open && n === this.pending.length - 1) break;
      if (!gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE)) break;
      done.push({ ms: (gl.getQueryParameter(query, gl.QUERY_RESULT) as number) / 1e6, tag });
      gl.deleteQuery(query);
      n++;
    }
    this.pending.splice(0, n);
    return gl.getParameter(this.ext.GPU_DISJOINT_EXT) ? [] : done;
  }

  /** Wait (up to `timeoutMs`) for every frame timed so far; null where the GPU gave no time. */
  async settle(timeoutMs = 5000): Promise<(number | null)[]> {
    const out: (number | null)[] = [];
    const deadline = performance.now() + timeoutMs;
    const expected = this.pending.length;
    while (out.length < expected && performance.now() < deadline) {
      out.push(...this.poll().map((r) => r.ms));
      if (out.length < expected) await new Promise((r) => setTimeout(r, 10));
    }
    this.dispose();
    while (out.length < expected) out.push(null);
    return out;
  }

  dispose(): void {
    if (!this.gl.isContextLost()) this.pending.forEach(({ query }) => this.gl.deleteQuery(query));
    this.pending = [];
  }
}
