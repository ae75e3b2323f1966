// The cloud's shadow map, seen from the sun (shadow.frag): what the planet reads to darken the
// ground under the cloud.
import * as THREE from 'three';
import { shaders } from '../shaders';
import { draw, fullscreen, disposePass, type Pass } from './pass';

/** Texels a side, and steps through the box per texel. */
const SHADOW_SIZE = 48;
const SHADOW_STEPS = 24;
/** The layer's map spans the whole shell, so it takes more texels for the same detail; its steps
 * cross the shell's sunward side only. */
const LAYER_SHADOW_SIZE = 64;
const LAYER_SHADOW_STEPS = 12;

const X_AXIS = new THREE.Vector3(1, 0, 0),
  Y_AXIS = new THREE.Vector3(0, 1, 0);

export class ShadowMap {
  /** What the planet's material reads. */
  readonly uniforms;
  readonly pass: Pass<{ uShadowSteps: { value: number }; uShadowOctaves: { value: number } }>;
  private readonly target: THREE.WebGLRenderTarget | null;
  private readonly camera = new THREE.Camera();

  /** `noise`: the density's uniforms; no target without float colour targets (then no shadow). */
  constructor(
    noise: object,
    private readonly sun: { value: THREE.Vector3 },
    center: THREE.Vector3,
    halfSize: THREE.Vector3,
    defines: Record<string, unknown>,
    options: THREE.RenderTargetOptions | null,
  ) {
    this.target = options ? new THREE.WebGLRenderTarget(SHADOW_SIZE, SHADOW_SIZE, options) : null;
    const axes = {
      uShadowRight: { value: new THREE.Vector3() },
      uShadowUp: { value: new THREE.Vector3() },
      uShadowToSun: { value: new THREE.Vector3() },
      uShadowRadius: { value: halfSize.length() },
    };
    this.pass = fullscreen(
      'cloud-shadow',
      shaders.cloud.shadow,
      { ...noise, ...axes, uShadowSteps: { value: SHADOW_STEPS }, uShadowOctaves: { value: 4 } },
      { ...defines },
    );
    this.uniforms = {
      ...axes,
      uCloudShadow: { value: this.target?.texture ?? null },
      uCloudShadows: { value: false },
      uCloudCenter: { value: center.clone() },
    };
  }

  /** What the map covers: a sphere of `radius` about `center`, the box's or the layer's. */
  setVolume(center: THREE.Vector3, radius: number, layer: boolean): void {
    this.uniforms.uCloudCenter.value.copy(center);
    this.uniforms.uShadowRadius.value = radius;
    this.pass.material.uniforms.uShadowSteps.value = layer ? LAYER_SHADOW_STEPS : SHADOW_STEPS;
    const size = layer ? LAYER_SHADOW_SIZE : SHADOW_SIZE;
    this.target?.setSize(size, size);
  }

  set octaves(n: number) {
    this.pass.material.uniforms.uShadowOctaves.value = n;
  }

  /** Draw it for the cloud as it is now (`visible`), before the planet's pass. */
  render(renderer: THREE.WebGLRenderer, visible: boolean): void {
    const u = this.uniforms;
    u.uCloudShadows.value = visible && this.target !== null;
    if (!u.uCloudShadows.value) return;
    const toSun = u.uShadowToSun.value.copy(this.sun.value).normalize();
    // Any axis not along the sun will do for the map's right; the world's up unless the sun is overhead.
    const helper = Math.abs(toSun.y) < 0.9 ? Y_AXIS : X_AXIS;
    u.uShadowRight.value.crossVectors(helper, toSun).normalize();
    u.uShadowUp.value.crossVectors(toSun, u.uShadowRight.value);
    renderer.setRenderTarget(this.target);
    draw(renderer, this.pass, this.camera);
    renderer.setRenderTarget(null);
  }

  dispose(): void {
    disposePass(this.pass);
    this.target?.dispose();
  }
}
