// noiseLab.sample behind the console API and the tests: the app's GLSL noise run on the GPU at
// given points (one point a texel, read back as float bits), for conformance with src/noise.
// Beside it: the program and its options (sample-material.ts), the timing (sample-timing.ts) and
// the queue that waits for a drained GPU (drain.ts).
import * as THREE from 'three';
import type { ObjectNoise } from '../model/object-noise';
import type { COMPARES } from '../model/params';
import { GpuDrain } from './drain';
import { PermTextures } from './perm-texture';
import {
  SAMPLE_FUNCTIONS,
  applyOptions,
  sampleMaterial,
  type How,
  type SampleFunction,
  type SampleMaterial,
  type SampleOptions,
} from './sample-material';
import { SampleTiming, timingPoints } from './sample-timing';
import { setUserCode } from './user-code';

export { SAMPLE_FUNCTIONS, type SampleFunction, type SampleOptions } from './sample-material';

/** The sample function of each built-in a basis can be compared with (params.ts COMPARES). */
const COMPARE_FUNCTIONS: Readonly<Record<Compare, SampleFunction>> = {
  perlin: 'perlin',
  value: 'value',
  simplex: 'simplex',
  worley: 'worley',
};
type Compare = (typeof COMPARES)[number];

const WIDTH = 256;
const MAX_POINTS = 1 << 20;

/** Runs the app's GLSL noise on the GPU at given points, for conformance tests against src/noise. */
export class GpuSampler {
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.Camera();
  private readonly quad: THREE.Mesh<THREE.PlaneGeometry, SampleMaterial>;
  private readonly materials: Record<'highp' | 'mediump', SampleMaterial>;
  /** The timing runs' materials by lane, beyond lane 0 (the highp material itself): each keeps its
   * program, so that timing two noises in turn compiles nothing again (about a second a program on
   * SwiftShader). The repeat count is a uniform: one program times both counts. */
  private readonly lanes = new Map<number, SampleMaterial>();
  /** The user's code the next runs carry, or none. It stays on the materials after a call (the
   * built-in paths take it off), so a report's many calls on the same code compile it once. */
  private code: string | null = null;
  private readonly perm = new PermTextures(0);
  private permSeed = 0;

  /** The queue of work for a drained GPU, the app's loop held meanwhile: a report's sampling and timing run there. */
  readonly drain: GpuDrain;
  private readonly timing: SampleTiming;
  /** What prepare() has compiled: material, defines and code. */
  private readonly prepared = new Set<string>();

  constructor(private readonly renderer: THREE.WebGLRenderer) {
    this.materials = { highp: sampleMaterial(this.perm, false), mediump: sampleMaterial(this.perm, true) };
    this.quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), this.materials.highp);
    this.quad.frustumCulled = false;
    this.scene.add(this.quad);
    this.drain = new GpuDrain(renderer);
    this.timing = new SampleTiming({
      renderer,
      upload: (points) => this.upload(points),
      draw: (material, input, target) => this.draw(material, input, target),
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

  /** One run's wall ms on the timing points (src/gpu/sample-timing.ts). */
  private timed(fn: SampleFunction, options: SampleOptions, how: How, count: number): number {
    return this.timing.run(this.configure(fn, options, how), count);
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

  private material(precision: SampleOptions['precision'], lane: number): SampleMaterial {
    if (precision === 'mediump') return this.materials.mediump;
    if (lane === 0) return this.materials.highp;
    let m = this.lanes.get(lane);
    if (!m) this.lanes.set(lane, (m = sampleMaterial(this.perm, false)));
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
  private configure(fn: SampleFunction, options: SampleOptions, how: How): SampleMaterial {
    const material = this.material(options.precision, how.lane ?? 0);
    // Only the highp materials carry code: the sine hash's mediump one never has a custom basis.
    if (material !== this.materials.mediump) setUserCode(material, this.code);
    const seed = applyOptions(material, fn, options, how);
    // Perlin's tables are laid out for the period (src/gpu/perm-texture.ts).
    this.perm.setPeriod(how.lattice);
    if (seed !== this.permSeed) {
      this.perm.reseed(seed);
      this.permSeed = seed;
    }
    return material;
  }

  /** The points drawn through `material` into a target of their own (one value a texel), which
   * the caller reads and then disposes. */
  private drawPoints(
    material: SampleMaterial,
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

  private draw(material: SampleMaterial, input: THREE.DataTexture, target: THREE.WebGLRenderTarget): void {
    material.uniforms.uPoints.value = input;
    this.quad.material = material;
    const previous = this.renderer.getRenderTarget();
    try {
      this.renderer.setRenderTarget(target);
      this.renderer.render(this.scene, this.camera);
    } finally {
      this.renderer.setRenderTarget(previous);
      material.uniforms.uPoints.value = null;
    }
  }

  dispose(): void {
    this.quad.geometry.dispose();
    this.materials.highp.dispose();
    this.materials.mediump.dispose();
    for (const m of this.lanes.values()) m.dispose();
    this.timing.dispose();
    this.perm.dispose();
  }
}
