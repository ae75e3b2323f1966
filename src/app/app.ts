// The app: the renderer, the planet, the cloud and the noise view, and the loop that draws them
// when something changed. Beside this file: the scene's passes, Auto's driving, the frame fence,
// the spin, the sun, the frame-rate meter, and the frames drawn on request (recording.ts).
import * as THREE from 'three';
import { Cloud, VOLUME_INPUTS } from '../cloud';
import type { Cycle } from '../cloud/temporal';
import { timed } from '../gpu/boot-timing';
import { CustomBasis } from '../gpu/custom-basis';
import { provideGpuNoise } from '../gpu/gpu-noise';
import { GpuSampler } from '../gpu/sampler';
import { GpuTimer } from '../gpu/timer';
import { CLOUD_TIME_SCALE } from '../model/clock';
import type { Source } from '../model/object-noise';
import { LEVELS, type Level } from '../model/quality';
import { all, type ParamStore, type Unsubscribe } from '../model/store';
import { Explorer } from '../noise-view/explorer';
import { Planet } from '../planet/planet';
import type { AutoQuality } from './auto';
import { AutoDriver } from './auto-driver';
import { ViewCamera } from './camera';
import { FrameFence } from './fence';
import { ScenePasses } from './passes';
import type { Recorder } from './recording';
import { describeShaderError } from './shader-error';
import { PlanetSpin } from './spin';
import { StatsMeter } from './stats';
import { sunUniform } from './sun';

const MAX_PIXEL_RATIO = 2;
const CLOUD_BOX = { center: new THREE.Vector3(0.85, -0.15, 0.55), halfSize: new THREE.Vector3(1.0, 0.55, 0.95) };

export class NoiseLab implements Recorder {
  readonly renderer: THREE.WebGLRenderer;
  readonly gl: WebGL2RenderingContext;
  readonly view: ViewCamera;
  readonly camera: THREE.PerspectiveCamera;
  readonly planet: Planet;
  readonly cloud: Cloud;
  /** The noise view (view.mode 'noise'). */
  readonly explorer: Explorer;
  /** The user's GLSL for the custom basis: its checks and its recovery. */
  readonly custom: CustomBasis;

  /** Scene time in seconds; what every moving thing reads. */
  time = 0;
  /** When set, time stands still here (`?t=`, renderAt). */
  frozenTime: number | null;
  frame = 0;
  /** The level the cloud is drawn at now (Auto's pick, or the one chosen). */
  level: Level;
  /** The reuse cycle in use now (Auto's pick, or the one chosen): frames to march every pixel once. */
  cycle: Cycle = 16;

  /** Resolves once the first frame is drawn: what can wait for it (the analysis) waits. */
  readonly firstFrame: Promise<void>;
  /** Called with a readable message when a shader fails to compile. */
  onShaderError: (message: string) => void = () => {};

  private readonly timer = new THREE.Timer();
  private readonly passes: ScenePasses;
  private readonly driver: AutoDriver;
  private readonly fence: FrameFence;
  private readonly spin: PlanetSpin;
  private readonly stats: StatsMeter;
  private readonly resolution = new THREE.Vector2(1, 1);
  private readonly bufferSize = new THREE.Vector2();
  private dirty = true;
  /** Frames still to draw after the last change, so a picture drawn with temporal reuse
   * converges to the full march (every pixel marched once) when things stop moving. */
  private settle = 0;
  private lastFrameAt: number | null = null;
  private gpuSampler: GpuSampler | null = null;
  /** Requests waiting for the recording module (recording()). */
  private loading = 0;
  private firstDrawn: () => void = () => {};
  private readonly listening: Unsubscribe[] = [];
  private readonly onResize = (): void => this.resize();
  private readonly onContextRestored = (): void => {
    this.fence.forget();
    this.planet.invalidate();
    this.cloud.invalidate();
    this.explorer.invalidate();
    this.invalidate();
  };

