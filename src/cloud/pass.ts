import * as THREE from 'three';
import { shaders } from '../shaders';

export type Pass = THREE.Mesh<THREE.PlaneGeometry, THREE.ShaderMaterial>;

/** A pass: one fullscreen triangle pair with its material. */
export function fullscreen(
  name: string,
  fragmentShader: string,
  uniforms: Record<string, THREE.IUniform>,
  defines: Record<string, unknown> = {},
): Pass {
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
