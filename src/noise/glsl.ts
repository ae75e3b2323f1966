// The noise's GLSL as one self-contained function, float noiseLab(vec3 p): the app's own chunks
// (src/shaders/noise) inlined, every uniform a constant, every code path's define written out,
// and Perlin's table a const array. Copy GLSL (src/exports/glsl.ts) and the package's `glsl()`
// (packages/noise) both write it here, with their own words for the settings.
import hash from '../shaders/noise/hash.glsl?raw';
import perlin from '../shaders/noise/perlin.glsl?raw';
import permArray from '../shaders/noise/perm-array.glsl?raw';
import value from '../shaders/noise/value.glsl?raw';
import simplex from '../shaders/noise/simplex.glsl?raw';
import worley from '../shaders/noise/worley.glsl?raw';
import gabor from '../shaders/noise/gabor.glsl?raw';
import fbm from '../shaders/noise/fbm.glsl?raw';
import controls from '../shaders/noise/controls.glsl?raw';
import { expandIncludes } from '../shaders/includes';
import { stripComments } from '../shaders/strip';
import { CODE_PATHS } from './code-paths';
import type { Fbm, Offsets } from './fbm';
import { gaborShaderValues } from './gabor';
import { permutationTable } from './perlin';

/** What the GLSL is written for: the twins' settings, and how the lattice wraps and the octaves drift. */
export interface GlslNoise {
  /** The twins' settings. */
  settings: Omit<Fbm, 'perm'>;
  /** The cells the lattice wraps after (0: none). */
  lattice: number;
  /** Whether the octaves are whole multiples, so the whole fractal tiles. */
  tile: boolean;
  /** Each octave's offset. */
  offsets: Offsets;
  /** The user's own float userNoise(vec3 p), for the custom basis; else null. */
  code: string | null;
}

/** The header's words: whose noise, with what settings (a line each), and where it is evaluated. */
export interface GlslHeader {
  title: string;
  settings: readonly string[];
  where: string;
  version: string;
}

export const MAX_OCTAVES = 10;

/** The noise chunks by their include names. The cloud's baked texture is never part of an export. */
const CHUNKS: Readonly<Record<string, string>> = {
  noise_hash: hash,
  noise_perlin: perlin,
  noise_perm: permArray,
  noise_value: value,
  noise_simplex: simplex,
  noise_worley: worley,
  noise_gabor: gabor,
  noise_fbm: fbm,
  noise_controls: controls,
  noise_baked: '',
};

/** A float32 as a GLSL literal that reads back as the same float32. */
function float(v: number): string {
  const s = Math.fround(v).toPrecision(9);
  return /[.e]/.test(s) ? s : `${s}.0`;
}

const vec3 = (v: readonly number[]): string => `vec3(${v.map(float).join(', ')})`;

/** The controls' chunk with its includes inlined, each chunk once (they carry include guards anyway). */
function inlined(): string {
  const seen = new Set<string>();
  return expandIncludes('#include <noise_controls>', (inner) => {
    if (seen.has(inner)) return '';
    seen.add(inner);
    return CHUNKS[inner];
  });
}

const BASIS_RANGES: Record<string, string> = {
  perlin: 'about -1 to 1',
  value: '-1 to 1',
  simplex: 'about -1 to 1',
  gabor: 'about -1 to 1, with rare peaks towards ±2',
  custom: 'what your userNoise returns (the templates: about -1 to 1)',
};

/** Where the user's own code starts in an export of the custom basis (it keeps its comments). */
export const USER_CODE_MARK = "// userNoise: your code, as written in Noise Lab's editor.";