  constructor(
    readonly canvas: HTMLCanvasElement,
    readonly store: ParamStore,
    frozenTime: number | null,
  ) {
    this.frozenTime = frozenTime;
    this.firstFrame = new Promise((resolve) => (this.firstDrawn = resolve));
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: false, powerPreference: 'high-performance' });
    this.gl = this.renderer.getContext() as WebGL2RenderingContext;
    this.custom = new CustomBasis(store, this.renderer);
    provideGpuNoise((noise, points) => this.sampler.sampleNoise(noise, points));
    this.renderer.debug.onShaderError = (gl, program, vertex, fragment) => {
      if (!this.custom.shaderFailed(gl, vertex, fragment))
        this.onShaderError(describeShaderError(gl, program, vertex, fragment));
    };
    this.renderer.autoClear = false;
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO));

    const target = new THREE.WebGLRenderTarget(1, 1, { depthTexture: new THREE.DepthTexture(1, 1), depthBuffer: true });
    const { sun, stop: stopSun } = sunUniform(store);
    // Baking the planet's height field, the cloud's history and its shadow map need float
    // render targets (EXT_color_buffer_float).
    const floatTargets = this.renderer.extensions.has('EXT_color_buffer_float');
    this.cloud = new Cloud(
      store,
      {
        uSunDirection: sun,
        uSceneDepth: { value: target.depthTexture },
        uInverseViewProjection: { value: new THREE.Matrix4() },
      },
      CLOUD_BOX,
      floatTargets,
    );
    this.planet = new Planet(store, { uSunDirection: sun, ...this.cloud.shadowUniforms }, floatTargets);
    const { uOctaveOffset, uNoiseMean, uNoiseSpread, uClimate } = this.cloud.uniforms;
    this.explorer = new Explorer(
      store,
      { uOctaveOffset, uNoiseMean, uNoiseSpread, uClimate },
      floatTargets && this.renderer.extensions.has('OES_texture_float_linear'),
      () => this.view.framing,
    );
    this.passes = new ScenePasses(this.planet, this.cloud, target, sun);

    this.view = new ViewCamera(canvas, this.cloud.volume, () => this.invalidate());
    // The Cloud has its shell from these first (it listened first): frame what it fills now.
    for (const path of VOLUME_INPUTS) this.listening.push(store.on(path, () => this.view.setCloud(this.cloud.volume)));
    // The noise view pans and zooms its slice (src/noise-view/input.ts): the orbit rests meanwhile.
    const showMode = (): void => void (this.view.controls.enabled = store.params.view.mode === 'scene');
    showMode();
    this.listening.push(store.on('view.mode', showMode));
    this.camera = this.view.camera;
    this.fence = new FrameFence(this.gl);

    const software = /swiftshader|llvmpipe|software/i.test(this.rendererName());
    this.driver = new AutoDriver(store, software, new GpuTimer<string>(this.gl));
    this.level = this.driver.choice.level;

    this.spin = new PlanetSpin(store.params.animation.loop as number);
    this.stats = new StatsMeter(() => store.params.view.stats as boolean);
    this.listening.push(
      store.onAny(() => this.invalidate()),
      // The store reports only real changes, so this runs once per start or stop: the planet
      // stays where it is, and a preset that leaves the spin on does not snap it back.
      store.on('view.autoRotate', (on) => this.spin.toggle(this.time, on as boolean)),
      store.on('animation.loop', (loop) =>
        this.spin.setLoop(this.time, this.store.params.view.autoRotate as boolean, loop as number),
      ),
      store.on('cloud.quality', () => (this.driver.remake(), this.applyQuality())),
      store.on('cloud.cycle', () => (this.driver.remake(), this.applyQuality())),
      store.on('cloud.octaves', () => this.applyQuality()),
      store.on('view.stats', (on) => this.stats.show(on as boolean)),
      stopSun,
    );
    canvas.addEventListener('webglcontextrestored', this.onContextRestored);
    window.addEventListener('resize', this.onResize);
    this.timer.connect(document);
    this.applyQuality();
    this.stats.show(store.params.view.stats as boolean);
    this.resize();
  }

  start(): void {
    this.renderer.setAnimationLoop((timestamp) => this.tick(timestamp));
  }

  invalidate(): void {
    this.dirty = true;
  }

  /** Picks the level and the cycle from the frame time, for the settings that are on Auto (null: none is). */
  get auto(): AutoQuality | null {
    return this.driver.auto;
  }

  /** The GPU's name as WebGL reports it (unmasked where the browser allows). */
  rendererName(): string {
    const gl = this.gl;
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  }

  resize(): void {
    const w = Math.max(1, this.canvas.clientWidth || window.innerWidth);
    const h = Math.max(1, this.canvas.clientHeight || window.innerHeight);
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO));
    this.renderer.setSize(w, h, false);
    this.renderer.getDrawingBufferSize(this.resolution);
    this.passes.target.setSize(this.resolution.x, this.resolution.y);
    this.sizeCloudTarget();
    this.view.resize(w, h);
  }

  /** One strip of an image export: the source's noise at a grid of the view's points (src/noise-view/explorer.ts). */
  renderRegion(
    source: Source,
    origin: readonly [number, number],
    step: number,
    width: number,
    rows: number,
  ): Float32Array {
    this.syncCloudTime();
    return this.explorer.renderRegion(this.renderer, source, origin, step, width, rows);
  }

  // Frames on request, for the tests and the bench (src/app/recording.ts), loaded when first asked for.
  /** A still at frozen time t, converged. */
  async renderAt(t: number): Promise<void> {
    return (await this.recording()).renderAt(this, t);
  }

  /** n frames as the loop draws them while time runs, with their wall times. */
  async renderSequence(t0: number, dt: number, n: number, options: { orbit?: number } | null = {}): Promise<number[]> {
    return (await this.recording()).renderSequence(this, t0, dt, n, options);
  }

  /** `frames` frames at the current state, with their wall and GPU times. */
  async profile(frames: number): Promise<{ wallMs: number[]; gpuMs: number[] | null }> {
    return (await this.recording()).profile(this, frames);
  }

  /** The recording module. The loop draws nothing while it loads, so what a request draws first
   * is the state it was asked in, as if it had been drawn at once. */
  private async recording(): Promise<typeof import('./recording')> {
    this.loading++;
    try {
      return await import('./recording');
    } finally {
      this.loading--;
    }
  }

  /** The current frame as a PNG at the canvas's size. Drawn and read in one task, so the
   * drawing buffer still holds it. */
  savePng(): Promise<Blob> {
    this.draw(false);
    return new Promise((resolve, reject) =>
      this.canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the canvas gave no PNG'))), 'image/png'),
    );
  }

  /** The cloud march's own target as RGBA bytes, bottom row first; tests read the march from it. */
  readCloudTarget(): { width: number; height: number; data: Uint8Array } {
    return this.cloud.readMarch(this.renderer);
  }

  /** Whether frames drawn while time runs reuse the last ones: the setting, where the level allows. */
  get reuse(): boolean {
    return (this.store.params.cloud.temporal as boolean) && !LEVELS[this.level].plain && this.cloud.canReuse;
  }

  /** Made on first use: only scripts and tests ask the GPU for raw noise values. */
  get sampler(): GpuSampler {
    return (this.gpuSampler ??= new GpuSampler(this.renderer));
  }

  hold(): void {
    this.dirty = false;
    this.settle = 0;
  }

  drawAndWait(reuse: boolean, timer?: GpuTimer<null>): number {
    timer?.begin(null);
    const start = performance.now();
    this.draw(reuse);
    timer?.end();
    this.sync();
    return performance.now() - start;
  }

  /** Draw at the level and cycle Auto picks or the settings choose. */
  applyQuality(): void {
    const { level, cycle } = this.driver.choice;
    this.level = level;
    this.cycle = cycle;
    this.cloud.setLevel(LEVELS[level], this.store.params.cloud.octaves as number);
    this.sizeCloudTarget();
    this.canvas.dataset.quality = level;
    this.canvas.dataset.cycle = String(cycle);
    this.invalidate();
  }

  private sizeCloudTarget(): void {
    const s = LEVELS[this.level].scale;
    this.cloud.setSize(Math.max(1, Math.round(this.resolution.x * s)), Math.max(1, Math.round(this.resolution.y * s)));
  }

  private tick(timestamp: number): void {
    this.timer.update(timestamp);
    const dt = Math.min(this.timer.getDelta(), 0.25);
    const { speed, paused } = this.store.params.animation;
    const live = this.frozenTime === null && !paused && (speed as number) > 0;
    if (live) {
      this.time += dt * (speed as number);
      this.dirty = true;
    }
    // A report waits for the GPU to drain (src/gpu/drain.ts), and a request for frames for its
    // module: no frame joins the queue meanwhile (time goes on, as over any frame the GPU is slow
    // to give). Auto skips the interval.
    if (this.gpuSampler?.drain.holding || this.loading > 0) {
      this.lastFrameAt = null;
      return;
    }
    const changed = this.dirty;
    if (!changed && this.settle === 0) {
      this.lastFrameAt = null;
      return;
    }
    if (this.fence.busy) return;
    const auto = live && this.driver.auto !== null && this.store.params.view.mode === 'scene';
    if (auto) this.driver.begin(this.level, this.cycle);
    // Temporal reuse while time runs or the camera moves; once both stop, a cycle's more frames
    // march every pixel once, and the picture is the full march. Frozen time (?t=) draws it at once.
    const reuse = this.frozenTime === null && this.reuse && this.store.params.view.mode === 'scene';
    this.draw(reuse);
    this.fence.set();
    this.settle = reuse ? (changed ? this.cycle : this.settle - 1) : 0;
    this.driver.end();
    // Auto adapts only while frames run back to back; frozen time holds its level.
    const interval = this.lastFrameAt === null ? null : timestamp - this.lastFrameAt;
    if (auto && this.driver.judge(this.level, this.cycle, interval, timestamp)) this.applyQuality();
    this.lastFrameAt = live ? timestamp : null;
    this.stats.update();
  }

  /** The cloud's noise (and the noise view's, which reads its offsets) at the scene's time. */
  private syncCloudTime(): void {
    this.cloud.motion.setTime(
      this.time * CLOUD_TIME_SCALE,
      (this.store.params.animation.loop as number) * CLOUD_TIME_SCALE,
    );
  }

  private draw(reuse: boolean): void {
    if (this.gl.isContextLost()) return;
    if (this.frozenTime !== null) this.time = this.frozenTime;
    this.dirty = false;

    this.planet.mesh.rotation.y = this.spin.angle(this.time, this.store.params.view.autoRotate as boolean);
    this.cloud.motion.setSpin(this.planet.mesh.rotation.y);
    this.syncCloudTime();
    this.camera.updateMatrixWorld();
    this.cloud.uniforms.uInverseViewProjection.value.multiplyMatrices(
      this.camera.matrixWorld,
      this.camera.projectionMatrixInverse,
    );

    const r = this.renderer;
    if (this.store.params.view.mode === 'noise') {
      r.setRenderTarget(null);
      r.getDrawingBufferSize(this.bufferSize);
      this.explorer.render(r, this.bufferSize.x, this.bufferSize.y, this.time);
      this.drawn();
      return;
    }
    const first = this.frame === 0;
    this.passes.draw(r, this.camera, reuse, this.cycle, first);
    if (first) timed('first-frame-finish', () => this.sync());
    this.drawn();
  }

  /** Count a frame drawn; the first is marked (`noise-lab:first-frame`) and resolves firstFrame. */
  private drawn(): void {
    if (this.frame === 0) {
      performance.mark('noise-lab:first-frame');
      this.firstDrawn();
    }
    this.frame++;
    this.canvas.dataset.frame = String(this.frame);
  }

  /** Wait for the GPU: a 1-pixel readback, since gl.finish returns early on SwiftShader. */
  private sync(): void {
    const gl = this.gl;
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  }

  dispose(): void {
    this.renderer.setAnimationLoop(null);
    all(this.listening)();
    window.removeEventListener('resize', this.onResize);
    this.canvas.removeEventListener('webglcontextrestored', this.onContextRestored);
    this.timer.dispose();
    this.driver.dispose();
    this.view.dispose();
    this.gpuSampler?.dispose();
    this.stats.show(false);
    this.planet.dispose();
    this.cloud.dispose();
    this.explorer.dispose();
    this.custom.dispose();
    provideGpuNoise(null);
    this.passes.dispose();
    this.renderer.dispose();
  }
}
