import * as THREE from 'three';
import { BASES, FRACTALS, type Basis, type Fractal, type Offsets } from '../noise/fbm';
import type { ObjectNoise } from '../model/object-noise';
import { INTERPOLATIONS, type Interpolation } from '../noise/value';
import { GABOR_DEFAULTS, MAX_IMPULSES, gaborShaderValues } from '../noise/gabor';
import { WORLEY_DISTANCES, WORLEY_RETURNS, type WorleyDistance, type WorleyReturn } from '../noise/worley';
import { PermTextures } from './perm-texture';
import { CLIMATE_TABLE } from '../model/climate';
import { shaders } from '../shaders';
import { setUserCode } from './user-code';
import type { COMPARES } from '../model/params';

export const SAMPLE_FUNCTIONS = [
  'perlin',
  'value',
  'value2',
  'fbm',
  'sineHash',
  'integerHash',
  'simplex',
  'worley',
  'gabor',
  'climate',
] as const;
export type SampleFunction = (typeof SAMPLE_FUNCTIONS)[number];

export interface SampleOptions {
  interpolation?: Interpolation;
  octaves?: number;
  persistence?: number;
  lacunarity?: number;
  frequency?: number;
  basis?: Basis;
  fractal?: Fractal;
  warp?: number;
  seed?: number;
  /** Worley: f1, f2 or f2-f1; euclidean, manhattan or chebyshev; jitter 0–1 (default 1). The
   * function 'worley' returns that distance itself (f1 the nearest feature point's, f2 the second
   * nearest's, f2-f1 their difference); as the basis of 'fbm' it is 2r - 1, as the fractals sum it. */
  return?: WorleyReturn;
  distance?: WorleyDistance;
  jitter?: number;
  /** Gabor: `frequency` is F0, the kernel's cosine frequency in cycles per unit; the orientation
   * in radians, the bandwidth a (1.5–4), impulses per cell (1–32), and isotropic or not. */
  orientation?: number;
  bandwidth?: number;
  impulses?: number;
  isotropic?: boolean;
  /** Gabor's F0 when it is the basis of 'fbm' (whose `frequency` is the fractal's). */
  gaborFrequency?: number;
  /** Lattice cells after which the noise repeats along each axis (1–256; 0 or absent for none): a
   * basis every `period`, a fractal every period / frequency (its octaves whole multiples). */
  period?: number;
  /** 'mediump' applies to the sine hash only: it is the function whose precision story matters. */
  precision?: 'highp' | 'mediump';
}

/** The sample function of each built-in a basis can be compared with (params.ts COMPARES). */
const COMPARE_FUNCTIONS: Readonly<Record<Compare, SampleFunction>> = {
  perlin: 'perlin',
  value: 'value',
  simplex: 'simplex',
  worley: 'worley',
};
type Compare = (typeof COMPARES)[number];

const WIDTH = 256;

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

/** The bench's timing points: the same pseudo-random ones every time, out to ±32. */
function timingPoints(count: number): Float32Array {
  let s = 7;
  return Float32Array.from(
    { length: count * 3 },
    () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296) * 64 - 32,
  );
}
const MAX_POINTS = 1 << 20;

/** How a run lays out its lattice, and its timing lane (timeNoise). */
interface How {
  lattice: number;
  tile: boolean;
  offsets: Offsets;
  repeat?: number;
  lane?: number;
}
/** between(): how often it asks whether the GPU has drained, and the most it waits for that (ms). */
const DRAIN_POLL_MS = 2;
const DRAIN_MS = 1000;
/** Work that comes within this long of the loop's being let go waits for a frame first (ms). */
const FAIR_MS = 100;

function indexOf<T extends string>(list: readonly T[], value: T | undefined, fallback: T, what: string): number {
  const i = list.indexOf(value ?? fallback);
  if (i < 0)
    throw new RangeError(`sample: unknown ${what} ${JSON.stringify(value)}; expected one of ${list.join(', ')}`);
  return i;
}

