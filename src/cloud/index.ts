// The raymarched cloud: its march (cloud.frag) and how its five passes fit together. Beside
// this file: the baked noise, the shadow map, the temporal resolve (with its correction), the
// motion, the standardisation, the choice of baked or computed noise, and the readback.
import * as THREE from 'three';
import { CLOUD_TIME_SCALE } from '../model/clock';
import { MULTI_SCATTER } from '../model/light';
import { GABOR_CONTROLS, NOISE_INPUTS, fbmOf, tilePeriod, type Params } from '../model/params';
import { followNoise, noiseUniforms } from '../gpu/material';
import { PermTextures, setDefine, setPeriodDefines } from '../gpu/perm-texture';
import { shaders } from '../shaders';
import type { LevelSettings } from '../model/quality';
import { all, type ParamStore, type Unsubscribe } from '../model/store';
import { EROSION_PERIOD, NoiseBake } from './bake';
import { CLIMATE_TABLE } from '../model/climate';
import { cloudLattice, layerShell } from '../model/cloud-shape';
import { CloudMotion } from './motion';
import { noiseDefines, readsBaked } from './noise-choice';
import { draw, fullscreen, disposePass } from './pass';
import { readBytes } from './readback';
import { ShadowMap } from './shadow';
import { standardise } from './standardise';
import { TemporalResolve, type Cycle } from './temporal';
import { VOLUME_INPUTS, boundingSphere, cloudVolume, type CloudBox, type CloudVolume } from './volume';

export { BAKE_PERIOD, BAKE_TEXELS_PER_CELL, cloudLattice } from '../model/cloud-shape';
export { CYCLES, strideOf, type Cycle } from './temporal';

/** The cloud parameters its baked noise depends on; the fractal's are applied when it is read. */
const BAKE_INPUTS = [
  'basis',
  'interpolation',
  'seed',
  'period',
  'worleyReturn',
  'distance',
  'jitter',
  'code',
  ...GABOR_CONTROLS,
].map((k) => `cloud.${k}`);

export { VOLUME_INPUTS, type CloudVolume } from './volume';

export interface CloudInputs {
  uSunDirection: { value: THREE.Vector3 };
  uSceneDepth: { value: THREE.Texture | null };
  uInverseViewProjection: { value: THREE.Matrix4 };
}

/**
 * The raymarched volume, in five passes: the bake of its noise (when its inputs change), the
 * sun's shadow map of it (which the planet reads), the march, the correction (the change the new
 * samples saw) and the resolve, which combines the march with the last frame's result.
 *
 * Under temporal reuse the march covers one pixel of each block (4×4 or 2×2), in a cycle that
 * visits every pixel in 16 or 4 frames; the resolve reprojects the rest from the history with
 * the camera's motion. Otherwise the march covers every pixel and the resolve
 * copies it. That needs float colour targets (the history and the depths); without them the cloud
 * marches every pixel every frame and casts no shadow.
 */
export class Cloud {
  /** The march. */
  readonly mesh;
  readonly uniforms;
  /** What the planet reads to darken what lies under the cloud toward the sun. */
  readonly shadowUniforms;
  /** The cloud this frame, premultiplied, at the cloud resolution: the composite's input. */
  readonly output: { value: THREE.Texture | null } = { value: null };
  /** False without float colour targets: then every frame is a full march. */
  readonly canReuse: boolean;
  /** The temporal resolve (tests instrument its material). */
  readonly resolve: TemporalResolve;
  private readonly shadow: ShadowMap;
  private readonly bake: NoiseBake;
  private readonly marchTarget: THREE.WebGLRenderTarget;
  private readonly perm: PermTextures;
  /** Each octave's drift with time, and the layer's turn with the planet's spin and its flow. */
  readonly motion = new CloudMotion();
  private readonly stopListening: Unsubscribe;
  /** The level computes its noise (Ultra, Reference): no baked texture but Gabor's. */
  private computed = false;
  /** The cloud's live parameters (the store's own object), read where a choice depends on them. */
  private readonly controls: Params['cloud'];
  /** The layer's turn at the last frame. */
  private previousTurn = NaN;
  private readonly rotation = new THREE.Matrix4();
  /** A setting changed since the last frame: the history is no longer exact. */
  private changed = true;
  private previousTime = NaN;

