import * as THREE from 'three';
import { createPermTexture, reseedPermTexture } from './perm-texture';
import { shaders } from './shaders';
import type { ParamStore } from './store';

/** The displaced icosphere. Detail rebuilds the geometry; every other control is a uniform. */
export class Planet {
  readonly mesh: THREE.Mesh<THREE.IcosahedronGeometry, THREE.ShaderMaterial>;

  private readonly perm: THREE.DataTexture;

  constructor(store: ParamStore, shared: { uSunDirection: { value: THREE.Vector3 } }) {
    this.perm = createPermTexture(store.params.planet.seed as number);
    const uniforms = { ...store.uniforms('planet'), ...shared, uPerm: { value: this.perm } };
    store.bindUniforms('planet', uniforms);
    const material = new THREE.ShaderMaterial({
      name: 'planet',
      glslVersion: THREE.GLSL3,
      vertexShader: shaders.planet.vertex,
      fragmentShader: shaders.planet.fragment,
      uniforms,
      wireframe: store.params.view.wireframe as boolean,
    });
    this.mesh = new THREE.Mesh(new THREE.IcosahedronGeometry(1, store.params.planet.detail as number), material);
    this.mesh.name = 'planet';
    this.mesh.visible = store.params.planet.enabled as boolean;

    store.on('planet.seed', (seed) => reseedPermTexture(this.perm, seed as number));
    store.on('planet.detail', (d) => this.setDetail(d as number));
    store.on('planet.enabled', (on) => (this.mesh.visible = on as boolean));
    store.on('view.wireframe', (on) => (material.wireframe = on as boolean));
  }

  private setDetail(detail: number): void {
    if (this.mesh.geometry.parameters.detail === detail) return;
    this.mesh.geometry.dispose();
    this.mesh.geometry = new THREE.IcosahedronGeometry(1, detail);
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    this.mesh.material.dispose();
    this.perm.dispose();
  }
}