/** Runs the app's GLSL noise on the GPU at given points, for conformance tests against src/noise. */
export class GpuSampler {
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.Camera();
  private readonly quad: THREE.Mesh<THREE.PlaneGeometry, THREE.ShaderMaterial>;
  private readonly materials: Record<'highp' | 'mediump', THREE.ShaderMaterial>;
  /** The timing runs' materials by lane, beyond lane 0 (the highp material itself): each keeps its
   * program, so that timing two noises in turn compiles nothing again (about a second a program on
   * SwiftShader). The repeat count is a uniform: one program times both counts. */
  private readonly lanes = new Map<number, THREE.ShaderMaterial>();
  private readonly make: () => THREE.ShaderMaterial;
  /** The user's code the next runs carry, or none. It stays on the materials after a call (the
   * built-in paths take it off), so a report's many calls on the same code compile it once. */
  private code: string | null = null;
  private readonly perm = new PermTextures(0);
  private permSeed = 0;

  /** Work waiting for the GPU to drain (between()), in the order it came. */
  private readonly waiting: Array<() => void> = [];
  /** The app's loop draws nothing (between()): the GPU drains, or has drained for work that runs. */
  private held = false;
  /** When the loop was last let go (ms). */
  private releasedAt = -Infinity;
  /** timeNoise()'s points and targets, by count. */
  private readonly timing = new Map<number, { input: THREE.DataTexture; target: THREE.WebGLRenderTarget }>();
  /** What prepare() has compiled: material, defines and code. */
  private readonly prepared = new Set<string>();

