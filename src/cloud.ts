import * as THREE from 'three';
import { MULTI_SCATTER } from './light';
import { PERIODIC_BASES, octaveOffset } from './noise/fbm';
import { GABOR_CONTROLS, tilePeriod, type Params } from './params';
import { gaborUniforms } from './gabor-uniforms';
import { PermTextures, setPeriodDefines } from './perm-texture';
import { shaders } from './shaders';
import type { LevelSettings } from './quality';
import { all, type ParamStore, type Unsubscribe } from './store';

/** Under temporal reuse each frame marches one pixel of each STRIDE×STRIDE block. */
export const STRIDE = 4;

/** The sun's shadow map of the cloud: texels a side, and steps through the box per texel. */
const SHADOW_SIZE = 48;
const SHADOW_STEPS = 24;

/**
 * Baked noise: the basis over one period of its lattice at BAKE_TEXELS_PER_CELL texels a cell, in
 * one half-float channel, at most BAKE_MAX_SIZE a side: 192³ × 2 bytes = 13.5 MiB, twice that
 * while a re-bake is under way (27 MiB, within a phone's 32). The cloud's noise repeats after
 * that period either way, computed or baked, so the two are the same noise: the cloud's Period
 * where set, else BAKE_PERIOD (at frequency 1.6, every 20 units; the box is 2 across).
 */
export const BAKE_PERIOD = 32;
export const BAKE_TEXELS_PER_CELL = 6;
const BAKE_MAX_SIZE = 192;
/**
 * Gabor is always baked: its 27 cells of impulses cost a software renderer minutes at every
 * sample of a march. Over 8 cells (so 64³ texels) at 8 texels a cell (4 a cycle at F0 = 2), the
 * bake takes about a second there.
 */
const GABOR_BAKE_PERIOD = 8;
const GABOR_TEXELS_PER_CELL = 8;
/** A re-bake's share of each frame, in slices. */
const BAKE_SLICES_PER_FRAME = 24;

/** A tileable 3D texture for the baked noise, filtered trilinearly. */
function bakeTarget(size: number): THREE.WebGL3DRenderTarget {
  const target = new THREE.WebGL3DRenderTarget(size, size, size, {
    type: THREE.HalfFloatType,
    format: THREE.RedFormat,
    depthBuffer: false,
    generateMipmaps: false,
    minFilter: THREE.LinearFilter,
    magFilter: THREE.LinearFilter,
    wrapS: THREE.RepeatWrapping,
    wrapT: THREE.RepeatWrapping,
  });
  target.texture.wrapR = THREE.RepeatWrapping;
  target.texture.name = 'cloud-noise';
  return target;
}

/** The cloud's noise lattice: the cells it repeats after, and the bake's size a side. */
export function cloudLattice(values: Params['cloud']): { period: number; size: number } {
  const gabor = values.basis === 'gabor';
  const period = tilePeriod(values) || (gabor ? GABOR_BAKE_PERIOD : BAKE_PERIOD);
  return { period, size: Math.min(BAKE_MAX_SIZE, period * (gabor ? GABOR_TEXELS_PER_CELL : BAKE_TEXELS_PER_CELL)) };
}
/** The cloud parameters its baked basis depends on; the fractal's are applied when it is read. */
const BAKE_INPUTS = ['basis', 'interpolation', 'seed', 'period', 'worleyReturn', 'distance', 'jitter', ...GABOR_CONTROLS].map((k) => `cloud.${k}`);
const MAX_OCTAVES = 10;

const X_AXIS = new THREE.Vector3(1, 0, 0), Y_AXIS = new THREE.Vector3(0, 1, 0);

/** The order the block's pixels are marched in: a 4×4 Bayer matrix, so consecutive frames spread out. */
const BAYER_4 = [0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5];
const OFFSETS: readonly [number, number][] = BAYER_4.map((_, rank) => {
  const i = BAYER_4.indexOf(rank);
  return [i % STRIDE, Math.floor(i / STRIDE)];
});

export interface CloudInputs {
  uSunDirection: { value: THREE.Vector3 };
  uSceneDepth: { value: THREE.Texture | null };
  uInverseViewProjection: { value: THREE.Matrix4 };
}

