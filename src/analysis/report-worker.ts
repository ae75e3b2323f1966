// The report card's measuring, off the main thread: the GPU's samples of the noise, and Improved
// Noise's float64 twin at the same points (one octave for the basis's measures, the object's
// fractal for the noise's), through the same measures.
import { fbm, type Offsets } from '../noise/fbm';
import { permutationTable } from '../noise/perlin';
import { measure, type Measures } from './measures';
import { precision, type Precision } from './precision';
import { plan, twinValues, type Part, type Plan, type Settings } from './sampling-plan';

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
  precision: Precision | null;
}

/** The GPU's values far out against the noise's own twin there (none for the user's GLSL). */
function farOut(s: Settings, p: Plan, offsets: Offsets, values: Record<Part, Float32Array>): Precision | null {
  if (s.basis === 'custom') return null;
  const spec = { ...s, perm: permutationTable(s.seed ?? 0) };
  const at = p.precision;
  const twin = Float64Array.from({ length: at.length / 3 }, (_, i) =>
    fbm(at[3 * i]!, at[3 * i + 1]!, at[3 * i + 2]!, spec, offsets),
  );
  return precision(s, values.precision, twin, p.shift ? values.wrapped : null);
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
    const p = plan(settings, tile);
    const measures = measure(settings, p, values);
    const result: ReportResult = {
      measures,
      reference: last.measures,
      precision: farOut(settings, p, offsets, values),
    };
    self.postMessage({ id, result });
  } catch (err) {
    self.postMessage({ id, error: err instanceof Error ? err.message : String(err) });
  }
};
