import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { Cloud } from './cloud';
import { Planet } from './planet';
import { GpuSampler } from './sampler';
import { shaders } from './shaders';
import type { ParamStore } from './store';

const MAX_PIXEL_RATIO = 2;
const SPIN_RATE = 0.12; // rad per second of scene time
const CLOUD_TIME_SCALE = 0.15; // noise units per second of scene time
const CAMERA_START = new THREE.Vector3(0, 0.35, 3.7);

/**
 * Renderer, passes and clock. Two passes: the planet into an offscreen target with a depth texture,
 * then to the screen the background, the planet's colour and the cloud, which marches up to that depth.
 */
export class NoiseLab {
  readonly renderer: THREE.WebGLRenderer;
  readonly camera = new THREE.PerspectiveCamera(40, 1, 0.1, 100);
  readonly controls: OrbitControls;
  readonly planet: Planet;
  readonly cloud: Cloud;

  /** Scene time in seconds; what every moving thing reads. */
  time = 0;
  /** When set, time stands still here (`?t=`, renderAt). */
  frozenTime: number | null;
  frame = 0;

  private readonly timer = new THREE.Timer();
  private readonly opaque = new THREE.Scene();
  private readonly screen = new THREE.Scene();
  private readonly target: THREE.WebGLRenderTarget;
  private readonly composite: THREE.Mesh<THREE.PlaneGeometry, THREE.ShaderMaterial>;
  private readonly resolution = new THREE.Vector2(1, 1);
  private readonly spin = { base: 0, since: 0 };
  private dirty = true;
  private gpuSampler: GpuSampler | null = null;

  constructor(readonly canvas: HTMLCanvasElement, readonly store: ParamStore, frozenTime: number | null) {
    this.frozenTime = frozenTime;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: false, powerPreference: 'high-performance' });
    this.renderer.autoClear = false;
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO));

    this.target = new THREE.WebGLRenderTarget(1, 1, { depthTexture: new THREE.DepthTexture(1, 1), depthBuffer: true });

    const sun = { value: new THREE.Vector3(1, 0.35, 0.15).normalize() };
    this.planet = new Planet(store, { uSunDirection: sun });
    this.cloud = new Cloud(
      store,
      {
        uSunDirection: sun,
        uSceneDepth: { value: this.target.depthTexture },
        uInverseViewProjection: { value: new THREE.Matrix4() },
        uResolution: { value: this.resolution },
      },
      new THREE.Vector3(0.85, -0.15, 0.55),
      new THREE.Vector3(1.0, 0.55, 0.95),
    );
    this.opaque.add(this.planet.mesh);

    this.composite = new THREE.Mesh(
      new THREE.PlaneGeometry(2, 2),
      new THREE.ShaderMaterial({
        name: 'composite',
        glslVersion: THREE.GLSL3,
        vertexShader: shaders.composite.vertex,
        fragmentShader: shaders.composite.fragment,
        uniforms: { uSceneColor: { value: this.target.texture }, uSceneDepth: { value: this.target.depthTexture } },
        depthTest: false,
        depthWrite: false,
      }),
    );
    this.composite.frustumCulled = false;
    this.screen.add(this.composite, this.cloud.mesh);

    this.camera.position.copy(CAMERA_START);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.minDistance = 1.8;
    this.controls.maxDistance = 12;
    this.controls.enablePan = false;
    this.controls.addEventListener('change', () => this.invalidate());

    store.onAny(() => this.invalidate());
    store.on('view.autoRotate', (on) => {
      // Keep the planet where it is when spinning stops or starts again.
      this.spin.base = this.spinAngle(!on);
      this.spin.since = this.time;
    });
    canvas.addEventListener('webglcontextrestored', () => this.invalidate());
    window.addEventListener('resize', () => this.resize());
    this.timer.connect(document);
    this.resize();
  }

  start(): void {
    this.renderer.setAnimationLoop((timestamp) => this.tick(timestamp));
  }

  invalidate(): void {
    this.dirty = true;
  }

  resize(): void {
    const w = Math.max(1, this.canvas.clientWidth || window.innerWidth);
    const h = Math.max(1, this.canvas.clientHeight || window.innerHeight);
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO));
    this.renderer.setSize(w, h, false);
    this.renderer.getDrawingBufferSize(this.resolution);
    this.target.setSize(this.resolution.x, this.resolution.y);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.invalidate();
  }

  resetView(): void {
    this.camera.position.copy(CAMERA_START);
    this.controls.target.set(0, 0, 0);
    this.controls.update();
  }

  /** Draw one frame at frozen time t; resolves once the GPU has finished it. */
  async renderAt(t: number): Promise<void> {
    this.frozenTime = t;
    this.draw();
    this.sync();
    await new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));
  }

  /** Made on first use: only scripts and tests ask the GPU for raw noise values. */
  get sampler(): GpuSampler {
    return (this.gpuSampler ??= new GpuSampler(this.renderer));
  }

  private tick(timestamp: number): void {
    this.timer.update(timestamp);
    const dt = Math.min(this.timer.getDelta(), 0.25);
    const { speed, paused } = this.store.params.animation;
    if (this.frozenTime === null && !paused && (speed as number) > 0) {
      this.time += dt * (speed as number);
      this.dirty = true;
    }
    if (this.dirty) this.draw();
  }

  private spinAngle(autoRotate: boolean): number {
    return autoRotate ? this.spin.base + (this.time - this.spin.since) * SPIN_RATE : this.spin.base;
  }

  private draw(): void {
    if (this.renderer.getContext().isContextLost()) return;
    if (this.frozenTime !== null) this.time = this.frozenTime;
    this.dirty = false;

    this.planet.mesh.rotation.y = this.spinAngle(this.store.params.view.autoRotate as boolean);
    this.cloud.uniforms.uTime.value = this.time * CLOUD_TIME_SCALE;
    this.camera.updateMatrixWorld();
    this.cloud.uniforms.uInverseViewProjection.value.multiplyMatrices(this.camera.matrixWorld, this.camera.projectionMatrixInverse);

    const r = this.renderer;
    r.setRenderTarget(this.target);
    r.setClearColor(0x000000, 1);
    r.clear();
    r.render(this.opaque, this.camera);
    r.setRenderTarget(null);
    r.render(this.screen, this.camera);

    this.frame++;
    this.canvas.dataset.frame = String(this.frame);
  }

  /** Wait for the GPU: a 1-pixel readback, since gl.finish returns early on SwiftShader. */
  private sync(): void {
    const gl = this.renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  }

  dispose(): void {
    this.renderer.setAnimationLoop(null);
    this.controls.dispose();
    this.gpuSampler?.dispose();
    this.planet.dispose();
    this.cloud.dispose();
    this.composite.geometry.dispose();
    this.composite.material.dispose();
    this.target.dispose();
    this.renderer.dispose();
  }
}
