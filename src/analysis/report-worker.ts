// The report card's measuring, off the main thread: the GPU's samples of the noise, and Improved
// Noise's float64 twin at the same points (one octave for the basis's measures, the object's
// fractal for the noise's), through the same measures.
import type { Offsets } from '../noise/fbm';
import { measure, type Measures } from './measures';
import { plan, twinValues, type Part, type Settings } from './sampling-plan';

export interface ReportRequest {
  id: number;
  settings: Settings;
  tile: boolean;
  offsets: Offsets;
  values: Record<Part, Float32Array>;
}

export interface ReportResult {
  measures: Measures;
  reference: Measures;
}

let last: { key: string; measures: Measures } | null = null;

self.onmessage = (e: MessageEvent<ReportRequest>) => {
  const { id, settings, tile, offsets, values } = e.data;
  try {
    const key = JSON.stringify([
      settings.octaves,
      settings.persistence,
      settings.lacunarity,
      settings.frequency,
      settings.fractal,
      settings.warp,
      settings.seed,
      settings.period,
      tile,
      offsets,
    ]);
    if (last?.key !== key) {
      const perlin: Settings = { ...settings, basis: 'perlin' };
      const p = plan(perlin, tile);
      last = { key, measures: measure(perlin, p, twinValues(perlin, p, offsets)) };
    }
    const measures = measure(settings, plan(settings, tile), values);
    self.postMessage({ id, result: { measures, reference: last.measures } satisfies ReportResult });
  } catch (err) {
    self.postMessage({ id, error: err instanceof Error ? err.message : String(err) });
  }
};