/** A pass: one fullscreen triangle pair with its material, in its own scene. */
function fullscreen(name: string, fragmentShader: string, uniforms: Record<string, THREE.IUniform>, defines: Record<string, unknown> = {}): THREE.Mesh<THREE.PlaneGeometry, THREE.ShaderMaterial> {
  const mesh = new THREE.Mesh(
    new THREE.PlaneGeometry(2, 2),
    new THREE.ShaderMaterial({
      name,
      glslVersion: THREE.GLSL3,
      vertexShader: shaders.screen.vertex,
      fragmentShader,
      uniforms,
      defines,
      depthTest: false,
      depthWrite: false,
      blending: THREE.NoBlending,
    }),
  );
  mesh.frustumCulled = false;
  mesh.name = name;
  return mesh;
}

/**
 * The raymarched volume, in three passes: the sun's shadow map of it (which the planet reads),
 * the march, and the resolve, which combines the march with the last frame's result.
 *
 * Under temporal reuse the march covers one pixel of each STRIDE×STRIDE block, in a cycle that
 * visits every pixel in STRIDE² frames; the resolve reprojects the rest from the history with
 * the camera's motion. Otherwise the march covers every pixel and the resolve copies it. That
 * needs float colour targets (the history and the depths); without them the cloud marches every
 * pixel every frame and casts no shadow.
 */
export class Cloud {
  /** The march. */
  readonly mesh: THREE.Mesh<THREE.PlaneGeometry, THREE.ShaderMaterial>;
  readonly uniforms;
  /** What the planet reads to darken what lies under the cloud toward the sun. */
  readonly shadowUniforms;
  /** The cloud this frame, premultiplied, at the cloud resolution: the composite's input. */
  readonly output: { value: THREE.Texture | null } = { value: null };
  /** False without float colour targets: then every frame is a full march. */
  readonly canReuse: boolean;
  private readonly resolve: THREE.Mesh<THREE.PlaneGeometry, THREE.ShaderMaterial>;
  private readonly shadow: THREE.Mesh<THREE.PlaneGeometry, THREE.ShaderMaterial>;
  private readonly marchTarget: THREE.WebGLRenderTarget;
  private readonly history: [THREE.WebGLRenderTarget, THREE.WebGLRenderTarget];
  private readonly shadowTarget: THREE.WebGLRenderTarget | null;
  private readonly scene = new THREE.Scene();
  private readonly screenCamera = new THREE.Camera();
  private readonly viewProjection = new THREE.Matrix4();
  private readonly blocks = new THREE.Vector2();
  private readonly perm: PermTextures;
  private readonly stopListening: Unsubscribe;
  /** The baked noise the march reads, and the one the next bake goes into (made when needed). */
  private bakeTargets: [THREE.WebGL3DRenderTarget | null, THREE.WebGL3DRenderTarget | null] = [null, null];
  /** The next slice to bake, or null when no bake is under way. */
  private bakeSlice: number | null = null;
  private bakeMs = 0;
  private readonly bake: THREE.Mesh<THREE.PlaneGeometry, THREE.ShaderMaterial>;
  private bakeDirty = true;
  /** Reference always marches procedural noise. */
  private reference = false;
  /** The last finished bake: its drawing's wall time in ms (each frame's share ends with a
   * readback), and the GPU memory the baked textures hold. */
  lastBake: { ms: number; bytes: number } | null = null;
  /** The cloud's live parameters (the store's own object), read where a choice depends on them. */
  private readonly controls: Params['cloud'];
  private cycle = 0;
  private lattice: { period: number; size: number };
  private time = 0;
  private loop = 0;
  private historyValid = false;
  /** A setting changed since the last frame: the history is no longer exact. */
  private changed = true;
  private previousTime = NaN;