/** What noiseLab() returns: one octave's range, which the normalised sum keeps; and the basis's, where that differs. */
export function glslRange(s: Omit<Fbm, 'perm'>): string[] {
  const basis = s.basis ?? 'perlin';
  const n =
    basis === 'worley'
      ? `2r - 1, r the ${s.worleyReturn ?? 'f1'} distance in lattice cells (${s.distance ?? 'euclidean'}): -1 at r = 0, 1 at r = 1`
      : BASIS_RANGES[basis]!;
  if (s.fractal === 'ridged')
    return ['0 to about 1: each octave is (1 - |n|)^2, 1 where the basis n crosses 0', `n: ${n}`];
  if (s.fractal === 'turbulence') return ['0 to about 1: each octave is |n|, n the basis', `n: ${n}`];
  return [n];
}

/** Each code path's define and the index of `n`'s choice in its options (the WGSL's constants too). */
export function codePaths(n: GlslNoise): [string, number][] {
  const s = n.settings;
  const chosen: Record<keyof typeof CODE_PATHS, string> = {
    basis: s.basis ?? 'perlin',
    interpolation: s.interpolation ?? 'quintic',
    worleyReturn: s.worleyReturn ?? 'f1',
    distance: s.distance ?? 'euclidean',
    gaborDirections: s.isotropic === false ? 'anisotropic' : 'isotropic',
    fractal: s.fractal ?? 'fbm',
  };
  return Object.entries(CODE_PATHS).map(([key, { define, options }]) => [
    define,
    (options as readonly string[]).indexOf(chosen[key as keyof typeof CODE_PATHS]),
  ]);
}

/** The code paths' defines for `n`'s settings, then its period's. */
function defines(n: GlslNoise): string[] {
  const out = codePaths(n).map(([define, i]) => `#define ${define} ${i}`);
  if (n.lattice) out.push(`#define NOISE_PERIOD ${n.lattice}`);
  if (n.tile) out.push('#define TILE_OCTAVES');
  return out;
}

/** A uniform's value: a float or an int (by its declaration), a vec3, or an array of either. */
export type GlslValue = number | readonly number[] | readonly (readonly number[])[];

/** The noise's uniforms and their values for `n`: what Copy GLSL writes as constants, and the three.js helper sets. */
export function glslValues(n: GlslNoise): Record<string, GlslValue> {
  const s = n.settings;
  const g = gaborShaderValues({
    frequency: s.gaborFrequency,
    bandwidth: s.bandwidth,
    impulses: s.impulses,
    orientation: s.orientation,
  });
  const offsets = Array.from({ length: MAX_OCTAVES }, (_, i) => n.offsets[i] ?? [0, 0, 0]);
  return {
    uOctaves: s.octaves,
    uPersistence: s.persistence,
    uFrequency: s.frequency,
    uLacunarity: s.lacunarity,
    uWarp: s.warp ?? 0,
    uSeed: s.seed ?? 0,
    uJitter: s.jitter ?? 1,
    uGaborFrequency: s.gaborFrequency ?? 2,
    uGaborBandwidth: s.bandwidth ?? 2,
    uGaborThreshold: g.threshold,
    uGaborScale: g.scale,
    uGaborDirection: g.direction,
    uTapsExtra: 0,
    uOctaveOffset: offsets,
    // The cloud layer's octave turns (OCTAVE_SPIN, which an export leaves undefined).
    uOctaveSpin: offsets.map(() => 0),
  };
}

/** A uniform's declaration as a constant of its value, or (`global`) a variable that starts at it. */
function constant(declaration: string, name: string, v: GlslValue, global = false): string {
  const type = /uniform\s+(?:(?:highp|mediump|lowp)\s+)?(\w+)/.exec(declaration)![1]!;
  const one = (x: number | readonly number[]): string =>
    typeof x !== 'number' ? vec3(x) : type === 'int' ? String(Math.round(x)) : float(x);
  if (!Array.isArray(v) || (type === 'vec3' && typeof v[0] === 'number'))
    return `${global ? '' : 'const '}${type} ${name} = ${one(v as number | readonly number[])};`;
  return `const ${type} ${name}[MAX_OCTAVES] = ${type}[MAX_OCTAVES](${(v as readonly (number | readonly number[])[]).map(one).join(', ')});`;
}

