// Runs the spectrum analysis off the main thread, so rendering never waits for it.
import type { Fbm, Offsets } from '../noise/fbm';
import { permutationTable } from '../noise/perlin';
import { analyse } from './spectrum';

export interface AnalysisRequest {
  id: number;
  spec: Omit<Fbm, 'perm'>;
  n: number;
  extent: number;
  /** The slice's centre (its z the plane's), and the octaves' offsets (the cloud's drift). */
  origin: [number, number, number];
  offsets: Offsets;
  /** The slice's values, when the main thread sampled them (the custom basis, on the GPU). */
  samples?: Float64Array;
}

self.onmessage = (e: MessageEvent<AnalysisRequest>) => {
  const { id, spec, n, extent, origin, offsets, samples } = e.data;
  try {
    const result = analyse({ ...spec, perm: permutationTable(spec.seed ?? 0) }, n, extent, origin, offsets, samples);
    self.postMessage({ id, result });
  } catch (err) {
    self.postMessage({ id, error: err instanceof Error ? err.message : String(err) });
  }
};