  constructor(store: ParamStore, inputs: CloudInputs, center: THREE.Vector3, halfSize: THREE.Vector3, floatTargets: boolean) {
    this.canReuse = floatTargets;
    // The cloud's noise repeats every lattice period, computed or baked alike.
    this.lattice = cloudLattice(store.params.cloud);
    this.perm = new PermTextures(store.params.cloud.seed as number, this.lattice.period);
    const resolution = { value: new THREE.Vector2(1, 1) };
    const stride = { value: 1 };
    const offset = { value: new THREE.Vector2(0, 0) };
    const gabor = gaborUniforms(store, 'cloud');
    const controls: Record<string, THREE.IUniform> = { ...store.uniforms('cloud'), ...gabor.uniforms };
    const noise = {
      ...controls,
      ...this.perm.uniforms,
      uOctaveOffset: { value: Array.from({ length: MAX_OCTAVES }, () => new THREE.Vector3()) },
      uCenter: { value: center.clone() },
      uHalfSize: { value: halfSize.clone() },
      uAdaptive: { value: true },
      uBakedNoise: { value: null as THREE.Data3DTexture | null },
    };
    this.uniforms = {
      ...noise,
      ...inputs,
      uResolution: resolution,
      uStride: stride,
      uOffset: offset,
      uSteps: { value: 64 },
      uLightSteps: { value: 6 },
      uLightOctaves: { value: 4 },
    };
    const listening = [store.bindUniforms('cloud', this.uniforms), gabor.stop];
    const defines = store.defines('cloud');
    const scatter = {
      MS_ATTENUATION: MULTI_SCATTER.attenuation.toFixed(4),
      MS_CONTRIBUTION: MULTI_SCATTER.contribution.toFixed(4),
      MS_ECCENTRICITY: MULTI_SCATTER.eccentricity.toFixed(4),
    };
    this.mesh = fullscreen('cloud', shaders.cloud.march, this.uniforms, { ...defines, ...scatter });

    const type = floatTargets ? THREE.HalfFloatType : THREE.UnsignedByteType;
    const options = { type, depthBuffer: false, generateMipmaps: false, minFilter: THREE.LinearFilter, magFilter: THREE.LinearFilter };
    this.marchTarget = new THREE.WebGLRenderTarget(1, 1, { ...options, count: 2 });
    this.marchTarget.textures[1]!.minFilter = this.marchTarget.textures[1]!.magFilter = THREE.NearestFilter;
    this.history = [new THREE.WebGLRenderTarget(1, 1, options), new THREE.WebGLRenderTarget(1, 1, options)];
    this.resolve = fullscreen('cloud-resolve', shaders.cloud.resolve, {
      uCurrent: { value: this.marchTarget.textures[0] },
      uCurrentDepth: { value: this.marchTarget.textures[1] },
      uHistory: { value: null },
      uStride: stride,
      uOffset: offset,
      uBlocks: { value: new THREE.Vector2(1, 1) },
      uResolution: resolution,
      uInverseViewProjection: inputs.uInverseViewProjection,
      uPreviousViewProjection: { value: new THREE.Matrix4() },
      uHistoryValid: { value: false },
      uStill: { value: false },
    });

    this.shadowTarget = floatTargets ? new THREE.WebGLRenderTarget(SHADOW_SIZE, SHADOW_SIZE, options) : null;
    const axes = { uShadowRight: { value: new THREE.Vector3() }, uShadowUp: { value: new THREE.Vector3() }, uShadowToSun: { value: new THREE.Vector3() }, uShadowRadius: { value: halfSize.length() } };
    this.shadow = fullscreen('cloud-shadow', shaders.cloud.shadow, { ...noise, ...axes, uShadowSteps: { value: SHADOW_STEPS }, uShadowOctaves: { value: 4 } }, { ...defines });
    this.shadowUniforms = {
      ...axes,
      uCloudShadow: { value: this.shadowTarget?.texture ?? null },
      uCloudShadows: { value: false },
      uCloudCenter: { value: center.clone() },
    };
    this.bake = fullscreen('cloud-bake', shaders.cloud.bake, { ...this.perm.uniforms, ...gabor.uniforms, uSeed: controls.uSeed!, uJitter: controls.uJitter!, uGaborFrequency: controls.uGaborFrequency!, uGaborBandwidth: controls.uGaborBandwidth!, uSlice: { value: 0 }, uTexelsPerCell: { value: 1 } }, { ...defines });
    for (const m of [this.mesh, this.shadow, this.bake]) listening.push(store.bindDefines('cloud', m.material));
    for (const path of BAKE_INPUTS) listening.push(store.on(path, () => (this.bakeDirty = true)));
    this.controls = store.params.cloud;
    for (const path of ['cloud.noiseSource', 'cloud.basis', 'cloud.period']) listening.push(store.on(path, () => this.chooseNoise()));

    this.mesh.visible = store.params.cloud.enabled as boolean;
    this.chooseNoise();
    listening.push(
      store.on('cloud.seed', (seed) => this.perm.reseed(seed as number)),
      store.on('cloud.enabled', (on) => (this.mesh.visible = on as boolean)),
      store.onAny(() => (this.changed = true)),
    );
    this.stopListening = all(listening);
  }

  /** Apply a quality level's march settings (its resolution is the app's business). */
  setLevel(level: LevelSettings, octaves: number, reference = false): void {
    this.reference = reference;
    this.chooseNoise();
    const u = this.uniforms;
    u.uSteps.value = level.steps;
    u.uLightSteps.value = level.lightSteps;
    u.uLightOctaves.value = Math.max(1, octaves - level.lightOctaveDrop);
    u.uAdaptive.value = level.adaptive;
    this.shadow.material.uniforms.uShadowOctaves!.value = u.uLightOctaves.value;
    this.changed = true;
  }

