import * as THREE from 'three';
import type Stats from 'three/addons/libs/stats.module.js';
import { ViewCamera } from './camera';
import { Cloud, VOLUME_INPUTS, type Cycle } from '../cloud';
import { GpuTimer } from '../gpu/timer';
import { sunDirection } from '../model/light';
import { Planet } from '../planet/planet';
import { AutoQuality, BUDGET_MS, SOFTWARE_BUDGET_MS } from './auto';
import { LEVELS, ladderFor, type CycleChoice, type Level, type Quality } from '../model/quality';
import { GpuSampler } from '../gpu/sampler';
import { CustomBasis } from '../gpu/custom-basis';
import { provideGpuNoise } from '../gpu/gpu-noise';
import { shaders } from '../shaders';
import { CLOUD_TIME_SCALE, spinRate } from '../model/clock';
import { Explorer } from '../noise-view/explorer';
import { timedIf } from '../gpu/boot-timing';
import type { Source } from '../model/object-noise';
import { all, type ParamStore, type Unsubscribe } from '../model/store';

const MAX_PIXEL_RATIO = 2;
const MAX_SEQUENCE = 10_000;
const CLOUD_BOX = { center: new THREE.Vector3(0.85, -0.15, 0.55), halfSize: new THREE.Vector3(1.0, 0.55, 0.95) };

/**
 * Renderer, passes and clock. The cloud's shadow map first (src/cloud/), then the planet into
 * an offscreen target with a depth texture; the cloud at the quality level's resolution, marching
 * up to that depth (all of it, or with temporal reuse a part, the rest reprojected); then to the
 * screen the background, the planet and the cloud over them.
 */
export class NoiseLab {
  readonly renderer: THREE.WebGLRenderer;
  readonly view: ViewCamera;
  readonly camera: THREE.PerspectiveCamera;
  readonly planet: Planet;
  readonly cloud: Cloud;
  /** Picks the level and the cycle from the frame time, for the settings that are on Auto (null: none is). */
  auto: AutoQuality | null;

  /** Scene time in seconds; what every moving thing reads. */
  time = 0;
  /** When set, time stands still here (`?t=`, renderAt). */
  frozenTime: number | null;
  frame = 0;
  /** The level the cloud is drawn at now (Auto's pick, or the one chosen). */
  level: Level;
  /** The reuse cycle in use now (Auto's pick, or the one chosen): frames to march every pixel once. */
  cycle: Cycle = 16;

  private readonly timer = new THREE.Timer();
  private readonly software: boolean;
  private readonly opaque = new THREE.Scene();
  private readonly screen = new THREE.Scene();
  private readonly target: THREE.WebGLRenderTarget;
  private readonly composite: THREE.Mesh<THREE.PlaneGeometry, THREE.ShaderMaterial>;
  private readonly resolution = new THREE.Vector2(1, 1);
  private readonly spin = { base: 0, since: 0, rate: 0 };
  private readonly bufferSize = new THREE.Vector2();
  /** The noise view (view.mode 'noise'). */
  readonly explorer: Explorer;
  private dirty = true;
  /** Frames still to draw after the last change, so a picture drawn with temporal reuse
   * converges to the full march (every pixel marched once) when things stop moving. */
  private settle = 0;
  private lastFrameAt: number | null = null;
  /** The fence after the loop's last frame, until the GPU has passed it. */
  private inFlight: WebGLSync | null = null;
  /** Times the loop's frames on the GPU, tagged with the level they were drawn at, for Auto. */
  private readonly frameTimer: GpuTimer<Level>;
  private lastGpuMs: number | null = null;
  private stats: Stats | null = null;
  private gpuSampler: GpuSampler | null = null;
  private readonly listening: Unsubscribe[] = [];
  private readonly onResize = (): void => this.resize();
  private readonly onContextRestored = (): void => {
    // The lost context's fence is gone with it.
    this.inFlight = null;
    this.planet.invalidate();
    this.cloud.invalidate();
    this.explorer.invalidate();
    this.invalidate();
  };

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

  /** The user's GLSL for the custom basis: its checks and its recovery. */
  readonly custom: CustomBasis;

