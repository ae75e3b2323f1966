// The scene's passes in a frame: the planet's height bake and the cloud's noise bake where their
// inputs changed, the cloud's shadow map from the sun, the planet into an offscreen target with a
// depth texture, the cloud's march up to that depth (with its correction and resolve), and the
// composite to the screen: the background, the planet and the cloud over them.
import * as THREE from 'three';
import type { Cloud } from '../cloud';
import type { Cycle } from '../cloud/temporal';
import { timedIf } from '../gpu/boot-timing';
import { shaderMaterial } from '../gpu/material';
import type { Planet } from '../planet/planet';
import { shaders } from '../shaders';

export class ScenePasses {
  /** The planet's colour and depth, which the cloud marches up to and the composite reads. */
  readonly target: THREE.WebGLRenderTarget;
  private readonly opaque = new THREE.Scene();
  private readonly screen = new THREE.Scene();
  private readonly composite;

  constructor(
    private readonly planet: Planet,
    private readonly cloud: Cloud,
    target: THREE.WebGLRenderTarget,
    sun: { value: THREE.Vector3 },
  ) {
    this.target = target;
    this.opaque.add(planet.mesh);
    this.composite = new THREE.Mesh(
      new THREE.PlaneGeometry(2, 2),
      shaderMaterial({
        name: 'composite',
        glslVersion: THREE.GLSL3,
        vertexShader: shaders.composite.vertex,
        fragmentShader: shaders.composite.fragment,
        uniforms: {
          uSceneColor: { value: target.texture },
          uSceneDepth: { value: target.depthTexture },
          uCloud: cloud.output,
          uSunDirection: sun,
          uInverseViewProjection: cloud.uniforms.uInverseViewProjection,
        },
        depthTest: false,
        depthWrite: false,
      }),
    );
    this.composite.frustumCulled = false;
    this.screen.add(this.composite);
  }

  /** Draw the scene for `camera`; `first` times each pass (src/gpu/boot-timing.ts): the first frame also compiles and bakes. */
  draw(r: THREE.WebGLRenderer, camera: THREE.Camera, reuse: boolean, cycle: Cycle, first: boolean): void {
    timedIf(first, 'planet-bake', () => this.planet.update(r));
    timedIf(first, 'cloud-bake', () => this.cloud.prepare(r, !reuse));
    timedIf(first, 'cloud-shadow', () => this.cloud.renderShadow(r));
    r.setClearColor(0x000000, 0);
    r.setRenderTarget(this.target);
    r.clear();
    timedIf(first, 'planet-draw', () => r.render(this.opaque, camera));
    timedIf(first, 'cloud-march', () => this.cloud.render(r, camera, reuse, cycle));
    timedIf(first, 'composite', () => r.render(this.screen, camera));
  }

  dispose(): void {
    this.composite.geometry.dispose();
    this.composite.material.dispose();
    this.target.dispose();
  }
}
