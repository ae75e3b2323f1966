import * as THREE from 'three';
import { createPermTexture, reseedPermTexture } from './perm-texture';
import { shaders } from './shaders';
import type { ParamStore } from './store';

export interface CloudInputs {
  uSunDirection: { value: THREE.Vector3 };
  uSceneDepth: { value: THREE.Texture | null };
  uInverseViewProjection: { value: THREE.Matrix4 };
  uResolution: { value: THREE.Vector2 };
}

/** The raymarched volume, drawn through the back faces of its bounding box. */
export class Cloud {
  readonly mesh: THREE.Mesh<THREE.BoxGeometry, THREE.ShaderMaterial>;
  readonly uniforms;
  private readonly perm: THREE.DataTexture;

  constructor(store: ParamStore, inputs: CloudInputs, center: THREE.Vector3, halfSize: THREE.Vector3) {
    this.perm = createPermTexture(store.params.cloud.seed as number);
    this.uniforms = {
      ...store.uniforms('cloud'),
      ...inputs,
      uPerm: { value: this.perm },
      uTime: { value: 0 },
      uCenter: { value: center.clone() },
      uHalfSize: { value: halfSize.clone() },
      uSteps: { value: 64 },
      uLightSteps: { value: 6 },
    };
    store.bindUniforms('cloud', this.uniforms);
    const material = new THREE.ShaderMaterial({
      name: 'cloud',
      glslVersion: THREE.GLSL3,
      vertexShader: shaders.cloud.vertex,
      fragmentShader: shaders.cloud.fragment,
      uniforms: this.uniforms,
      side: THREE.BackSide,
      transparent: true,
      depthTest: false,
      depthWrite: false,
      blending: THREE.CustomBlending,
      blendSrc: THREE.OneFactor,
      blendDst: THREE.OneMinusSrcAlphaFactor,
      blendSrcAlpha: THREE.OneFactor,
      blendDstAlpha: THREE.OneMinusSrcAlphaFactor,
    });
    this.mesh = new THREE.Mesh(new THREE.BoxGeometry(halfSize.x * 2, halfSize.y * 2, halfSize.z * 2), material);
    this.mesh.name = 'cloud';
    this.mesh.position.copy(center);
    this.mesh.renderOrder = 1;
    this.mesh.visible = store.params.cloud.enabled as boolean;
    store.on('cloud.seed', (seed) => reseedPermTexture(this.perm, seed as number));
    store.on('cloud.enabled', (on) => (this.mesh.visible = on as boolean));
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    this.mesh.material.dispose();
    this.perm.dispose();
  }
}
