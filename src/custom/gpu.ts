// The custom basis has no float64 twin: what the app measures of it (the palettes' levels, the
// cloud's spread, the spectrum) is sampled on the GPU, by the app's sampler, set here at start.
import type { ObjectNoise } from '../object-noise';
import type { NoiseAt } from '../noise/stats';

type Sample = (noise: ObjectNoise, points: Float32Array) => Float32Array;
let sample: Sample | null = null;

export function provideGpuNoise(fn: Sample | null): void {
  sample = fn;
}

/** The object's noise at x, y, z triples, on the GPU. */
export function gpuNoise(noise: ObjectNoise): NoiseAt {
  return (points) => {
    if (!sample) throw new Error('the custom basis is sampled on the GPU, and no GPU sampler is set');
    return sample(noise, Float32Array.from(points));
  };
}
