// The cloud's fractal standardised: density.glsl maps it to [0, 1] by its own mean and spread,
// so Coverage and Density mean the same whatever the basis and fractal.
import { fbmOf, type Params } from '../model/params';
import { objectNoise } from '../model/object-noise';
import { fbmStats } from '../noise/stats';
import { gpuNoise } from '../gpu/gpu-noise';

/** The fractal is mapped to [0, 1] as 0.5 ± this many standard deviations of its own. */
const NOISE_SIGMAS = 2.2;

/**
 * The cloud's fractal measured on its float64 twin (the user's code: on the GPU): its mean, and
 * the spread that density.glsl maps to [0, 1].
 */
export function standardise(params: Params): { mean: number; spread: number } {
  const settings = fbmOf(params.cloud);
  const noise = objectNoise(params, 'cloud');
  const { mean, std } =
    noise.code !== null
      ? fbmStats(gpuNoise({ ...noise, offsets: [] }), 512, settings.frequency)
      : fbmStats(settings, settings.basis === 'gabor' ? 128 : 512);
  return { mean, spread: Math.max(1e-3, NOISE_SIGMAS * std) };
}
