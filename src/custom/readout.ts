// The Compare with readout: the object's basis against a built-in one over the noise view's
// slice, measured on the GPU. Part of the editor's chunk: only an open editor shows it.
import type { NoiseLab } from '../app/app';
import { objectNoise, type Source } from '../model/object-noise';
import type { COMPARES } from '../model/params';

/** The readout's grid over the noise view, a side. */
const READOUT_GRID = 96;

export interface Difference {
  largest: number;
  mean: number;
  points: number;
}

/**
 * The object's basis against the function it is compared with, over the noise view's slice (at
 * the first octave's lattice, as the difference layer shows it): the largest and the mean |difference|.
 */
export function difference(app: NoiseLab, source: Source): Difference {
  const p = app.store.params;
  const noise = objectNoise(p, source);
  const canvas = app.renderer.domElement;
  const w = Math.max(1, canvas.clientWidth),
    h = Math.max(1, canvas.clientHeight);
  // Over the flat slice the view shows (or would show, when it unrolls a sphere).
  const [x0, y0] = app.explorer.viewAt(0, h, w);
  const [x1, y1] = app.explorer.viewAt(w, 0, w);
  const z = p.explorer.z as number;
  const n = READOUT_GRID,
    f = noise.settings.frequency;
  const points = new Float32Array(3 * n * n);
  for (let j = 0; j < n; j++)
    for (let i = 0; i < n; i++) {
      points.set(
        [(x0 + ((i + 0.5) / n) * (x1 - x0)) * f, (y0 + ((j + 0.5) / n) * (y1 - y0)) * f, z * f],
        3 * (j * n + i),
      );
    }
  const d = app.sampler.sampleDifference(noise, p[source].compare as (typeof COMPARES)[number], points);
  let largest = 0,
    sum = 0;
  for (const v of d) {
    const a = Math.abs(v);
    if (!(a <= largest)) largest = a;
    sum += a;
  }
  return { largest, mean: sum / d.length, points: d.length };
}

/** A difference as the readout writes it. */
export const format = (v: number): string =>
  v === 0 ? '0' : Number.isNaN(v) ? 'NaN' : v >= 0.01 ? v.toFixed(3) : v.toExponential(1);
