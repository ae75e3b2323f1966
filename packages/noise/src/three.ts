// A chosen noise in three.js: a ShaderMaterial that draws it, or the text and uniforms to add to
// a material of your own (onBeforeCompile). three is this entry's peer dependency alone.
import * as THREE from 'three';
import { glsl, glslNoise, glslValues, settingsOf, type GlslOptions } from './glsl';
import type { FractalSettings } from '../../../src/noise/index';

export interface NoiseChunk {
  /** float noiseLab(vec3 p) and its uniforms' declarations: put it before your main(). */
  glsl: string;
  /** The uniforms it reads, to spread into a material's (or a shader's, in onBeforeCompile). */
  uniforms: Record<string, THREE.IUniform>;
  /** Change the controls that are uniforms (octaves, persistence, frequency, lacunarity, warp, jitter, Gabor's); the basis, fractal, seed and period need a new chunk. */
  set(settings: Partial<FractalSettings>): void;
}

/** A GLSL value as three's uniforms take it: a vec3 as a Vector3, arrays element by element. */
const toThree = (v: unknown): unknown => (!Array.isArray(v) ? v : typeof v[0] === 'number' && v.length === 3 ? new THREE.Vector3(...(v as [number, number, number])) : v.map(toThree));

/** A noise's GLSL with its controls as uniforms. */
export function noiseChunk(options: Omit<GlslOptions, 'uniforms'> = {}): NoiseChunk {
  let settings = settingsOf(options);
  const uniforms: Record<string, THREE.IUniform> = {};
  // The same uniform objects throughout: a material that holds them sees each set().
  const update = (): void => {
    for (const [name, v] of Object.entries(glslValues(glslNoise(settings)))) (uniforms[name] ??= { value: null }).value = toThree(v);
  };
  update();
  return {
    glsl: glsl({ ...options, uniforms: true }),
    uniforms,
    set(changes) {
      for (const key of ['basis', 'fractal', 'seed', 'period', 'tile', 'interpolation', 'worleyReturn', 'distance', 'isotropic'] as const) {
        if (key in changes && changes[key] !== settings[key]) throw new TypeError(`${key} is compiled in: make a new noiseChunk`);
      }
      settings = settingsOf({ ...settings, ...changes });
      update();
    },
  };
}

const VERTEX = `out vec3 vPosition;
void main() {
  vPosition = position;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;
const FRAGMENT = `in vec3 vPosition;
out vec4 color;
void main() {
  float n = noiseLab(vPosition);
  color = vec4(vec3(0.5 + 0.5 * n), 1.0);
}`;

/**
 * A ShaderMaterial (GLSL3) that draws the noise at each point of the object, in grey, or runs your
 * own shaders: `fragmentShader` (and `vertexShader`) with the noise's text put before them.
 */
export function noiseMaterial(options: Omit<GlslOptions, 'uniforms'> = {}, shaders: { vertexShader?: string; fragmentShader?: string } = {}): THREE.ShaderMaterial & { noise: NoiseChunk } {
  const noise = noiseChunk(options);
  const material = new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3,
    uniforms: noise.uniforms,
    vertexShader: shaders.vertexShader ?? VERTEX,
    fragmentShader: `${noise.glsl}\n${shaders.fragmentShader ?? FRAGMENT}`,
  });
  return Object.assign(material, { noise });
}

/**
 * For a material's onBeforeCompile: the noise's uniforms joined to the shader's, and its text put
 * before the stage's main(), where your own code (a chunk you replace) can call noiseLab(p).
 */
export function addNoise(shader: THREE.WebGLProgramParametersWithUniforms, noise: NoiseChunk, stage: 'vertex' | 'fragment' = 'fragment'): void {
  Object.assign(shader.uniforms, noise.uniforms);
  // three's own shaders carry precision already; the noise's precision lines are harmless after it.
  const key = stage === 'vertex' ? 'vertexShader' : 'fragmentShader';
  shader[key] = shader[key].replace('void main() {', `${noise.glsl.replace(/^precision .*$/gm, '')}\nvoid main() {`);
}