  /** The cloud target's size, in pixels. The history starts over. */
  setSize(width: number, height: number): void {
    this.uniforms.uResolution.value.set(width, height);
    this.marchTarget.setSize(width, height);
    for (const h of this.history) h.setSize(width, height);
    this.historyValid = false;
  }

  /**
   * Draw the cloud for `camera` (its matrices up to date), marching a part of the pixels when
   * `reuse` is asked for and possible, all of them otherwise.
   */
  render(renderer: THREE.WebGLRenderer, camera: THREE.Camera, reuse: boolean): void {
    const visible = this.mesh.visible;
    const partial = reuse && this.canReuse;
    const u = this.uniforms;
    const [ox, oy] = partial ? OFFSETS[this.cycle++ % OFFSETS.length]! : [0, 0];
    u.uStride.value = partial ? STRIDE : 1;
    u.uOffset.value.set(ox, oy);
    const res = u.uResolution.value;
    const blocks = this.blocks.set(Math.ceil(res.x / u.uStride.value), Math.ceil(res.y / u.uStride.value));
    this.viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);

    renderer.setClearColor(0x000000, 0);
    renderer.setRenderTarget(this.marchTarget);
    renderer.clear();
    if (visible) {
      this.marchTarget.viewport.set(0, 0, blocks.x, blocks.y);
      renderer.setRenderTarget(this.marchTarget);
      this.draw(renderer, this.mesh, camera);
      this.marchTarget.viewport.set(0, 0, res.x, res.y);
    }

    const r = this.resolve.material.uniforms;
    const [read, write] = this.history;
    r.uBlocks!.value.copy(blocks);
    r.uHistory!.value = read.texture;
    r.uHistoryValid!.value = this.historyValid;
    r.uStill!.value = this.historyValid && !this.changed && this.previousTime === this.time && r.uPreviousViewProjection!.value.equals(this.viewProjection);
    renderer.setRenderTarget(write);
    this.draw(renderer, this.resolve, camera);
    renderer.setRenderTarget(null);
    this.history.reverse();
    this.output.value = write.texture;

