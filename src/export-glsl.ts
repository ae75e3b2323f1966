// "Copy GLSL": an object's noise as one self-contained GLSL ES 3.00 function, float noiseLab(vec3 p).
// It is the app's own GLSL: the chunks inlined, every uniform turned into a constant at its current
// value, every code-path define written out, and Perlin's table a const array (perm-array.glsl)
// instead of the app's textures. The chunks' comments are about the app (its renderer, its
// controls) and are left out; the header written here says what a reader of the file needs.
import { ShaderChunk } from 'three';
import { version } from '../package.json';
import { gaborShaderValues } from './noise/gabor';
import { permutationTable } from './noise/perlin';
import { objectNoise, type ObjectNoise, type Source } from './object-noise';
import { SCHEMA, groupOf, keyOf, uniformValue, type Params } from './params';
import { expandIncludes, exportChunks } from './shaders';
import { stripComments } from './shaders/strip';

const MAX_OCTAVES = 10;

/** A float32 as a GLSL literal that reads back as the same float32. */
function float(v: number): string {
  const s = Math.fround(v).toPrecision(9);
  return /[.e]/.test(s) ? s : `${s}.0`;
}

const vec3 = (v: readonly number[]): string => `vec3(${v.map(float).join(', ')})`;

/** The chunk's text with its includes inlined, each chunk once (they carry include guards anyway). */
function inline(name: string): string {
  const seen = new Set<string>();
  return expandIncludes(`#include <${name}>`, (inner) => {
    if (seen.has(inner)) return '';
    seen.add(inner);
    // The cloud's baked texture is never part of an export.
    if (inner === 'noise_baked') return '';
    return exportChunks[inner] ?? (ShaderChunk as Record<string, string>)[inner];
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
export const USER_CODE_MARK = '// userNoise: your code, as written in Noise Lab\'s editor.';

/** What noiseLab() returns: one octave's range, which the normalised sum keeps; and the basis's, where that differs. */
function rangeOf(s: ObjectNoise['settings']): string[] {
  const basis = s.basis ?? 'perlin';
  const n = basis === 'worley' ? `2r - 1, r the ${s.worleyReturn ?? 'f1'} distance in lattice cells (${s.distance ?? 'euclidean'}): -1 at r = 0, 1 at r = 1` : BASIS_RANGES[basis]!;
  if (s.fractal === 'ridged') return ['0 to about 1: each octave is (1 - |n|)^2, 1 where the basis n crosses 0', `n: ${n}`];
  if (s.fractal === 'turbulence') return ['0 to about 1: each octave is |n|, n the basis', `n: ${n}`];
  return [n];
}

/** The settings as the panel names them, only those the basis reads. */
function settingsOf(source: Source, values: Params['planet'], noise: ObjectNoise, time: number): string[] {
  const s = noise.settings;
  const basis = s.basis ?? 'perlin';
  const own =
    basis === 'value' ? `, interpolation ${values.interpolation}`
    : basis === 'worley' ? `, return ${values.worleyReturn}, distance ${values.distance}, jitter ${values.jitter}`
    : basis === 'custom' ? ': your own float userNoise(vec3 p), below'
    : basis === 'gabor' ? `, ${values.gaborDirections}, F0 ${values.gaborFrequency} cycles a cell, orientation ${values.orientation}°, bandwidth ${values.bandwidth}, impulses ${values.impulses} a cell`
    : '';
  const lines = [
    `basis ${basis}${own}`,
    `fractal ${s.fractal ?? 'fbm'}, octaves ${s.octaves}, frequency ${s.frequency}, lacunarity ${s.lacunarity}, persistence ${s.persistence}, seed ${s.seed ?? 0}`,
    s.warp ? `warp ${s.warp}: the sum f is taken at p + ${s.warp} f(p) on each axis` : 'warp 0',
    noise.tile
      ? `period ${noise.lattice} cells: repeats every ${noise.lattice} / ${s.frequency} = ${+(noise.lattice / s.frequency).toPrecision(6)} along x, y and z`
      : noise.lattice ? `period none (the lattice wraps every ${noise.lattice} cells, but the octaves do not tile)` : 'period none',
  ];
  if (source === 'cloud') lines.push(`each octave's drift at t = ${+time.toFixed(3)} s built in (the cloud's noise moves with time)`);
  return lines;
}

/**
 * The GLSL for `source`'s noise as `params` set it, at scene time `time` (the cloud drifts).
 * Throws if a uniform of the chunks has no constant here: then the export would not compile.
 */
export function exportGlsl(params: Params, source: Source, time = 0): string {
  const noise = objectNoise(params, source, time);
  const s = noise.settings;
  const values = params[source];
  const gabor = gaborShaderValues({ frequency: s.gaborFrequency, bandwidth: s.bandwidth, impulses: s.impulses, orientation: s.orientation });
  const offsets = Array.from({ length: MAX_OCTAVES }, (_, i) => noise.offsets[i] ?? [0, 0, 0]);
  const constants: Record<string, string> = {
    uOctaves: `const int uOctaves = ${s.octaves};`,
    uPersistence: `const float uPersistence = ${float(s.persistence)};`,
    uFrequency: `const float uFrequency = ${float(s.frequency)};`,
    uLacunarity: `const float uLacunarity = ${float(s.lacunarity)};`,
    uWarp: `const float uWarp = ${float(s.warp ?? 0)};`,
    uSeed: `const int uSeed = ${s.seed ?? 0};`,
    uJitter: `const float uJitter = ${float(s.jitter ?? 1)};`,
    uGaborFrequency: `const float uGaborFrequency = ${float(s.gaborFrequency ?? 2)};`,
    uGaborBandwidth: `const float uGaborBandwidth = ${float(s.bandwidth ?? 2)};`,
    uGaborThreshold: `const float uGaborThreshold = ${float(gabor.threshold)};`,
    uGaborScale: `const float uGaborScale = ${float(gabor.scale)};`,
    uGaborDirection: `const vec3 uGaborDirection = ${vec3(gabor.direction)};`,
    uTapsExtra: 'const int uTapsExtra = 0;',
    uOctaveOffset: `const vec3 uOctaveOffset[MAX_OCTAVES] = vec3[MAX_OCTAVES](${offsets.map(vec3).join(', ')});`,
    // The cloud layer's octave turns (OCTAVE_SPIN, which an export leaves undefined).
    uOctaveSpin: `const float uOctaveSpin[MAX_OCTAVES] = float[MAX_OCTAVES](${offsets.map(() => '0.0').join(', ')});`,
  };
  const body = stripComments(inline('noise_controls')).replace(/^[ \t]*uniform\s+(?:(?:highp|mediump|lowp)\s+)?\w+\s+(\w+)[^;]*;[^\n]*$/gm, (line, name: string) => {
    const c = constants[name];
    if (c === undefined) throw new Error(`exportGlsl: the uniform ${name} has no constant (${line.trim()})`);
    return c;
  });

  const defines: string[] = [];
  for (const spec of SCHEMA) if (groupOf(spec) === source && spec.define) defines.push(`#define ${spec.define} ${uniformValue(spec, values[keyOf(spec)]!) as number}`);
  if (noise.lattice) defines.push(`#define NOISE_PERIOD ${noise.lattice}`);
  if (noise.tile) defines.push('#define TILE_OCTAVES');
  const perm = Array.from(permutationTable(s.seed ?? 0)).join(', ');

  const where = source === 'planet'
    ? "Noise Lab's planet evaluates it on its unit sphere, p its surface normal"
    : values.shape === 'layer'
      ? "Noise Lab's cloud layer evaluates it at points relative to the planet's centre, turned with the planet and its weather"
      : "Noise Lab's cloud evaluates it at points relative to its box's centre";
  return `// noiseLab: procedural noise exported from Noise Lab ${version}, the ${source}'s noise.
//
// float noiseLab(vec3 p)
//   p: the point to evaluate, in the units the frequency counts cells per: the first octave has
//      ${s.frequency} lattice cells a unit. Any vec3; for a 2D slice hold z fixed.
//      ${where}.
//   returns: ${rangeOf(s).join('\n//      ')}
//      The octaves' sum is divided by the sum of their weights, so it spans what one octave does.
//
// Exported with:
${settingsOf(source, values, noise, time).map((l) => `//   ${l}`).join('\n')}
//
// GLSL ES 3.00 (WebGL2), highp, self-contained: no uniforms, textures or includes; the settings
// are constants. Put it before your main():
//   three.js: new THREE.ShaderMaterial({ glslVersion: THREE.GLSL3, fragmentShader: this text +
//             'out vec4 color; in vec3 vPosition; void main() { float n = noiseLab(vPosition); color = vec4(vec3(0.5 + 0.5 * n), 1.0); }', ... })
//   Shadertoy: paste it above mainImage, then
//             void mainImage(out vec4 c, in vec2 f) { float n = noiseLab(vec3(4.0 * f / iResolution.y, 0.0)); c = vec4(vec3(0.5 + 0.5 * n), 1.0); }
// Its helpers (nl_fade, nl_grad, fbm, ...) share the global namespace: rename them if yours clash.
precision highp float;
precision highp int;

${defines.join('\n')}
const int PERM[512] = int[512](${perm});
${body}
${noise.code === null ? '' : `${USER_CODE_MARK}\n${noise.code.trimEnd()}\n`}float noiseLab(vec3 p) { return fbm(p, controlledFbm(uOctaves)); }
`;
}
