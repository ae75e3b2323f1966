import {
  PLANET_HEIGHT_INPUTS,
  SCHEMA,
  SPEC_BY_PATH,
  coerce,
  groupOf,
  keyOf,
  type Params,
  type Value,
} from '../model/params';
import { AMPLITUDE_AS_IT_CAME, findPreset, PRESETS, type Preset } from './presets';
import { findStep, STEPS, type Step } from '../model/steps';
import { decodeCode, encodeCode } from '../model/codec';

export interface UrlState {
  /** Schema values the query sets, already validated. */
  readonly values: ReadonlyMap<string, Value>;
  /** `?t=SECONDS`: time frozen at this value, or null for live time. */
  readonly frozenTime: number | null;
  /** `?preset=NAME`: a built-in look, applied before the other parameters. */
  readonly preset: Preset | null;
  /** `?step=NAME`: a step of the lecture in the noise view, applied after the preset. */
  readonly step: Step | null;
  /** `?cam=X,Y,Z`: where the camera looks from (at the planet's centre). */
  readonly camera: readonly [number, number, number] | null;
  /** One line per ignored or clamped entry, for console.warn. */
  readonly warnings: readonly string[];
}

const MAX_ENTRIES = 256;
/** Short forms: `?stats=1` is `?view.stats=1`. */
const ALIASES: Readonly<Record<string, string>> = { stats: 'view.stats' };
const MAX_TIME = 1e6;
/**
 * The links' version: 2 since Amplitude was normalised (src/model/planet-heights.ts). A link that sets
 * the planet's noise or Amplitude and has no version was made before: it keeps the rule it was made with.
 */
export const LINK_VERSION = 2;

/**
 * Parse `location.search`, and `location.hash`, where links keep the custom basis's code (long
 * query strings are refused by some servers; the hash never leaves the browser). Never throws:
 * bad entries become warnings.
 */
export function parseQuery(search: string, hash = ''): UrlState {
  const values = new Map<string, Value>();
  const warnings: string[] = [];
  let frozenTime: number | null = null;
  let preset: Preset | null = null;
  let step: Step | null = null;
  let camera: [number, number, number] | null = null;
  let version: number | null = null;
  let count = 0;

  const entries = [...new URLSearchParams(search), ...new URLSearchParams(hash.replace(/^#/, ''))];
  for (const [key, raw] of entries) {
    if (++count > MAX_ENTRIES) {
      warnings.push(`URL has more than ${MAX_ENTRIES} parameters; ignoring the rest`);
      break;
    }
    if (key === 't') {
      const t = raw.length <= 32 && raw.trim() !== '' ? Number(raw) : NaN;
      if (Number.isFinite(t)) frozenTime = Math.min(MAX_TIME, Math.max(-MAX_TIME, t));
      else warnings.push(`t: ${JSON.stringify(raw.slice(0, 32))} is not a time in seconds; time runs live`);
      continue;
    }
    if (key === 'cam') {
      const v = raw.length <= 96 ? raw.split(',').map((x) => (x.trim() === '' ? NaN : Number(x))) : [];
      if (v.length === 3 && v.every(Number.isFinite) && Math.hypot(...v) > 0) camera = v as [number, number, number];
      else
        warnings.push(`cam: ${JSON.stringify(raw.slice(0, 64))} is not three numbers x,y,z; keeping the default view`);
      continue;
    }
    if (key === 'v') {
      version = Number(raw.slice(0, 8));
      if (version !== LINK_VERSION)
        warnings.push(
          `v: ${JSON.stringify(raw.slice(0, 32))} is not a link version (${LINK_VERSION}): read as ${LINK_VERSION}`,
        );
      continue;
    }
    if (key === 'preset') {
      preset = findPreset(raw.slice(0, 64)) ?? null;
      if (!preset)
        warnings.push(
          `preset: ${JSON.stringify(raw.slice(0, 64))} is not one of ${PRESETS.map((p) => p.name).join(', ')}; ignored`,
        );
      continue;
    }
    if (key === 'step') {
      step = findStep(raw.slice(0, 64)) ?? null;
      if (!step)
        warnings.push(
          `step: ${JSON.stringify(raw.slice(0, 64))} is not one of ${STEPS.map((s) => s.name).join(', ')}; ignored`,
        );
      continue;
    }
    const path = ALIASES[key] ?? key;
    const spec = SPEC_BY_PATH.get(path);
    if (!spec) {
      warnings.push(`unknown URL parameter ${JSON.stringify(key.slice(0, 64))}; ignored`);
      continue;
    }
    if (spec.kind === 'code') {
      const d = decodeCode(raw);
      if (d.ok) values.set(path, d.code);
      else warnings.push(`${path}: the link's code ${d.why}; keeping the current code`);
      continue;
    }
    const c = coerce(spec, raw);
    if (c.warning) warnings.push(c.warning);
    if (c.ok) values.set(path, c.value);
  }
  if (version === null && [...values.keys()].some(shapesThePlanet)) asItCame(values, preset);
  return { values, frozenTime, preset, step, camera, warnings };
}

/** Whether a control moves the planet's surface: its noise or its Amplitude. The code travels
 * in the hash and alone does not (planet.basis=custom does). */
const shapesThePlanet = (path: string): boolean =>
  path === 'planet.amplitude' || (path !== 'planet.code' && PLANET_HEIGHT_INPUTS.includes(path));

/**
 * A link made before Amplitude was normalised drew r = 1 + Amplitude × h, h as the noise came:
 * it keeps that rule, and its Amplitude (or, where it gave none, the default or its preset's of then).
 */
function asItCame(values: Map<string, Value>, preset: Preset | null): void {
  if (!values.has('planet.heights')) values.set('planet.heights', 'as it comes');
  if (!values.has('planet.amplitude'))
    values.set('planet.amplitude', preset?.amplitudeAsItCame ?? AMPLITUDE_AS_IT_CAME);
}

/**
 * The query that reproduces a look: every parameter that is not at its default, and the view and
 * frozen time when given.
 */
export function toQuery(params: Params, view: { camera?: readonly number[]; t?: number | null } = {}): string {
  const q = new URLSearchParams();
  if (view.t !== undefined && view.t !== null) q.set('t', String(view.t));
  if (view.camera) q.set('cam', view.camera.map((x) => Number(x.toFixed(3))).join(','));
  for (const spec of SCHEMA) {
    const v = params[groupOf(spec)][keyOf(spec)];
    if (v !== spec.default && v !== undefined && spec.kind !== 'code') q.set(spec.path, String(v));
  }
  // A link that shapes the planet says which Amplitude it means (the rule parseQuery reads it by).
  const s = [...q.keys()].some(shapesThePlanet) ? `v=${LINK_VERSION}&${q.toString()}` : q.toString();
  return s ? `?${s}` : '';
}

/** The hash that carries the codes that are not the default, compressed: `#planet.code=…`. */
export function toHash(params: Params): string {
  const q = new URLSearchParams();
  for (const spec of SCHEMA) {
    const v = params[groupOf(spec)][keyOf(spec)];
    if (spec.kind === 'code' && v !== spec.default) q.set(spec.path, encodeCode(v as string));
  }
  const s = q.toString();
  return s ? `#${s}` : '';
}
