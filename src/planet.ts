import * as THREE from 'three';
import { mergeVertices } from 'three/addons/utils/BufferGeometryUtils.js';
import { PermTextures } from './perm-texture';
import { shaders } from './shaders';
import type { ParamStore } from './store';

/** The displaced icosphere. Detail rebuilds the geometry; every other control is a uniform. */
export class Planet {
  readonly mesh: THREE.Mesh<THREE.BufferGeometry, THREE.ShaderMaterial>;
  private detail: number;

  private readonly perm: PermTextures;

  constructor(store: ParamStore, shared: { uSunDirection: { value: THREE.Vector3 } }) {
    this.perm = new PermTextures(store.params.planet.seed as number);
    const uniforms = { ...store.uniforms('planet'), ...shared, ...this.perm.uniforms };
    store.bindUniforms('planet', uniforms);
    const material = new THREE.ShaderMaterial({
      name: 'planet',
      glslVersion: THREE.GLSL3,
      vertexShader: shaders.planet.vertex,
      fragmentShader: shaders.planet.fragment,
      uniforms,
      defines: store.defines('planet'),
      wireframe: store.params.view.wireframe as boolean,
    });
    store.bindDefines('planet', material);
    this.detail = store.params.planet.detail as number;
    this.mesh = new THREE.Mesh(icosphere(this.detail), material);
    this.mesh.name = 'planet';
    this.mesh.visible = store.params.planet.enabled as boolean;

    store.on('planet.seed', (seed) => this.perm.reseed(seed as number));
    store.on('planet.detail', (d) => this.setDetail(d as number));
    store.on('planet.enabled', (on) => (this.mesh.visible = on as boolean));
    store.on('view.wireframe', (on) => (material.wireframe = on as boolean));
  }

  private setDetail(detail: number): void {
    if (this.detail === detail) return;
    this.detail = detail;
    this.mesh.geometry.dispose();
    this.mesh.geometry = icosphere(detail);
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    this.mesh.material.dispose();
    this.perm.dispose();
  }
}

/**
 * The icosphere, indexed. three's IcosahedronGeometry repeats each vertex for every triangle
 * that uses it; sharing them runs the fBm vertex shader about 6 times less per frame. Only
 * positions are kept: normals come from the shader, and UVs would split the seams.
 */
export function icosphere(detail: number): THREE.BufferGeometry {
  const raw = new THREE.IcosahedronGeometry(1, detail);
  raw.deleteAttribute('normal');
  raw.deleteAttribute('uv');
  const geometry = mergeVertices(raw, 1e-6);
  raw.dispose();
  return geometry;
}