  constructor(private readonly renderer: THREE.WebGLRenderer) {
    const make = (mediump: boolean): THREE.ShaderMaterial =>
      new THREE.ShaderMaterial({
        name: mediump ? 'sample-mediump' : 'sample',
        glslVersion: THREE.GLSL3,
        vertexShader: shaders.sample.vertex,
        fragmentShader: shaders.sample.fragment,
        defines: mediump ? { MEDIUMP_HASH: '' } : {},
        uniforms: {
          uPoints: { value: null },
          ...this.perm.uniforms,
          uOctaves: { value: 1 },
          uRepeat: { value: 1 },
          uPersistence: { value: 0.5 },
          uLacunarity: { value: 2 },
          uFrequency: { value: 1 },
          uWarp: { value: 0 },
          uSeed: { value: 0 },
          uJitter: { value: 1 },
          uGaborFrequency: { value: GABOR_DEFAULTS.frequency },
          uGaborBandwidth: { value: GABOR_DEFAULTS.bandwidth },
          uGaborThreshold: { value: 0 },
          uGaborScale: { value: 1 },
          uGaborDirection: { value: new THREE.Vector3(1, 0, 0) },
          uOctaveOffset: { value: Array.from({ length: 10 }, () => new THREE.Vector3()) },
          uClimate: { value: [...CLIMATE_TABLE] },
        },
        depthTest: false,
        depthWrite: false,
        blending: THREE.NoBlending,
      });
    this.materials = { highp: make(false), mediump: make(true) };
    this.make = () => make(false);
    this.quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), this.materials.highp);
    this.quad.frustumCulled = false;
    this.scene.add(this.quad);
  }

  /**
   * Run `work` once the GPU has finished every frame queued before it, the app's loop drawing
   * none meanwhile (`holding`). A readback waits for all the GPU was given before it, and on a
   * software renderer that is one or two frames of the cloud: so a report's sampling and timing
   * go here, a piece at a time, the page free while the GPU drains, and no frame in the timings.
   */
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

  /**
   * Wall ms to evaluate `fn` `repeat` times at each of `count` points, a one-pixel readback
   * included: the bench's cost per sample is the slope between two repeats, so fixed costs cancel.
   * A first run at a few points compiles what needs compiling and waits out the GPU.
   */
  time(fn: SampleFunction, options: SampleOptions, count: number, repeat: number): number {
    this.sample(fn, timingPoints(16), options, repeat);
    const period = options.period ?? 0;
    return this.timed(fn, options, { lattice: period, tile: period > 0, offsets: [], repeat }, count);
  }

  /** time() for an object's noise (its code included), on timing lane `lane`, without time()'s
   * first run: the caller has the GPU idle (between()) and the program compiled (prepare()). */
  timeNoise(noise: ObjectNoise, count: number, repeat: number, lane = 0): number {
    const s = noise.settings;
    this.code = noise.code;
    return this.timed('fbm', { ...s, return: s.worleyReturn }, { ...noise, repeat, lane }, count);
  }

  /** One run's wall ms on time()'s points and a target kept for them (made once a count): its
   * draw and the wait for it, nothing else. */
  private timed(fn: SampleFunction, options: SampleOptions, how: How, count: number): number {
    const material = this.configure(fn, options, how);
    let kept = this.timing.get(count);
    if (!kept) {
      // A few counts at most (a report times each of its two noises at its own).
      if (this.timing.size >= 4) this.disposeTiming();
      this.timing.set(count, (kept = this.upload(timingPoints(count))));
      // A first draw uploads the points: the timed one only draws.
      this.draw(material, kept.input, kept.target);
    }
    const start = performance.now();
    this.draw(material, kept.input, kept.target);
    this.renderer.readRenderTargetPixels(kept.target, 0, 0, 1, 1, new Uint8Array(4));
    return performance.now() - start;
  }

  private disposeTiming(): void {
    for (const { input, target } of this.timing.values()) input.dispose(), target.dispose();
    this.timing.clear();
  }

  /** `fn` at each point; 'worley' is the raw distance, 'fbm' sums the bases the fractals use. */
  sample(fn: SampleFunction, points: Float32Array, options: SampleOptions = {}, repeat = 1): Float32Array {
    const period = options.period ?? 0;
    if (typeof period !== 'number' || !Number.isInteger(period) || period < 0 || period > 256)
      throw new RangeError(
        `sample: period must be a whole number of lattice cells from 0 (none) to 256, not ${String(period)}`,
      );
    if ((options.basis as string) === 'custom')
      throw new RangeError(
        "sample: the custom basis is an object's own code: sample 'planet' or 'cloud' with their basis custom",
      );
    if (period && (fn === 'simplex' || options.basis === 'simplex'))
      throw new RangeError(
        'sample: simplex noise does not tile (its skewed lattice does not repeat along the axes), so it takes no period',
      );
    this.code = null;
    return this.run(fn, points, options, { lattice: period, tile: period > 0, offsets: [], repeat });
  }

  /** Resolves once sampling or timing this noise (on this lane) compiles nothing: the program
   * compiles in the background where the browser can (KHR_parallel_shader_compile). */
  async prepare(noise: ObjectNoise, lane = 0): Promise<void> {
    const s = noise.settings;
    this.code = noise.code;
    const material = this.configure('fbm', { ...s, return: s.worleyReturn }, { ...noise, lane });
    // A material keeps each program it has had: one prepared stays prepared. (Asking three.js
    // again costs its cache key, the whole source, each time.)
    const key = `${material.uuid} ${JSON.stringify(Object.entries(material.defines).sort())} ${noise.code ?? ''}`;
    if (this.prepared.has(key)) return;
    if (this.prepared.size >= 256) this.prepared.clear();
    this.prepared.add(key);
    this.quad.material = material;
    await this.renderer.compileAsync(this.quad, this.camera, this.scene);
  }

  /** An object's noise (src/model/object-noise.ts) at the points: the fBm its shaders compute, procedurally. */
  sampleNoise(noise: ObjectNoise, points: Float32Array): Float32Array {
    const s = noise.settings;
    this.code = noise.code;
    return this.run('fbm', points, { ...s, return: s.worleyReturn }, noise);
  }

  /**
   * The difference layer's values (src/shaders/explorer/explorer.frag) at lattice points q: the
   * object's basis alone (its first octave, one frequency), minus the built-in `compare` there.
   */
  sampleDifference(noise: ObjectNoise, compare: Compare, points: Float32Array): Float32Array {
    const s = noise.settings;
    const how = { lattice: noise.lattice, tile: false, offsets: [] };
    this.code = noise.code;
    const basis = this.run(
      'fbm',
      points,
      { ...s, octaves: 1, frequency: 1, fractal: 'fbm', warp: 0, return: s.worleyReturn },
      how,
    );
    const options: SampleOptions = {
      interpolation: s.interpolation,
      seed: s.seed,
      return: s.worleyReturn,
      distance: s.distance,
      jitter: s.jitter,
    };
    this.code = null;
    const built = this.run(COMPARE_FUNCTIONS[compare], points, options, how);
    return basis.map((v, i) => v - built[i]!);
  }

  private material(precision: SampleOptions['precision'], lane: number): THREE.ShaderMaterial {
    if (precision === 'mediump') return this.materials.mediump;
    if (lane === 0) return this.materials.highp;
    let m = this.lanes.get(lane);
    if (!m) this.lanes.set(lane, (m = this.make()));
    return m;
  }

  private run(fn: SampleFunction, points: Float32Array, options: SampleOptions, how: How): Float32Array {
    const count = this.check(fn, points);
    if (count === 0) return new Float32Array(0);
    const drawn = this.drawPoints(this.configure(fn, options, how), points);
    try {
      const bytes = new Uint8Array(WIDTH * drawn.target.height * 4);
      this.renderer.readRenderTargetPixels(drawn.target, 0, 0, WIDTH, drawn.target.height, bytes);
      return new Float32Array(bytes.buffer).slice(0, count);
    } finally {
      drawn.dispose();
    }
  }

  /** The number of points, once the function and the points are what run() takes. */
  private check(fn: SampleFunction, points: Float32Array): number {
    if (!SAMPLE_FUNCTIONS.includes(fn))
      throw new RangeError(
        `sample: unknown function ${JSON.stringify(fn)}; expected one of ${SAMPLE_FUNCTIONS.join(', ')}`,
      );
    if (!(points instanceof Float32Array) || points.length % 3 !== 0)
      throw new TypeError('sample: points must be a Float32Array of x, y, z triples');
    const count = points.length / 3;
    if (count > MAX_POINTS) throw new RangeError(`sample: at most ${MAX_POINTS} points at a time`);
    return count;
  }

  /** The material for `fn` under these options, its defines and uniforms set, and the tables laid out. */
  private configure(fn: SampleFunction, options: SampleOptions, how: How): THREE.ShaderMaterial {
    const f = SAMPLE_FUNCTIONS.indexOf(fn);
    const { lattice: period, tile, repeat = 1, lane = 0 } = how;
    const material = this.material(options.precision, lane);
    // Only the highp materials carry code: the sine hash's mediump one never has a custom basis.
    if (material !== this.materials.mediump) setUserCode(material, this.code);
    const u = material.uniforms;
    u.uOctaves!.value = options.octaves ?? 8;
    u.uRepeat!.value = Math.max(1, Math.trunc(repeat));
    u.uPersistence!.value = options.persistence ?? 0.5;
    u.uLacunarity!.value = options.lacunarity ?? 2;
    u.uFrequency!.value = options.frequency ?? 1;
    const variant = {
      SAMPLE_FUNCTION: f,
      NOISE_BASIS: indexOf(BASES, options.basis, 'perlin', 'basis'),
      NOISE_INTERPOLATION: indexOf(INTERPOLATIONS, options.interpolation, 'quintic', 'interpolation'),
      NOISE_FRACTAL: indexOf(FRACTALS, options.fractal, 'fbm', 'fractal'),
      WORLEY_RETURN: indexOf(WORLEY_RETURNS, options.return, 'f1', 'return'),
      WORLEY_DISTANCE: indexOf(WORLEY_DISTANCES, options.distance, 'euclidean', 'distance'),
      NOISE_PERIOD: period || undefined,
      TILE_OCTAVES: tile ? '' : undefined,
      GABOR_DIRECTIONS: (options.isotropic ?? GABOR_DEFAULTS.isotropic) ? 0 : 1,
    };
    // F0 is `frequency` for the Gabor function itself, `gaborFrequency` under a fractal (whose own frequency that is).
    if (fn === 'gabor' || options.basis === 'gabor')
      this.setGabor(u, { ...options, frequency: fn === 'gabor' ? options.frequency : options.gaborFrequency });
    for (const [name, value] of Object.entries(variant)) {
      if (material.defines[name] !== value) {
        if (value === undefined) delete material.defines[name];
        else material.defines[name] = value;
        material.needsUpdate = true;
      }
    }
    u.uWarp!.value = options.warp ?? 0;
    (u.uOctaveOffset!.value as THREE.Vector3[]).forEach((o, i) => o.fromArray(how.offsets[i] ?? [0, 0, 0]));
    const jitter = options.jitter ?? 1;
    if (typeof jitter !== 'number' || !(jitter >= 0 && jitter <= 1))
      throw new RangeError(`sample: jitter must be a number from 0 to 1, not ${String(jitter)}`);
    u.uJitter!.value = jitter;
    const seed = Math.trunc(options.seed ?? 0);
    u.uSeed!.value = seed;
    // Perlin's tables are laid out for the period (src/gpu/perm-texture.ts).
    this.perm.setPeriod(period);
    if (seed !== this.permSeed) {
      this.perm.reseed(seed);
      this.permSeed = seed;
    }

    return material;
  }

  /** The points drawn through `material` into a target of their own (one value a texel), which
   * the caller reads and then disposes. */
  private drawPoints(
    material: THREE.ShaderMaterial,
    points: Float32Array,
  ): { target: THREE.WebGLRenderTarget; dispose: () => void } {
    const { input, target } = this.upload(points);
    this.draw(material, input, target);
    // GL keeps what a queued draw reads until the draw is done: the input can go now.
    input.dispose();
    return { target, dispose: () => target.dispose() };
  }

  /** The points as a texture (one a texel, in rows of WIDTH), and a target of the same size. */
  private upload(points: Float32Array): { input: THREE.DataTexture; target: THREE.WebGLRenderTarget } {
    const count = points.length / 3;
    const height = Math.ceil(count / WIDTH);
    const texels = new Float32Array(WIDTH * height * 4);
    for (let i = 0; i < count; i++) {
      texels[4 * i] = points[3 * i]!;
      texels[4 * i + 1] = points[3 * i + 1]!;
      texels[4 * i + 2] = points[3 * i + 2]!;
    }
    const input = new THREE.DataTexture(texels, WIDTH, height, THREE.RGBAFormat, THREE.FloatType);
    input.needsUpdate = true;
    return {
      input,
      target: new THREE.WebGLRenderTarget(WIDTH, height, { depthBuffer: false, type: THREE.UnsignedByteType }),
    };
  }

  private draw(material: THREE.ShaderMaterial, input: THREE.DataTexture, target: THREE.WebGLRenderTarget): void {
    material.uniforms.uPoints!.value = input;
    this.quad.material = material;
    const previous = this.renderer.getRenderTarget();
    try {
      this.renderer.setRenderTarget(target);
      this.renderer.render(this.scene, this.camera);
    } finally {
      this.renderer.setRenderTarget(previous);
      material.uniforms.uPoints!.value = null;
    }
  }

  private setGabor(u: Record<string, THREE.IUniform>, options: SampleOptions): void {
    const g = { ...GABOR_DEFAULTS, ...Object.fromEntries(Object.entries(options).filter(([, v]) => v !== undefined)) };
    const check = (name: string, v: unknown, lo: number, hi: number): number => {
      if (typeof v !== 'number' || !(v >= lo && v <= hi))
        throw new RangeError(`sample: gabor ${name} must be a number from ${lo} to ${hi}, not ${String(v)}`);
      return v;
    };
    const frequency = check('frequency', g.frequency, 0, 16),
      bandwidth = check('bandwidth', g.bandwidth, 1.5, 4);
    const impulses = check('impulses', g.impulses, 1, MAX_IMPULSES),
      orientation = check('orientation', g.orientation, -1e3, 1e3);
    u.uGaborFrequency!.value = frequency;
    u.uGaborBandwidth!.value = bandwidth;
    const { threshold, scale, direction } = gaborShaderValues({ frequency, bandwidth, impulses, orientation });
    u.uGaborThreshold!.value = threshold;
    u.uGaborScale!.value = scale;
    (u.uGaborDirection!.value as THREE.Vector3).fromArray(direction);
  }

  dispose(): void {
    this.quad.geometry.dispose();
    this.materials.highp.dispose();
    this.materials.mediump.dispose();
    for (const m of this.lanes.values()) m.dispose();
    this.disposeTiming();
    this.perm.dispose();
  }
}