  constructor(
    private readonly store: ParamStore,
    inputs: CloudInputs,
    private readonly box: CloudBox,
    floatTargets: boolean,
  ) {
    const { center, halfSize } = box;
    this.canReuse = floatTargets;
    this.controls = store.params.cloud;
    // The cloud's noise repeats every lattice period, computed or baked alike.
    const lattice = cloudLattice(this.controls);
    this.perm = new PermTextures(this.controls.seed as number, lattice.period);
    const resolution = { value: new THREE.Vector2(1, 1) };
    const controls = noiseUniforms(store, 'cloud', this.perm);
    const defines = { ...store.defines('cloud'), EROSION_PERIOD };
    this.bake = new NoiseBake(lattice, controls.uniforms, defines);
    const noise = {
      ...controls.uniforms,
      ...this.bake.uniforms,
      ...this.motion.uniforms,
      uShell: { value: new THREE.Vector2(1.3, 1.45) },
      uClimate: { value: [...CLIMATE_TABLE] },
      uCenter: { value: center.clone() },
      uHalfSize: { value: halfSize.clone() },
      uAdaptive: { value: true },
      uNoiseMean: { value: 0 },
      uNoiseSpread: { value: 1 },
    };

    const type = floatTargets ? THREE.HalfFloatType : THREE.UnsignedByteType;
    const options = {
      type,
      depthBuffer: false,
      generateMipmaps: false,
      minFilter: THREE.LinearFilter,
      magFilter: THREE.LinearFilter,
    };
    this.marchTarget = new THREE.WebGLRenderTarget(1, 1, { ...options, count: 2 });
    this.resolve = new TemporalResolve(
      this.marchTarget,
      resolution,
      inputs.uInverseViewProjection,
      options,
      floatTargets,
    );

    this.uniforms = {
      ...noise,
      ...inputs,
      uResolution: resolution,
      uStride: this.resolve.stride,
      uCycle: this.resolve.cycle,
      uSteps: { value: 64 },
      uLightSteps: { value: 6 },
      uLightOctaves: { value: 4 },
      uLimbChord: { value: 1 },
      uPlanetShadow: { value: true },
    };
    const listening = [controls.stop];
    const scatter = {
      MS_ATTENUATION: MULTI_SCATTER.attenuation.toFixed(4),
      MS_CONTRIBUTION: MULTI_SCATTER.contribution.toFixed(4),
      MS_ECCENTRICITY: MULTI_SCATTER.eccentricity.toFixed(4),
    };
    this.mesh = fullscreen('cloud', shaders.cloud.march, this.uniforms, { ...defines, ...scatter });
    this.shadow = new ShadowMap(noise, inputs.uSunDirection, center, halfSize, defines, floatTargets ? options : null);
    this.shadowUniforms = this.shadow.uniforms;

    for (const m of this.materials(true)) listening.push(followNoise(store, 'cloud', m));
    for (const path of BAKE_INPUTS) listening.push(store.on(path, () => this.bake.invalidate()));
    for (const key of NOISE_INPUTS)
      listening.push(store.on(`cloud.${key}`, () => (this.standardise(), this.measureOctaves())));
    this.standardise();
    for (const path of ['cloud.noiseSource', 'cloud.basis', 'cloud.period'])
      listening.push(store.on(path, () => this.chooseNoise()));

    this.mesh.visible = this.controls.enabled as boolean;
    this.chooseNoise();
    this.applyShape();
    for (const path of VOLUME_INPUTS) listening.push(store.on(path, () => this.applyShape()));
    listening.push(
      store.on('cloud.enabled', (on) => (this.mesh.visible = on as boolean)),
      store.onAny(() => (this.changed = true)),
    );
    this.stopListening = all(listening);
  }

  /** Where the cloud is now (src/cloud/volume.ts). */
  get volume(): CloudVolume {
    return cloudVolume(this.store.params, this.box);
  }

  /** The last finished bake of the basis: its time and the memory the baked textures hold. */
  get lastBake(): { ms: number; bytes: number } | null {
    return this.bake.lastBake;
  }

  /** Apply a quality level's march settings (its resolution is the app's business). */
  setLevel(level: LevelSettings, octaves: number): void {
    this.computed = level.computed;
    this.chooseNoise();
    const u = this.uniforms;
    u.uSteps.value = level.steps;
    u.uLightSteps.value = level.lightSteps;
    u.uLightOctaves.value = Math.max(1, octaves - level.lightOctaveDrop);
    u.uAdaptive.value = level.adaptive;
    this.shadow.octaves = u.uLightOctaves.value;
    this.changed = true;
  }

  /** The cloud target's size, in pixels. The history starts over. */
  setSize(width: number, height: number): void {
    this.uniforms.uResolution.value.set(width, height);
    this.marchTarget.setSize(width, height);
    this.resolve.setSize(width, height);
  }

