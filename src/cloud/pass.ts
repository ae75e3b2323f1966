import * as THREE from 'three';
import { shaderMaterial, type TypedShaderMaterial } from '../gpu/material';
import { shaders } from '../shaders';

/** A fullscreen pass whose material's uniforms are `U`. */
export type Pass<U extends object = object> = THREE.Mesh<THREE.PlaneGeometry, TypedShaderMaterial<U>>;

/** A pass: one fullscreen triangle pair with its material. */
export function fullscreen<U extends object>(
  name: string,
  fragmentShader: string,
  uniforms: U,
  defines: Record<string, unknown> = {},
): Pass<U> {
  const mesh = new THREE.Mesh(
    new THREE.PlaneGeometry(2, 2),
    shaderMaterial({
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

const stage = new THREE.Scene();

/** Draw one pass into the renderer's current target. */
export function draw(renderer: THREE.WebGLRenderer, pass: Pass, camera: THREE.Camera): void {
  stage.add(pass);
  renderer.render(stage, camera);
  stage.remove(pass);
}

export function disposePass(pass: Pass): void {
  pass.geometry.dispose();
  pass.material.dispose();
}