  /** Resolves once the first frame is drawn: what can wait for it (the analysis) waits. */
  readonly firstFrame: Promise<void>;
  private firstDrawn: () => void = () => {};

  /** Called with a readable message when a shader fails to compile. */
  onShaderError: (message: string) => void = () => {};

  constructor(
    readonly canvas: HTMLCanvasElement,
    readonly store: ParamStore,
    frozenTime: number | null,
  ) {
    this.frozenTime = frozenTime;
    this.firstFrame = new Promise((resolve) => (this.firstDrawn = resolve));
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: false, powerPreference: 'high-performance' });
    this.custom = new CustomBasis(store, this.renderer);
    provideGpuNoise((noise, points) => this.sampler.sampleNoise(noise, points));
    this.renderer.debug.onShaderError = (gl, program, vertex, fragment) => {
      if (!this.custom.shaderFailed(gl, vertex, fragment))
        this.onShaderError(describeShaderError(gl, program, vertex, fragment));
    };
    this.renderer.autoClear = false;
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO));

    this.target = new THREE.WebGLRenderTarget(1, 1, { depthTexture: new THREE.DepthTexture(1, 1), depthBuffer: true });

    const sun = { value: new THREE.Vector3() };
    const aimSun = (): void =>
      void sun.value.fromArray(
        sunDirection(store.params.light.azimuth as number, store.params.light.elevation as number),
      );
    aimSun();
    // Baking the planet's height field, the cloud's history and its shadow map need float
    // render targets (EXT_color_buffer_float).
    const floatTargets = this.renderer.extensions.has('EXT_color_buffer_float');
    this.cloud = new Cloud(
      store,
      {
        uSunDirection: sun,
        uSceneDepth: { value: this.target.depthTexture },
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
    this.opaque.add(this.planet.mesh);

    this.composite = new THREE.Mesh(
      new THREE.PlaneGeometry(2, 2),
      new THREE.ShaderMaterial({
        name: 'composite',
        glslVersion: THREE.GLSL3,
        vertexShader: shaders.composite.vertex,
        fragmentShader: shaders.composite.fragment,
        uniforms: {
          uSceneColor: { value: this.target.texture },
          uSceneDepth: { value: this.target.depthTexture },
          uCloud: this.cloud.output,
          uSunDirection: sun,
          uInverseViewProjection: this.cloud.uniforms.uInverseViewProjection,
        },
        depthTest: false,
        depthWrite: false,
      }),
    );
    this.composite.frustumCulled = false;
    this.screen.add(this.composite);

    this.view = new ViewCamera(canvas, this.cloud.volume, () => this.invalidate());
    // The Cloud has its shell from these first (it listened first): frame what it fills now.
    for (const path of VOLUME_INPUTS) this.listening.push(store.on(path, () => this.view.setCloud(this.cloud.volume)));
    // The noise view pans and zooms its slice (src/noise-view/input.ts): the orbit rests meanwhile.
    const showMode = (): void => void (this.view.controls.enabled = store.params.view.mode === 'scene');
    showMode();
    this.listening.push(store.on('view.mode', showMode));
    this.camera = this.view.camera;
    this.frameTimer = new GpuTimer(this.renderer.getContext() as WebGL2RenderingContext);

    // A software renderer cannot reach 30 frames a second at any level: there Auto aims for 10, and never climbs to Ultra.
    const software = /swiftshader|llvmpipe|software/i.test(this.rendererName());
    this.software = software;
    this.auto = this.makeAuto();
    this.level = this.auto?.level ?? (store.params.cloud.quality as Level);

    this.spin.rate = spinRate(store.params.animation.loop as number);
    this.listening.push(
      store.onAny(() => this.invalidate()),
      // The store reports only real changes, so this runs once per start or stop: the planet
      // stays where it is, and a preset that leaves the spin on does not snap it back.
      store.on('view.autoRotate', (on) => {
        this.spin.base = this.spinAngle(!on);
        this.spin.since = this.time;
      }),
      // A new loop changes the spin's rate: it goes on from where the planet is.
      store.on('animation.loop', () => {
        const on = this.store.params.view.autoRotate as boolean;
        this.spin.base = this.spinAngle(on, this.spin.rate);
        this.spin.since = this.time;
        this.spin.rate = spinRate(this.store.params.animation.loop as number);
      }),
      store.on('cloud.quality', () => ((this.auto = this.makeAuto()), this.applyQuality())),
      store.on('cloud.cycle', () => ((this.auto = this.makeAuto()), this.applyQuality())),
      store.on('cloud.octaves', () => this.applyQuality()),
      store.on('view.stats', (on) => this.showStats(on as boolean)),
      store.on('light.azimuth', aimSun),
      store.on('light.elevation', aimSun),
    );
    canvas.addEventListener('webglcontextrestored', this.onContextRestored);
    window.addEventListener('resize', this.onResize);
    this.timer.connect(document);
    this.applyQuality();
    this.showStats(store.params.view.stats as boolean);
    this.resize();
  }

  start(): void {
    this.renderer.setAnimationLoop((timestamp) => this.tick(timestamp));
  }

  invalidate(): void {
    this.dirty = true;
  }

  /** The GPU's name as WebGL reports it (unmasked where the browser allows). */
  rendererName(): string {
    const gl = this.renderer.getContext();
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  }

  resize(): void {
    const w = Math.max(1, this.canvas.clientWidth || window.innerWidth);
    const h = Math.max(1, this.canvas.clientHeight || window.innerHeight);
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO));
    this.renderer.setSize(w, h, false);
    this.renderer.getDrawingBufferSize(this.resolution);
    this.target.setSize(this.resolution.x, this.resolution.y);
    this.sizeCloudTarget();
    this.view.resize(w, h);
  }

  /**
   * Draw one frame at frozen time t, every cloud pixel marched for t (the converged picture,
   * whatever came before); resolves once the GPU has finished it.
   */
  async renderAt(t: number): Promise<void> {
    if (typeof t !== 'number' || !Number.isFinite(t))
      throw new TypeError(`renderAt: t must be a finite number, not ${String(t)}`);
    this.frozenTime = t;
    this.timedDraw(false);
    this.hold();
    await new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));
  }

  /** The canvas now shows what the caller drew: the loop draws again only after a change. */
  private hold(): void {
    this.dirty = false;
    this.settle = 0;
  }

  /**
   * Draw n frames at times t0, t0 + dt, …, as the animation loop draws them while time runs
   * (temporal reuse included), turning the camera `orbit` degrees about the planet's vertical
   * axis between frames. Each frame's wall time ends with a 1-pixel readback. Time stays frozen
   * at the last frame's, so the loop leaves it on the canvas. Auto holds its level meanwhile, so
   * the frames measure that level.
   */
  async renderSequence(t0: number, dt: number, n: number, options: { orbit?: number } | null = {}): Promise<number[]> {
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
    this.cloud.restartCycle();
    for (let i = 0; i < n; i++) {
      if (i > 0 && orbit !== 0) this.view.orbit(orbit);
      this.frozenTime = t0 + i * dt;
      wallMs.push(this.timedDraw(this.reuse));
    }
    // Else the loop would go on converging a live picture (`settle`) and draw a full march over the last frame.
    this.hold();
    await new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));
    return wallMs;
  }

  /**
   * Draw `frames` frames at the current state. Each one's wall time ends with a 1-pixel readback,
   * so the GPU has really finished (gl.finish returns early on SwiftShader); where the browser
   * offers EXT_disjoint_timer_query_webgl2, each frame's GPU time is measured too.
   */
  async profile(frames: number): Promise<{ wallMs: number[]; gpuMs: number[] | null }> {
    const timer = new GpuTimer<null>(this.renderer.getContext() as WebGL2RenderingContext);
    const wallMs: number[] = [];
    for (let i = 0; i < frames; i++) wallMs.push(this.timedDraw(false, timer));
    if (!timer.available) return { wallMs, gpuMs: null };
    const gpuMs = await timer.settle();
    return { wallMs, gpuMs: gpuMs.every((ms) => ms === null) ? null : gpuMs.map((ms) => ms ?? NaN) };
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

  /**
   * Auto for the Quality and Reuse cycle settings (null where neither is Auto, or Reference): its
   * ladder's first step at High (High with a cycle of 16 on the whole ladder), or a chosen level's 16.
   */
  private makeAuto(): AutoQuality | null {
    const { quality, cycle } = this.store.params.cloud;
    const ladder = ladderFor(quality as Quality, cycle as CycleChoice);
    if (!ladder) return null;
    return new AutoQuality(
      ladder.find((s) => s.level === 'high') ?? ladder[0]!,
      this.software ? SOFTWARE_BUDGET_MS : BUDGET_MS,
      this.software,
      ladder,
    );
  }

  private applyQuality(): void {
    const chosen = this.store.params.cloud.quality as Quality;
    const cycle = this.store.params.cloud.cycle as CycleChoice;
    this.level = chosen === 'auto' ? this.auto!.level : chosen;
    this.cycle = cycle !== 'auto' ? (Number(cycle) as Cycle) : (this.auto?.cycle ?? 16);
    this.cloud.setLevel(LEVELS[this.level], this.store.params.cloud.octaves as number);
    this.sizeCloudTarget();
    this.canvas.dataset.quality = this.level;
    this.canvas.dataset.cycle = String(this.cycle);
    this.invalidate();
  }

  private sizeCloudTarget(): void {
    const s = LEVELS[this.level].scale;
    this.cloud.setSize(Math.max(1, Math.round(this.resolution.x * s)), Math.max(1, Math.round(this.resolution.y * s)));
  }

  /** The frame-rate meter (view.stats), fetched the first time it is turned on. */
  private showStats(on: boolean): void {
    if (on && !this.stats) {
      void import('three/addons/libs/stats.module.js').then(
        ({ default: Meter }) => {
          if (!this.store.params.view.stats || this.stats) return;
          this.stats = new Meter();
          this.stats.dom.id = 'stats';
          document.body.append(this.stats.dom);
        },
        (err: unknown) => console.warn(`[noise-lab] the frame-rate meter could not load: ${String(err)}`),
      );
    } else if (!on && this.stats) {
      this.stats.dom.remove();
      this.stats = null;
    }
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
    // A report waits for the GPU to drain (src/gpu/drain.ts): no frame joins the queue
    // meanwhile (time goes on, as over any frame the GPU is slow to give). Auto skips the interval.
    if (this.gpuSampler?.drain.holding) {
      this.lastFrameAt = null;
      return;
    }
    const changed = this.dirty;
    if (!changed && this.settle === 0) {
      this.lastFrameAt = null;
      return;
    }
    // One frame in flight at most: a GPU behind the page is a page whose every change shows late
    // (two frames of the cloud on a software renderer), and a report waits for all of it.
    if (this.gpuBusy()) return;
    const auto = live && this.auto !== null && this.store.params.view.mode === 'scene';
    if (auto) this.frameTimer.begin(this.level);
    // Temporal reuse while time runs or the camera moves; once both stop, a cycle's more frames
    // march every pixel once, and the picture is the full march. Frozen time (?t=) draws it at once.
    const reuse = this.frozenTime === null && this.reuse && this.store.params.view.mode === 'scene';
    this.draw(reuse);
    const gl = this.renderer.getContext() as WebGL2RenderingContext;
    if (!gl.isContextLost()) this.inFlight = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    this.settle = reuse ? (changed ? this.cycle : this.settle - 1) : 0;
    this.frameTimer.end();
    // Auto adapts only while frames run back to back; frozen time holds its level. It judges a
    // frame by its GPU time where the browser measures it (the latest for the current level).
    if (auto) {
      for (const r of this.frameTimer.poll()) if (r.tag === this.level) this.lastGpuMs = r.ms;
      if (
        this.lastFrameAt !== null &&
        this.auto!.observe({ intervalMs: timestamp - this.lastFrameAt, gpuMs: this.lastGpuMs }, timestamp)
      ) {
        this.lastGpuMs = null;
        this.applyQuality();
      }
    }
    this.lastFrameAt = live ? timestamp : null;
    this.stats?.update();
  }

  /** Whether the GPU is still on the loop's last frame (its fence not yet passed). */
  private gpuBusy(): boolean {
    const gl = this.renderer.getContext() as WebGL2RenderingContext;
    if (this.inFlight === null) return false;
    if (!gl.isContextLost() && gl.clientWaitSync(this.inFlight, 0, 0) === gl.TIMEOUT_EXPIRED) return true;
    gl.deleteSync(this.inFlight);
    this.inFlight = null;
    return false;
  }

  /** The cloud's noise (and the noise view's, which reads its offsets) at the scene's time. */
  private syncCloudTime(): void {
    this.cloud.motion.setTime(this.time * CLOUD_TIME_SCALE, (this.store.params.animation.loop as number) * CLOUD_TIME_SCALE);
  }

  private spinAngle(autoRotate: boolean, rate = this.spin.rate): number {
    return autoRotate ? this.spin.base + (this.time - this.spin.since) * rate : this.spin.base;
  }

  private draw(reuse: boolean): void {
    if (this.renderer.getContext().isContextLost()) return;
    if (this.frozenTime !== null) this.time = this.frozenTime;
    this.dirty = false;

    this.planet.mesh.rotation.y = this.spinAngle(this.store.params.view.autoRotate as boolean);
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
    // The first frame's parts are timed (src/gpu/boot-timing.ts): it also compiles and bakes.
    const first = this.frame === 0;
    timedIf(first, 'planet-bake', () => this.planet.update(r));
    timedIf(first, 'cloud-bake', () => this.cloud.prepare(r, !reuse));
    timedIf(first, 'cloud-shadow', () => this.cloud.renderShadow(r));
    r.setClearColor(0x000000, 0);
    r.setRenderTarget(this.target);
    r.clear();
    timedIf(first, 'planet-draw', () => r.render(this.opaque, this.camera));
    timedIf(first, 'cloud-march', () => this.cloud.render(r, this.camera, reuse, this.cycle));
    timedIf(first, 'composite', () => r.render(this.screen, this.camera));
    if (first) timedIf(true, 'first-frame-finish', () => this.sync());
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

  /** Draw a frame and wait for it; its wall time in ms, and its GPU time on `timer` if given. */
  private timedDraw(reuse: boolean, timer?: GpuTimer<null>): number {
    timer?.begin(null);
    const start = performance.now();
    this.draw(reuse);
    timer?.end();
    this.sync();
    return performance.now() - start;
  }

  /** Wait for the GPU: a 1-pixel readback, since gl.finish returns early on SwiftShader. */
  private sync(): void {
    const gl = this.renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  }

  dispose(): void {
    this.renderer.setAnimationLoop(null);
    all(this.listening)();
    window.removeEventListener('resize', this.onResize);
    this.canvas.removeEventListener('webglcontextrestored', this.onContextRestored);
    this.timer.dispose();
    this.frameTimer.dispose();
    this.view.dispose();
    this.gpuSampler?.dispose();
    this.showStats(false);
    this.planet.dispose();
    this.cloud.dispose();
    this.explorer.dispose();
    this.custom.dispose();
    provideGpuNoise(null);
    this.composite.geometry.dispose();
    this.composite.material.dispose();
    this.target.dispose();
    this.renderer.dispose();
  }
}

/** The compiler's complaint, with the offending line of source, for the page to show. */
export function describeShaderError(
  gl: WebGLRenderingContext,
  program: WebGLProgram,
  ...shaders: WebGLShader[]
): string {
  const parts: string[] = [];
  for (const shader of shaders) {
    if (gl.getShaderParameter(shader, gl.COMPILE_STATUS)) continue;
    const kind = gl.getShaderParameter(shader, gl.SHADER_TYPE) === gl.VERTEX_SHADER ? 'vertex' : 'fragment';
    const log = (gl.getShaderInfoLog(shader) ?? '').trim();
    const lines = (gl.getShaderSource(shader) ?? '').split('\n');
    const at = /ERROR:\s*\d+:(\d+)/.exec(log);
    const n = at ? Number(at[1]) : 0;
    parts.push(
      `${kind} shader: ${log}${n > 0 && lines[n - 1] !== undefined ? `\n  line ${n}: ${lines[n - 1]!.trim()}` : ''}`,
    );
  }
  if (parts.length === 0) parts.push(`link: ${(gl.getProgramInfoLog(program) ?? '').trim()}`);
  return `A shader failed to compile.\n${parts.join('\n')}`;
}
