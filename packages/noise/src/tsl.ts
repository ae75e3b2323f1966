// The noise as TSL nodes for three.js's WebGPURenderer: on WebGPU its WGSL, on the renderer's
// WebGL2 fallback its GLSL, each the text the /wgsl and /glsl entries give, with the controls that
// can change at run time as uniform nodes.
import { code, Fn, glslFn, uniform, wgslFn } from 'three/tsl';
// From three/webgpu, not three: a WebGPU page has that build alone.
import { Vector3, type Node, type NodeBuilder } from 'three/webgpu';
import { glslValues, noiseGlsl } from '../../../src/noise/glsl';
import { noiseWgsl, SETTABLE_CONTROLS } from '../../../src/noise/wgsl';
import type { FractalSettings } from '../../../src/noise/index';
import { glslNoise, headerOf, settingsOf } from './glsl';

export type SettableControl = (typeof SETTABLE_CONTROLS)[number];

/** A TSL noise: call it on a vec3 node for the noise, a float node. */
export interface NoiseNode {
  (position: Node): Node;
  /** The noise and its gradient at `position`: a vec4 node, (f, df/dx, df/dy, df/dz). */
  gradient(position: Node): Node;
  /** The controls' uniform nodes, by their GLSL names (uOctaves, uPersistence, ...). */
  uniforms: Record<SettableControl, Node & { value: number | Vector3 }>;
  /** Change the controls that are uniforms; the basis, fractal, seed and period need a new node. */
  set(settings: Partial<FractalSettings>): void;
}

/** The compiled-in choices: set() refuses them, as noiseChunk's does. */
const COMPILED = ['basis', 'fractal', 'seed', 'period', 'tile', 'interpolation', 'worleyReturn', 'distance', 'isotropic'] as const;
const TYPES: Partial<Record<SettableControl, string>> = { uOctaves: 'int', uGaborDirection: 'vec3' };
/** three's uniform(), whose declared overloads name a type for each kind of value. */
const anyUniform = uniform as unknown as (value: number | Vector3, type?: string) => Node & { value: number | Vector3 };
/** A control's parameter in the node's function: uGaborScale → gaborScale. */
const param = (name: string): string => name[1]!.toLowerCase() + name.slice(2);

const wgslType = (name: SettableControl): string => ({ int: 'i32', vec3: 'vec3f' })[TYPES[name] as 'int'] ?? 'f32';
const glslType = (name: SettableControl): string => TYPES[name] ?? 'float';
const assignments = SETTABLE_CONTROLS.map((n) => `${n} = ${param(n)};`).join(' ');

/** The function the node calls: it sets the controls, then returns `call`. */
function wgslEntry(name: string, type: string, call: string): string {
  const params = SETTABLE_CONTROLS.map((n) => `${param(n)}: ${wgslType(n)}`).join(', ');
  return `fn ${name}(p: vec3f, ${params}) -> ${type} { ${assignments} return ${call}; }`;
}
function glslEntry(name: string, type: string, call: string): string {
  const params = SETTABLE_CONTROLS.map((n) => `${glslType(n)} ${param(n)}`).join(', ');
  return `${type} ${name}(vec3 p, ${params}) { ${assignments} return ${call}; }`;
}

/**
 * The noise as a TSL node, for a NodeMaterial's colorNode, positionNode or any other: `noiseNode(
 * settings)(positionLocal)` is `fractal(x, y, z, settings)` evaluated on the GPU. One noise
 * node's settings to a material: two would declare the same helpers twice.
 */
export function noiseNode(options: Partial<FractalSettings> = {}): NoiseNode {
  let settings = settingsOf(options);
  const n = glslNoise(settings);
  const values = (): Record<string, unknown> => glslValues(glslNoise(settings));
  const start = values();
  const uniforms = Object.fromEntries(
    SETTABLE_CONTROLS.map((name) => {
      const v = start[name] as number | number[];
      return [name, typeof v === 'number' ? anyUniform(v, TYPES[name] ?? 'float') : anyUniform(new Vector3(...v))];
    }),
  ) as unknown as NoiseNode['uniforms'];
  const wgslLibrary = code(noiseWgsl(n, headerOf(settings), { globals: true }), [], 'wgsl');
  const glslLibrary = code(noiseGlsl(n, headerOf(settings), { settable: SETTABLE_CONTROLS }), [], 'glsl');
  const functions = (name: string, type: { wgsl: string; glsl: string }, call: string) => ({
    wgsl: wgslFn(wgslEntry(name, type.wgsl, call), [wgslLibrary]),
    glsl: glslFn(glslEntry(name, type.glsl, call), [glslLibrary]),
  });
  const args = Object.fromEntries(SETTABLE_CONTROLS.map((name) => [param(name), uniforms[name]]));
  const node = (f: ReturnType<typeof functions>) =>
    Fn(([p]: [Node], builder: NodeBuilder) =>
      (builder.renderer.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend === true
        ? f.wgsl({ p, ...args })
        : f.glsl({ p, ...args }),
    );
  const value = node(functions('noiseLabNode', { wgsl: 'f32', glsl: 'float' }, 'noiseLab(p)'));
  const gradient = node(functions('noiseLabNodeD', { wgsl: 'vec4f', glsl: 'vec4' }, 'fractalD(p)'));
  return Object.assign((position: Node) => value(position) as unknown as Node, {
    gradient: (position: Node) => gradient(position) as unknown as Node,
    uniforms,
    set(changes: Partial<FractalSettings>) {
      for (const key of COMPILED)
        if (key in changes && changes[key] !== settings[key]) throw new TypeError(`${key} is compiled in: make a new noiseNode`);
      settings = settingsOf({ ...settings, ...changes });
      const now = values();
      for (const name of SETTABLE_CONTROLS) {
        const v = now[name] as number | number[];
        if (typeof v === 'number') uniforms[name].value = v;
        else (uniforms[name].value as Vector3).set(v[0]!, v[1]!, v[2]!);
      }
    },
  });
}
