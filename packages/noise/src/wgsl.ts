// The WGSL as strings: fn noiseLab(p: vec3f) -> f32 for a chosen noise, with its gradients, and
// the same header as the GLSL's.
import { noiseWgsl, WGSL_CONTROLS } from '../../../src/noise/wgsl';
import type { FractalSettings } from '../../../src/noise/index';
import { glslNoise, headerOf, settingsOf } from './glsl';

export { WGSL_CONTROLS };

/**
 * fn noiseLab(p: vec3f) -> f32 as WGSL text, the same noise the twins compute: `fractal(x, y, z,
 * settings)` in float64, this in float32. With it, fn fractalD(p: vec3f) -> vec4f and the
 * basis's own (perlinD, valueD, simplexD, worleyD, gaborD) give the value and its gradient.
 */
export function wgsl(settings: Partial<FractalSettings> = {}): string {
  const s = settingsOf(settings);
  return noiseWgsl(glslNoise(s), headerOf(s));
}

/** Each basis's fBm as the app's defaults have it (6 octaves, persistence ½, lacunarity 2, frequency 1), as text to import. */
export const PERLIN = /* @__PURE__ */ wgsl({ basis: 'perlin' });
export const VALUE = /* @__PURE__ */ wgsl({ basis: 'value' });
export const SIMPLEX = /* @__PURE__ */ wgsl({ basis: 'simplex' });
export const WORLEY = /* @__PURE__ */ wgsl({ basis: 'worley' });
export const GABOR = /* @__PURE__ */ wgsl({ basis: 'gabor' });
