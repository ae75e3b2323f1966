// Runs the spectrum analysis off the main thread, so rendering never waits for it.
import type { Fbm } from '../noise/fbm';
import { permutationTable } from '../noise/perlin';
import { analyse } from './spectrum';

export interface AnalysisRequest {
  id: number;
  spec: Omit<Fbm, 'perm'>;
  n: number;
  extent: number;
}

self.onmessage = (e: MessageEvent<AnalysisRequest>) => {
  const { id, spec, n, extent } = e.data;
  try {
    const result = analyse({ ...spec, perm: permutationTable(spec.seed ?? 0) }, n, extent);
    self.postMessage({ id, result });
  } catch (err) {
    self.postMessage({ id, error: err instanceof Error ? err.message : String(err) });
  }
};