    r.uPreviousViewProjection!.value.copy(this.viewProjection);
    this.previousTime = this.time;
    this.changed = false;
    this.historyValid = this.canReuse;
  }

  /** The march's own target as RGBA bytes (0–255), bottom row first; tests read the march from it. */
  readMarch(renderer: THREE.WebGLRenderer): { width: number; height: number; data: Uint8Array } {
    const { width, height } = this.marchTarget;
    const data = new Uint8Array(width * height * 4);
    if (this.marchTarget.texture.type === THREE.UnsignedByteType) {
      renderer.readRenderTargetPixels(this.marchTarget, 0, 0, width, height, data);
    } else {
      const half = new Uint16Array(width * height * 4);
      renderer.readRenderTargetPixels(this.marchTarget, 0, 0, width, height, half);
      for (let i = 0; i < half.length; i++) data[i] = Math.round(Math.min(1, Math.max(0, THREE.DataUtils.fromHalfFloat(half[i]!))) * 255);
    }
    return { width, height, data };
  }

  /** After a context loss the baked noise and the history are gone. */
  invalidate(): void {
    this.bakeDirty = true;
    this.historyValid = false;
  }

  /** Whether the march reads baked noise now: asked for, possible (float targets, a basis that
   * tiles), and not Reference; Gabor wherever possible, even for Reference (GABOR_BAKE_PERIOD). */
  get baked(): boolean {
    if (!this.canReuse) return false;
    if (this.controls.basis === 'gabor') return true;
    return this.controls.noiseSource === 'baked' && !this.reference && PERIODIC_BASES.includes(this.controls.basis as string);
  }

  /** The noise's time (in noise units) and its loop (0: none): each octave's offset follows. */
  setTime(time: number, loop: number): void {
    if (time === this.time && loop === this.loop) return;
    this.time = time;
    this.loop = loop;
    const offsets = this.uniforms.uOctaveOffset.value;
    offsets.forEach((o, i) => o.fromArray(octaveOffset(i, time, loop)));
  }

  /**
   * Bake the noise where it is read and its inputs changed. The first bake is done at once; a
   * later one goes into a second texture, BAKE_SLICES_PER_FRAME slices a frame, while the march
   * reads the last one, and the two swap when it is done. `finish` completes it now (renderAt).
   * Draw before the shadow map and the march.
   */
  prepare(renderer: THREE.WebGLRenderer, finish: boolean): void {
    if (!this.baked || !this.mesh.visible) return;
    if (this.bakeDirty) {
      this.bakeDirty = false;
      this.bakeSlice = 0;
      this.bakeMs = 0;
    }
    if (this.bakeSlice === null) return;
    const size = this.lattice.size;
    const [front, back] = this.bakeTargets;
    const target = (this.bakeTargets[front ? 1 : 0] = back ?? bakeTarget(size));
    const until = finish || !front ? size : Math.min(size, this.bakeSlice + BAKE_SLICES_PER_FRAME);
    const start = performance.now();
    const slice = this.bake.material.uniforms.uSlice!;
    for (let z = this.bakeSlice; z < until; z++) {
      slice.value = z;
      renderer.setRenderTarget(target, z);
      this.draw(renderer, this.bake, this.screenCamera);
    }
    renderer.setRenderTarget(null);
    const gl = renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    this.bakeMs += performance.now() - start;
    this.bakeSlice = until;
    if (until < size) return;
    // Done: read the new one, bake the next into the old.
    this.bakeTargets = [target, front];
    this.uniforms.uBakedNoise.value = target.texture;
    this.bakeSlice = null;
    this.changed = true;
    const bytes = this.bakeTargets.reduce((n, t) => n + (t ? size ** 3 * 2 : 0), 0);
    this.lastBake = { ms: this.bakeMs, bytes };
  }

  /** The sun's shadow map of the cloud, for the planet's pass: draw it before that. */
  renderShadow(renderer: THREE.WebGLRenderer): void {
    const u = this.shadowUniforms;
    u.uCloudShadows.value = this.mesh.visible && this.shadowTarget !== null;
    if (!u.uCloudShadows.value) return;
    const toSun = u.uShadowToSun.value.copy(this.uniforms.uSunDirection.value).normalize();
    // Any axis not along the sun will do for the map's right; the world's up unless the sun is overhead.
    const helper = Math.abs(toSun.y) < 0.9 ? Y_AXIS : X_AXIS;
    u.uShadowRight.value.crossVectors(helper, toSun).normalize();
    u.uShadowUp.value.crossVectors(toSun, u.uShadowRight.value);
    renderer.setRenderTarget(this.shadowTarget);
    this.draw(renderer, this.shadow, this.screenCamera);
    renderer.setRenderTarget(null);
  }

  /**
   * Compile the march and the shadow map to read the baked texture, or to compute the noise, over
   * the lattice's period. A new period (or size) drops the bakes: the next is made at once, so
   * the march never reads a texture of another period.
   */
  private chooseNoise(): void {
    const lattice = cloudLattice(this.controls);
    if (lattice.period !== this.lattice.period || lattice.size !== this.lattice.size) {
      for (const t of this.bakeTargets) t?.dispose();
      this.bakeTargets = [null, null];
      this.uniforms.uBakedNoise.value = null;
      this.bakeDirty = true;
    }
    this.lattice = lattice;
    this.perm.setPeriod(lattice.period);
    this.bake.material.uniforms.uTexelsPerCell!.value = lattice.size / lattice.period;
    const tile = tilePeriod(this.controls) > 0;
    const baked = this.baked;
    for (const m of [this.mesh.material, this.shadow.material, this.bake.material]) {
      setPeriodDefines(m, lattice.period, tile);
      if (m === this.bake.material) continue;
      const want = baked ? lattice.period : undefined;
      if (m.defines.BAKED_NOISE === want) continue;
      if (want === undefined) delete m.defines.BAKED_NOISE;
      else m.defines.BAKED_NOISE = want;
      m.needsUpdate = true;
    }
    this.changed = true;
  }

  private draw(renderer: THREE.WebGLRenderer, pass: THREE.Mesh, camera: THREE.Camera): void {
    this.scene.add(pass);
    renderer.render(this.scene, camera);
    this.scene.remove(pass);
  }

  dispose(): void {
    this.stopListening();
    for (const m of [this.mesh, this.resolve, this.shadow, this.bake]) {
      m.geometry.dispose();
      m.material.dispose();
    }
    this.marchTarget.dispose();
    for (const h of this.history) h.dispose();
    this.shadowTarget?.dispose();
    for (const t of this.bakeTargets) t?.dispose();
    this.perm.dispose();
  }
}
