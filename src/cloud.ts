import * as THREE from 'three';
import { PermTextures } from './perm-texture';
import { shaders } from './shaders';
import type { LevelSettings } from './quality';
import { all, type ParamStore, type Unsubscribe } from './store';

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
  private readonly perm: PermTextures;
  private readonly stopListening: Unsubscribe;

  constructor(store: ParamStore, inputs: CloudInputs, center: THREE.Vector3, halfSize: THREE.Vector3) {
    this.perm = new PermTextures(store.params.cloud.seed as number);
    this.uniforms = {
      ...store.uniforms('cloud'),
      ...inputs,
      ...this.perm.uniforms,
      uTime: { value: 0 },
      uCenter: { value: center.clone() },
      uHalfSize: { value: halfSize.clone() },
      uSteps: { value: 64 },
      uLightSteps: { value: 6 },
      uLightOctaves: { value: 4 },
      uAdaptive: { value: true },
    };
    const listening = [store.bindUniforms('cloud', this.uniforms)];
    const material = new THREE.ShaderMaterial({
      name: 'cloud',
      glslVersion: THREE.GLSL3,
      vertexShader: shaders.cloud.vertex,
      fragmentShader: shaders.cloud.fragment,
      uniforms: this.uniforms,
      defines: store.defines('cloud'),
      side: THREE.BackSide,
      depthTest: false,
      depthWrite: false,
      // Drawn alone into a cleared target; the composite blends it (premultiplied).
      blending: THREE.NoBlending,
    });
    listening.push(store.bindDefines('cloud', material));
    this.mesh = new THREE.Mesh(new THREE.BoxGeometry(halfSize.x * 2, halfSize.y * 2, halfSize.z * 2), material);
    this.mesh.name = 'cloud';
    this.mesh.position.copy(center);
    this.mesh.visible = store.params.cloud.enabled as boolean;
    listening.push(
      store.on('cloud.seed', (seed) => this.perm.reseed(seed as number)),
      store.on('cloud.enabled', (on) => (this.mesh.visible = on as boolean)),
    );
    this.stopListening = all(listening);
  }

  /** Apply a quality level's march settings (its resolution is the app's business). */
  setLevel(level: LevelSettings, octaves: number): void {
    const u = this.uniforms;
    u.uSteps.value = level.steps;
    u.uLightSteps.value = level.lightSteps;
    u.uLightOctaves.value = Math.max(1, octaves - level.lightOctaveDrop);
    u.uAdaptive.value = level.adaptive;
  }

  dispose(): void {
    this.stopListening();
    this.mesh.geometry.dispose();
    this.mesh.material.dispose();
    this.perm.dispose();
  }
}
