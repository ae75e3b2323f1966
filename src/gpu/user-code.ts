// The user's GLSL in the app's shaders: appended after a material's own code, where fbm.glsl's
// prototype of userNoise finds it, and checked on its own before any material sees it.
import type { ParamStore, Unsubscribe } from '../model/store';
import { all } from '../model/store';
import { codeOf } from '../model/object-noise';
import { ShaderChunk } from 'three';
import '../shaders';
import { expandIncludes } from '../shaders/includes';

/** The source-string number the user's code compiles as: its errors say `1:LINE`, the app's `0:LINE`. */
const USER_STRING = 1;

/**
 * The block a material's shaders end with. It compiles only where the noise library is included
 * with the custom basis chosen; `#line` makes the driver count the user's lines from 1.
 */
export function userBlock(code: string): string {
  return `\n#ifdef BASIS_CUSTOM\n#if NOISE_BASIS == BASIS_CUSTOM\n#line 1 ${USER_STRING}\n${code}\n#endif\n#endif\n`;
}

interface CodeMaterial {
  vertexShader: string;
  fragmentShader: string;
  needsUpdate: boolean;
  userData: Record<string, unknown>;
}

/** Give a material the user's code, or take it away (null). three keys programs by their text, so a code seen before compiles once. */
export function setUserCode(material: CodeMaterial, code: string | null): void {
  const base = (material.userData.ownShaders ??= {
    vertex: material.vertexShader,
    fragment: material.fragmentShader,
  }) as { vertex: string; fragment: string };
  const block = code === null ? '' : userBlock(code);
  const vertex = base.vertex + block,
    fragment = base.fragment + block;
  if (material.vertexShader === vertex && material.fragmentShader === fragment) return;
  material.vertexShader = vertex;
  material.fragmentShader = fragment;
  material.needsUpdate = true;
}

/** Keep a material on the object's code as its Basis and Code change. */
export function followCode(store: ParamStore, source: 'planet' | 'cloud', material: CodeMaterial): Unsubscribe {
  const follow = (): void => setUserCode(material, codeOf(store.params[source]));
  follow();
  return all([store.on(`${source}.basis`, follow), store.on(`${source}.code`, follow)]);
}

export interface CodeError {
  /** The line in the user's text, from 1; null for what has no line there (a link error). */
  line: number | null;
  message: string;
}

const PRECISION =
  'precision highp float;\nprecision highp int;\nprecision highp sampler2D;\nprecision highp sampler3D;\nprecision highp usampler2D;\n';
const LIBRARY = '#define NOISE_BASIS 5\n#include <noise_controls>\n';
const PROBE_VERTEX = `${LIBRARY}void main() {\n  gl_Position = vec4(fbmD(vec3(0.5), controlledFbm(uOctaves)).x, userNoise(vec3(0.25)), 0.0, 1.0);\n}\n`;
const PROBE_FRAGMENT = `${LIBRARY}out vec4 nlProbe;\nvoid main() {\n  nlProbe = vec4(fbm(vec3(gl_FragCoord.xy, 0.0), controlledFbm(uOctaves)), userNoise(vec3(0.25)), 0.0, 1.0);\n}\n`;

/** Driver messages as errors at the user's lines: `ERROR: 1:3: …` is line 3 of the user's text. */
export function parseLog(log: string): CodeError[] {
  const errors: CodeError[] = [];
  for (const raw of log.split('\n')) {
    const line = raw.trim();
    if (!line || /^WARNING/i.test(line)) continue;
    const text = line.replace(/^ERROR:\s*/i, '');
    const m = /^(\d+):(\d+):\s*(.*)$/.exec(text);
    if (m) errors.push({ line: Number(m[1]) === USER_STRING ? Number(m[2]) : null, message: m[3]!.trim() });
    else if (!/^\d+ compilation errors?/i.test(text)) errors.push({ line: null, message: text });
  }
  return errors;
}

const DECLARES_USER_NOISE = /\bfloat\s+userNoise\s*\(\s*(?:(?:in|const|highp|mediump|lowp)\s+)*vec3\b/;

/**
 * Compile and link the user's code with the noise library, in a vertex and a fragment shader of
 * its own, on the app's context: [] when it works, else its errors at its lines.
 */
export function checkCode(gl: WebGL2RenderingContext, code: string): CodeError[] {
  if (!DECLARES_USER_NOISE.test(code)) return [{ line: null, message: 'the code must define float userNoise(vec3 p)' }];
  if (gl.isContextLost())
    return [{ line: null, message: 'the WebGL context is lost; the code is checked when it is back' }];
  const block = userBlock(code);
  const shaders: WebGLShader[] = [];
  const errors: CodeError[] = [];
  const program = gl.createProgram();
  try {
    for (const [type, body] of [
      [gl.VERTEX_SHADER, PROBE_VERTEX],
      [gl.FRAGMENT_SHADER, PROBE_FRAGMENT],
    ] as const) {
      const shader = gl.createShader(type)!;
      shaders.push(shader);
      gl.shaderSource(
        shader,
        `#version 300 es\n${PRECISION}${expandIncludes(body, (name) => (ShaderChunk as Record<string, string>)[name])}${block}`,
      );
      gl.compileShader(shader);
      if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS))
        errors.push(...parseLog(gl.getShaderInfoLog(shader) ?? 'the shader did not compile'));
      gl.attachShader(program, shader);
    }
    if (errors.length === 0) {
      gl.linkProgram(program);
      if (!gl.getProgramParameter(program, gl.LINK_STATUS))
        errors.push(...parseLog(gl.getProgramInfoLog(program) ?? 'the program did not link'));
    }
  } finally {
    shaders.forEach((s) => gl.deleteShader(s));
    gl.deleteProgram(program);
  }
  // The vertex and fragment probes report the same error twice.
  const seen = new Set<string>();
  return errors.filter((e) => {
    const key = `${e.line}:${e.message}`;
    return seen.has(key) ? false : (seen.add(key), true);
  });
}
