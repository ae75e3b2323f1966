// The noise's WGSL as one self-contained module: fn noiseLab(p: vec3f) -> f32 and its gradients.
// The chunks (src/shaders/wgsl) are written beside the GLSL's, a function for a function, and the
// package's tests hold both to the float64 twins on the GPU. Where GLSL has defines, this writes
// constants, and it includes only the chosen basis's chunks.
import hash from '../shaders/wgsl/hash.wgsl?raw';
import perlin from '../shaders/wgsl/perlin.wgsl?raw';
import value from '../shaders/wgsl/value.wgsl?raw';
import simplex from '../shaders/wgsl/simplex.wgsl?raw';
import worley from '../shaders/wgsl/worley.wgsl?raw';
import gabor from '../shaders/wgsl/gabor.wgsl?raw';
import fbm from '../shaders/wgsl/fbm.wgsl?raw';
import { stripComments } from '../shaders/strip';
import { codePaths, glslRange, glslValues, type GlslHeader, type GlslNoise } from './glsl';
import { permutationTable } from './perlin';

/** Each basis's chunks after the hash, and its one-octave functions. */
const BASES: Readonly<Record<string, { chunks: string[]; value: string; jet: string }>> = {
  perlin: { chunks: [perlin], value: 'improvedNoise3(p)', jet: 'improvedNoise3d(p)' },
  value: { chunks: [perlin, value], value: 'valueNoise3(p, seed)', jet: 'valueNoise3d(p, seed)' },
  simplex: { chunks: [perlin, simplex], value: 'simplexNoise3(p)', jet: 'simplexNoise3d(p)' },
  worley: { chunks: [worley], value: 'worleyNoise3(p, seed)', jet: 'worleyNoise3d(p, seed)' },
  gabor: { chunks: [perlin, value, gabor], value: 'gaborNoise3(p, seed)', jet: 'gaborNoise3d(p, seed)' },
};

/**
 * The controls a TSL node (packages/noise/src/tsl.ts) sets at run time: in its text they are
 * plain globals (private variables in WGSL), which the node's function assigns before it calls
 * noiseLab. The seed is compiled
 * in, as the table it makes is.
 */
export const SETTABLE_CONTROLS = [
  'uOctaves',
  'uPersistence',
  'uFrequency',
  'uLacunarity',
  'uWarp',
  'uJitter',
  'uGaborFrequency',
  'uGaborBandwidth',
  'uGaborThreshold',
  'uGaborScale',
  'uGaborDirection',
] as const;

/** The controls' WGSL types; the rest are f32. */
const TYPES: Readonly<Record<string, string>> = { uOctaves: 'i32', uSeed: 'i32', uGaborDirection: 'vec3f' };
/** The controls the WGSL reads (the GLSL's uniforms, less the app's octave drift and its custom taps). */
export const WGSL_CONTROLS = [...SETTABLE_CONTROLS, 'uSeed'] as const;

/** A float32 as a WGSL literal that reads back as the same float32. */
function float(v: number): string {
  const s = Math.fround(v).toPrecision(9);
  return /[.e]/.test(s) ? s : `${s}.0`;
}

function literal(name: string, v: number | readonly number[]): string {
  if (typeof v !== 'number') return `vec3f(${v.map(float).join(', ')})`;
  return TYPES[name] === 'i32' ? String(Math.round(v)) : float(v);
}

/** The code paths as constants: each choice's index in its list, as the GLSL's defines are. */
function constants(n: GlslNoise): string[] {
  return [
    ...codePaths(n).map(([define, i]) => `const ${define}: i32 = ${i};`),
    `const NOISE_PERIOD: i32 = ${n.lattice};`,
    `const TILE_OCTAVES: bool = ${n.tile};`,
  ];
}

/**
 * The WGSL text of `n`: fn noiseLab(p: vec3f) -> f32, fn fractalD(p: vec3f) -> vec4f and the
 * basis's own, e.g. fn perlinD(p: vec3f) -> vec4f, with the controls as constants (or, with
 * `globals`, those a TSL node sets as private variables). Its header says its range, how to call
 * it, its settings and its version. The custom basis has no WGSL.
 */
export function noiseWgsl(n: GlslNoise, header: GlslHeader, { globals = false } = {}): string {
  const s = n.settings;
  const basis = s.basis ?? 'perlin';
  const own = BASES[basis];
  if (!own)
    throw new TypeError(`noiseWgsl: the ${basis} basis has no WGSL; the bases: ${Object.keys(BASES).join(', ')}`);
  if (n.offsets.length > 0) throw new TypeError('noiseWgsl: the WGSL is still: it has no octave offsets');
  const values = glslValues(n);
  // With `globals`, the controls a TSL node sets are private variables (see SETTABLE_CONTROLS).
  const settable = (name: string): boolean => globals && (SETTABLE_CONTROLS as readonly string[]).includes(name);
  const controls = WGSL_CONTROLS.map(
    (name) =>
      `${settable(name) ? 'var<private>' : 'const'} ${name}: ${TYPES[name] ?? 'f32'} = ${literal(name, values[name] as number | readonly number[])};`,
  );
  const perm = Array.from(permutationTable(s.seed ?? 0)).join(', ');
  const body = [hash, ...own.chunks, fbm].map((c) => stripComments(c).trim()).join('\n\n');
  return `// noiseLab: procedural noise exported from Noise Lab ${header.version}, ${header.title}.
//
// fn noiseLab(p: vec3f) -> f32
//   p: the point, in the units the frequency counts cells per: the first octave has
//      ${s.frequency} lattice cells a unit.
//   returns: ${glslRange(s).join('\n//      ')}
//      The octaves' sum is divided by the sum of their weights, so it spans what one octave does.
// fn fractalD(p: vec3f) -> vec4f, fn ${basis}D(p: vec3f) -> vec4f (one octave, p in cells): with the
//   gradient, vec4f(f, df/dx, df/dy, df/dz).
//
// Exported with:
${header.settings.map((l) => `//   ${l}`).join('\n')}
//
// WGSL (WebGPU), self-contained: no bindings; the settings are constants. Add it to your shader
// module's code, in a compute, fragment or vertex shader:
//   @fragment fn main(@location(0) p: vec3f) -> @location(0) vec4f { return vec4f(vec3f(0.5 + 0.5 * noiseLab(p)), 1.0); }
// Its helpers (nl_fade, fbm, Fbm, ...) share the module's namespace: rename them if yours clash.

${constants(n).join('\n')}
${controls.join('\n')}
var<private> PERM: array<i32, 512> = array<i32, 512>(${perm});

${body}

fn basisNoise3(p: vec3f, seed: i32) -> f32 { return ${own.value}; }
fn basisNoise3d(p: vec3f, seed: i32) -> vec4f { return ${own.jet}; }
fn controlledFbm() -> Fbm { return Fbm(uOctaves, uPersistence, uLacunarity, uFrequency, uWarp, uSeed); }
fn noiseLab(p: vec3f) -> f32 { return fbm(p, controlledFbm()); }
fn fractalD(p: vec3f) -> vec4f { return fbmD(p, controlledFbm()); }
fn ${basis}D(p: vec3f) -> vec4f { return basisNoise3d(p, uSeed); }
`;
}