/**
 * The GLSL ES 3.00 text of `n`: float noiseLab(vec3 p), self-contained, with a header that says
 * its range, how to call it, its settings and the version it came from. With `uniforms`, the
 * controls stay uniforms (glslValues gives their values), so that they can change without a
 * compile; the choices (basis, fractal, period, seed's table) are defines and constants either way.
 * The `settable` controls (a TSL node's, packages/noise/src/tsl.ts) are plain globals instead.
 * Throws if a uniform of the chunks has no value here: then the text would not compile.
 */
export function noiseGlsl(
  n: GlslNoise,
  header: GlslHeader,
  { uniforms = false, settable = [] as readonly string[] } = {},
): string {
  const s = n.settings;
  const values = glslValues(n);
  const body = stripComments(inlined()).replace(
    /^[ \t]*uniform\s+(?:(?:highp|mediump|lowp)\s+)?\w+\s+(\w+)[^;]*;[^\n]*$/gm,
    (line, name: string) => {
      const v = values[name];
      if (v === undefined) throw new Error(`noiseGlsl: the uniform ${name} has no value (${line.trim()})`);
      if (uniforms) return line.trim();
      return constant(line, name, v, settable.includes(name));
    },
  );
  const perm = Array.from(permutationTable(s.seed ?? 0)).join(', ');
  const basis = s.basis ?? 'perlin';
  return `// noiseLab: procedural noise exported from Noise Lab ${header.version}, ${header.title}.
//
// float noiseLab(vec3 p)
//   p: the point to evaluate, in the units the frequency counts cells per: the first octave has
//      ${s.frequency} lattice cells a unit. Any vec3; for a 2D slice hold z fixed.
//      ${header.where}.
//   returns: ${glslRange(s).join('\n//      ')}
//      The octaves' sum is divided by the sum of their weights, so it spans what one octave does.
// vec4 fractalD(vec3 p)${basis === 'custom' ? '' : `, vec4 ${basis}D(vec3 p) (one octave, p in cells)`}: with the gradient,
//   vec4(f, df/dx, df/dy, df/dz).
//
// Exported with:
${header.settings.map((l) => `//   ${l}`).join('\n')}
//
// GLSL ES 3.00 (WebGL2), highp, self-contained: ${
    uniforms
      ? `no textures or includes; its uniforms
// (${Object.keys(values).join(', ')}) hold the settings.`
      : 'no uniforms, textures or includes; the settings\n// are constants.'
  } Put it before your main():
//   three.js: new THREE.ShaderMaterial({ glslVersion: THREE.GLSL3, fragmentShader: this text +
//             'out vec4 color; in vec3 vPosition; void main() { float n = noiseLab(vPosition); color = vec4(vec3(0.5 + 0.5 * n), 1.0); }', ... })
//   Shadertoy: paste it above mainImage, then
//             void mainImage(out vec4 c, in vec2 f) { float n = noiseLab(vec3(4.0 * f / iResolution.y, 0.0)); c = vec4(vec3(0.5 + 0.5 * n), 1.0); }
// Its helpers (nl_fade, nl_grad, fbm, ...) share the global namespace: rename them if yours clash.
precision highp float;
precision highp int;

${defines(n).join('\n')}
const int PERM[512] = int[512](${perm});
${body}
${n.code === null ? '' : `${USER_CODE_MARK}\n${n.code.trimEnd()}\n`}float noiseLab(vec3 p) { return fbm(p, controlledFbm(uOctaves)); }
vec4 fractalD(vec3 p) { return fbmD(p, controlledFbm(uOctaves)); }
${basis === 'custom' ? '' : `vec4 ${basis}D(vec3 p) { return basisNoise3d(p, controlledFbm(uOctaves)); }\n`}`;
}
