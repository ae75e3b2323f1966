// The custom basis has no float64 twin: what the app measures of it (the palettes' levels, the
// cloud's spread, the spectrum) is sampled on the GPU, by the app's sampler, set here at start.
import type { ObjectNoise } from '../model/object-noise';
import { Vector3 } from 'three';
import type { NoiseAt, Search } from '../noise/stats';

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

/** The most rounds the compass search takes: each is one call to the GPU. */
const COMPASS_STEPS = 10;
const X = new Vector3(1, 0, 0),
  Y = new Vector3(0, 1, 0);

/**
 * surfaceHeights' search where there is no gradient: a compass search on the unit sphere, every
 * start's four steps along it in one call to `f` a round, a rise lengthening the step and a fall
 * halving it.
 */
export const compass =
  (f: NoiseAt, steps = COMPASS_STEPS): Search =>
  (starts, value, signs) => {
    const here = starts.map((p) => new Vector3(...p));
    const step = here.map(() => 0.05);
    const u = new Vector3(),
      v = new Vector3();
    for (let round = 0; round < steps; round++) {
      // Four steps along the sphere: ± p × an axis away from p, ± p × that.
      const tried = here.flatMap((p, i) => {
        u.crossVectors(p, Math.abs(p.y) < 0.9 ? Y : X).normalize();
        v.crossVectors(p, u);
        return [u, v].flatMap((d) =>
          [1, -1].map((k) =>
            p
              .clone()
              .addScaledVector(d, k * step[i]!)
              .normalize(),
          ),
        );
      });
      const out = f(Float64Array.from(tried.flatMap((q) => q.toArray())));
      here.forEach((_, i) => {
        let k = -1;
        for (let j = 0; j < 4; j++)
          if (signs[i]! * out[4 * i + j]! > (k < 0 ? value[i]! : signs[i]! * out[4 * i + k]!)) k = j;
        step[i]! *= k < 0 ? 0.5 : 1.2;
        if (k >= 0) (here[i] = tried[4 * i + k]!), (value[i] = signs[i]! * out[4 * i + k]!);
      });
    }
    return value;
  };
