// The GLSL as strings: float noiseLab(vec3 p) for a chosen noise, with Copy GLSL's header.
import { version } from '../package.json';
import { MAX_OCTAVES, glslRange, glslValues, noiseGlsl, type GlslHeader, type GlslNoise, type GlslValue } from '../../../src/noise/glsl';
import type { FractalSettings } from '../../../src/noise/index';

export { MAX_OCTAVES, glslRange, glslValues, type GlslValue };

/** A noise for the GPU: the fractal's settings (Perlin, fBm, by default), and whether its controls stay uniforms. */
export interface GlslOptions extends Partial<FractalSettings> {
  /** Keep the controls as uniforms (the three.js helper sets them), not constants. */
  uniforms?: boolean;
}

const DEFAULTS: FractalSettings = { octaves: 6, persistence: 0.5, lacunarity: 2, frequency: 1 };

/** The settings with their defaults, as `glsl()` and the twins' `fractal()` read them. */
export function settingsOf(options: Partial<FractalSettings> = {}): FractalSettings {
  const { uniforms: _, ...s } = options as GlslOptions;
  const settings = { ...DEFAULTS, ...s };
  if (!(settings.octaves >= 1 && settings.octaves <= MAX_OCTAVES)) throw new RangeError(`octaves: 1 to ${MAX_OCTAVES}, not ${settings.octaves}`);
  if (settings.basis === 'custom') throw new TypeError("basis: 'custom' needs your own userNoise; write it after the text glsl() returns for 'perlin' instead");
  return { ...settings, tile: settings.tile ?? (settings.period ?? 0) > 0 };
}

/** What the GLSL is written for: the settings, their period as the lattice's wrap, no drift, no code of the user's. */
export function glslNoise(settings: FractalSettings): GlslNoise {
  const period = settings.period ?? 0;
  return { settings, lattice: period, tile: settings.tile ?? period > 0, offsets: [], code: null };
}

/** The settings in the header's words. */
function words(s: FractalSettings): string[] {
  const { perm: _, tile: __, ...shown } = s as FractalSettings & { perm?: unknown };
  return [Object.entries(shown).map(([k, v]) => `${k} ${String(v)}`).join(', ')];
}

/** The header every text of this package opens with: whose noise, its settings, its version. */
export function headerOf(settings: FractalSettings): GlslHeader {
  return { title: `@noise-lab/noise's ${settings.basis ?? 'perlin'} ${settings.fractal ?? 'fbm'}`, settings: words(settings), where: 'Evaluate it anywhere: p in your own units', version };
}

/**
 * float noiseLab(vec3 p) as GLSL ES 3.00 text, the same noise the twins compute: `fractal(x, y, z,
 * settings)` in float64, this in float32. Its header says its range, how to call it and its version.
 * With it, vec4 fractalD(vec3 p) and the basis's own (perlinD, ...) give the value and its gradient.
 */
export function glsl(options: GlslOptions = {}): string {
  const settings = settingsOf(options);
  return noiseGlsl(glslNoise(settings), headerOf(settings), { uniforms: options.uniforms === true });
}

/** Each basis's fBm as the app's defaults have it (6 octaves, persistence ½, lacunarity 2, frequency 1), as text to import. */
export const PERLIN = /* @__PURE__ */ glsl({ basis: 'perlin' });
export const VALUE = /* @__PURE__ */ glsl({ basis: 'value' });
export const SIMPLEX = /* @__PURE__ */ glsl({ basis: 'simplex' });
export const WORLEY = /* @__PURE__ */ glsl({ basis: 'worley' });
export const GABOR = /* @__PURE__ */ glsl({ basis: 'gabor' });