  /**
   * Draw the cloud for `camera` (its matrices up to date), marching one pixel in `cycle` when
   * `reuse` is asked for and possible, all of them otherwise.
   */
  render(renderer: THREE.WebGLRenderer, camera: THREE.Camera, reuse: boolean, cycle: Cycle): void {
    const res = this.uniforms.uResolution.value;
    this.resolve.plan(res, cycle, reuse && this.canReuse);
    const blocks = this.resolve.blocks;

    renderer.setClearColor(0x000000, 0);
    renderer.setRenderTarget(this.marchTarget);
    renderer.clear();
    if (this.mesh.visible) {
      this.marchTarget.viewport.set(0, 0, blocks.x, blocks.y);
      renderer.setRenderTarget(this.marchTarget);
      draw(renderer, this.mesh, camera);
      this.marchTarget.viewport.set(0, 0, res.x, res.y);
    }

    const turn = this.uniforms.uLayerTurn.value;
    const time = this.motion.now;
    const still = !this.changed && this.previousTime === time && this.previousTurn === turn;
    // The layer turns with the planet and its flow: its history is where that turn since the last
    // frame put it.
    if (this.controls.shape === 'layer' && Number.isFinite(this.previousTurn))
      this.rotation.makeRotationY(this.previousTurn - turn);
    else this.rotation.identity();
    this.resolve.rotation.value.setFromMatrix4(this.rotation);
    this.output.value = this.resolve.resolve(renderer, camera, still, (time - this.previousTime) / CLOUD_TIME_SCALE);
    this.previousTime = time;
    this.previousTurn = turn;
    this.changed = false;
  }

  /** The next frames march the block's pixels from the first of the cycle. */
  restartCycle(): void {
    this.resolve.restartCycle();
  }

  /** The march's own target as RGBA bytes (0–255), bottom row first; tests read the march from it. */
  readMarch(renderer: THREE.WebGLRenderer): { width: number; height: number; data: Uint8Array } {
    return readBytes(renderer, this.marchTarget);
  }

  /** After a context loss the baked noise and the history are gone. */
  invalidate(): void {
    this.bake.invalidate();
    this.resolve.invalidate();
  }

  /** Whether the march reads baked noise now (src/cloud/noise-choice.ts). */
  get baked(): boolean {
    return readsBaked(this.controls, this.canReuse, this.computed);
  }

  /** Each octave's cells along a radian of the layer's middle: they change with its frequencies and its shell. */
  private measureOctaves(): void {
    const shell = this.uniforms.uShell.value;
    this.motion.measure(fbmOf(this.controls), 0.5 * (shell.x + shell.y));
  }

  /**
   * The box, or the layer's deck, and the code path of the march and the shadow map (not the
   * bakes: the noise is the same).
   */
  private applyShape(): void {
    const layer = this.controls.shape === 'layer';
    const { base, top } = layerShell(this.store.params);
    const u = this.uniforms;
    u.uShell.value.set(base, top);
    u.uLimbChord.value = 2 * Math.sqrt(top * top - base * base);
    u.uPlanetShadow.value = this.store.params.planet.enabled as boolean;
    this.measureOctaves();
    const { center, radius } = boundingSphere(this.volume);
    u.uCenter.value.copy(center);
    this.shadow.setVolume(center, radius, layer);
    for (const m of this.materials(false)) {
      setDefine(m, 'CLOUD_LAYER', layer ? '' : undefined);
      setDefine(m, 'OCTAVE_SPIN', layer ? '' : undefined);
    }
    this.changed = true;
  }

  /** Bake the noise where it is read and its inputs changed (all of it when `finish`). Draw before the shadow map and the march. */
  prepare(renderer: THREE.WebGLRenderer, finish: boolean): void {
    if (!this.baked || !this.mesh.visible) return;
    if (this.bake.update(renderer, finish)) this.changed = true;
  }

  /** The sun's shadow map of the cloud, for the planet's pass: draw it before that. */
  renderShadow(renderer: THREE.WebGLRenderer): void {
    this.shadow.render(renderer, this.mesh.visible);
  }

  /** The fractal's mean and spread, which density.glsl maps to [0, 1] (src/cloud/standardise.ts). */
  private standardise(): void {
    const { mean, spread } = standardise(this.store.params);
    this.uniforms.uNoiseMean.value = mean;
    this.uniforms.uNoiseSpread.value = spread;
  }

  /** The materials that read the cloud's noise: the march, the shadow map and (with `bakes`) the bakes. */
  private materials(bakes: boolean): THREE.ShaderMaterial[] {
    return [this.mesh, this.shadow.pass, ...(bakes ? this.bake.passes : [])].map((p) => p.material);
  }

  /**
   * Compile the march and the shadow map to read the baked textures, or to compute the noise,
   * over the lattice's period.
   */
  private chooseNoise(): void {
    const lattice = cloudLattice(this.controls);
    this.bake.setLattice(lattice);
    this.perm.setPeriod(lattice.period);
    const tile = tilePeriod(this.controls) > 0;
    const baked = this.baked;
    for (const m of this.materials(true)) setPeriodDefines(m, lattice.period, tile);
    const chosen = noiseDefines(baked, this.computed, lattice.period);
    for (const m of this.materials(false))
      for (const [name, value] of Object.entries(chosen)) setDefine(m, name, value);
    this.changed = true;
  }

  dispose(): void {
    this.stopListening();
    disposePass(this.mesh);
    this.resolve.dispose();
    this.shadow.dispose();
    this.bake.dispose();
    this.marchTarget.dispose();
    this.perm.dispose();
  }
}
