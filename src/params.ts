// The one parameter schema. GUI ranges, shader uniforms and URL parsing all read it:
// adding a control is one entry here.
import { BASES, FRACTALS, PERIODIC_BASES, type Fbm } from './noise/fbm';
import { INTERPOLATIONS } from './noise/value';
import { GABOR_DIRECTIONS } from './noise/gabor';
import { WORLEY_DISTANCES, WORLEY_RETURNS } from './noise/worley';
import { QUALITIES } from './quality';

export type Group = 'planet' | 'cloud' | 'light' | 'animation' | 'view' | 'explorer' | 'export';

interface Base<K extends string, V> {
  /** Dotted path, also the URL key: `planet.octaves`. */
  readonly path: `${Group}.${K}`;
  /** Label shown in the GUI (unique inside its folder: lil-gui save/load needs it). */
  readonly name: string;
  readonly default: V;
  /** Uniform fed by this value, if any. Enums feed their option index. */
  readonly uniform?: string;
  /**
   * Shader define fed by this value's option index instead: for choices that pick code paths.
   * A software rasteriser runs every branch of a uniform switch; a define compiles one variant.
   */
  readonly define?: string;
}

export interface NumberSpec extends Base<string, number> {
  readonly kind: 'number';
  readonly min: number;
  readonly max: number;
  readonly step: number;
}
export interface BoolSpec extends Base<string, boolean> {
  readonly kind: 'bool';
}
export interface EnumSpec extends Base<string, string> {
  readonly kind: 'enum';
  readonly options: readonly string[];
}
export type ParamSpec = NumberSpec | BoolSpec | EnumSpec;
export type Value = number | boolean | string;

const num = (path: NumberSpec['path'], name: string, def: number, min: number, max: number, step: number, uniform?: string): NumberSpec =>
  ({ kind: 'number', path, name, default: def, min, max, step, uniform });
const bool = (path: BoolSpec['path'], name: string, def: boolean, uniform?: string): BoolSpec =>
  ({ kind: 'bool', path, name, default: def, uniform });
const choice = (path: EnumSpec['path'], name: string, options: readonly string[], def: string, uniform?: string): EnumSpec =>
  ({ kind: 'enum', path, name, options, default: def, uniform });
const variant = (path: EnumSpec['path'], name: string, options: readonly string[], def: string, define: string): EnumSpec =>
  ({ kind: 'enum', path, name, options, default: def, define });

export const NOISE_SOURCES = ['procedural', 'baked'] as const;

export const PALETTES = ['terrain', 'cosine', 'gas giant', 'lunar'] as const;
export const VIEW_MODES = ['scene', 'noise'] as const;
export const COLORMAPS = ['grey', 'viridis', 'palette'] as const;
export const LAYERS = ['noise', 'hash'] as const;
export const STORAGES = ['procedural', 'baked'] as const;

/** The noise controls planet and cloud share, each with its own values. */
function noiseControls(g: 'planet' | 'cloud', d: { octaves: number; persistence: number; frequency: number; lacunarity: number; seed: number }): ParamSpec[] {
  return [
    variant(`${g}.basis`, 'Basis', BASES, 'perlin', 'NOISE_BASIS'),
    variant(`${g}.interpolation`, 'Interpolation', INTERPOLATIONS, 'quintic', 'NOISE_INTERPOLATION'),
    // Worley only: f1 the nearest feature point's distance, f2 the second's, f2-f1 the borders.
    variant(`${g}.worleyReturn`, 'Cells: f1 near, f2 next', WORLEY_RETURNS, 'f1', 'WORLEY_RETURN'),
    variant(`${g}.distance`, 'Cells: distance', WORLEY_DISTANCES, 'euclidean', 'WORLEY_DISTANCE'),
    num(`${g}.jitter`, 'Cells: jitter', 1, 0, 1, 0.01, 'uJitter'),
    // Gabor only: kernels in random directions or one, their cosine's frequency F0 (cycles per
    // lattice cell), the one direction, the Gaussian's bandwidth, and impulses per cell.
    variant(`${g}.gaborDirections`, 'Gabor: directions', GABOR_DIRECTIONS, 'isotropic', 'GABOR_DIRECTIONS'),
    num(`${g}.gaborFrequency`, 'Gabor: F0 (cycles a cell)', 2, 0.25, 8, 0.01, 'uGaborFrequency'),
    num(`${g}.orientation`, 'Gabor: orientation (°)', 0, 0, 180, 1),
    num(`${g}.bandwidth`, 'Gabor: bandwidth', 2, 1.5, 4, 0.01, 'uGaborBandwidth'),
    num(`${g}.impulses`, 'Gabor: impulses a cell', 8, 1, 32, 1),
    variant(`${g}.fractal`, 'Fractal', FRACTALS, 'fbm', 'NOISE_FRACTAL'),
    num(`${g}.octaves`, 'Octaves', d.octaves, 1, 10, 1, 'uOctaves'),
    num(`${g}.persistence`, 'Persistence', d.persistence, 0, 1, 0.01, 'uPersistence'),
    num(`${g}.frequency`, 'Frequency', d.frequency, 0.1, 8, 0.01, 'uFrequency'),
    num(`${g}.lacunarity`, 'Lacunarity', d.lacunarity, 1, 4, 0.01, 'uLacunarity'),
    num(`${g}.warp`, 'Warp', 0, 0, 2, 0.01, 'uWarp'),
    num(`${g}.seed`, 'Seed', d.seed, 0, 9999, 1, 'uSeed'),
    // Tileable noise: repeats every period / frequency along each axis (src/noise/fbm.ts).
    num(`${g}.period`, 'Period (cells, 0 off)', 0, 0, 256, 1),
  ];
}

export const SCHEMA: readonly ParamSpec[] = [
  bool('planet.enabled', 'Show planet', true),
  num('planet.detail', 'Detail', 40, 1, 160, 1),
  ...noiseControls('planet', { octaves: 6, persistence: 0.5, frequency: 1.4, lacunarity: 2, seed: 0 }),
  num('planet.amplitude', 'Amplitude', 0.24, 0, 0.5, 0.001, 'uAmplitude'),
  num('planet.seaLevel', 'Sea level', 0, -1, 1, 0.01, 'uSeaLevel'),
  choice('planet.palette', 'Palette', PALETTES, 'terrain', 'uPalette'),

  bool('cloud.enabled', 'Show cloud', true),
  choice('cloud.quality', 'Quality', QUALITIES, 'auto'),
  // While time runs, march a sixteenth of the pixels a frame and reproject the rest (src/cloud/temporal.ts).
  bool('cloud.temporal', 'Temporal reuse', true),
  // The basis computed at every sample, or baked once into a tileable 3D texture (src/cloud/bake.ts).
  choice('cloud.noiseSource', 'Noise source', NOISE_SOURCES, 'baked'),
  ...noiseControls('cloud', { octaves: 5, persistence: 0.5, frequency: 1.2, lacunarity: 2.1, seed: 0 }),
  num('cloud.density', 'Density', 40, 0, 100, 0.1, 'uDensity'),
  // The cumulus model (src/shaders/cloud/density.glsl): how much of the noise becomes cloud, the
  // vertical profile, and the detail that erodes its edges.
  num('cloud.coverage', 'Coverage', 0.6, 0, 1, 0.01, 'uCoverage'),
  num('cloud.profile', 'Profile (stratus–cumulus)', 0.75, 0, 1, 0.01, 'uProfile'),
  num('cloud.erosion', 'Erosion', 0.4, 0, 1, 0.01, 'uErosion'),
  num('cloud.erosionFrequency', 'Erosion frequency', 6, 1, 16, 0.1, 'uErosionFrequency'),
  num('cloud.anisotropy', 'Forward scatter', 0.5, -0.9, 0.9, 0.01, 'uAnisotropy'),
  num('cloud.sunlight', 'Sunlight', 1, 0, 2, 0.01, 'uSunlight'),
  num('cloud.multiScatter', 'Scattering octaves', 4, 1, 8, 1, 'uMultiScatter'),
  num('cloud.powder', 'Powder', 0.5, 0, 1, 0.01, 'uPowder'),

  // Where the sun is (src/light.ts): the planet's shading, the cloud's light and the sky follow.
  num('light.azimuth', 'Azimuth', 8.5, 0, 360, 0.1),
  num('light.elevation', 'Elevation', 19.1, -90, 90, 0.1),

  num('animation.speed', 'Speed', 1, 0, 5, 0.01),
  // Time that loops: what moves comes back to where it was every `loop` seconds of scene time.
  num('animation.loop', 'Loop (s, 0 off)', 0, 0, 120, 0.5),
  bool('animation.paused', 'Pause', false),

  // The scene, or a 2D slice of one object's noise (src/explorer.ts).
  choice('view.mode', 'Show', VIEW_MODES, 'scene'),
  bool('view.wireframe', 'Wireframe', false),
  bool('view.autoRotate', 'Auto-rotate', true),
  bool('view.stats', 'Frame time', false),

  // The noise view: which object's noise, where the slice is, and how it is drawn.
  choice('explorer.source', 'Noise of', ['planet', 'cloud'], 'planet'),
  // The lattice hash alone (one random value a cell, the lecture's white noise), or the noise.
  choice('explorer.layer', 'Layer', LAYERS, 'noise', 'uLayer'),
  num('explorer.x', 'Centre x', 0, -1000, 1000, 0.001, 'uViewX'),
  num('explorer.y', 'Centre y', 0, -1000, 1000, 0.001, 'uViewY'),
  num('explorer.z', 'Slice z', 0, -1000, 1000, 0.001, 'uSliceZ'),
  num('explorer.width', 'Width (units)', 4, 0.05, 400, 0.01, 'uViewWidth'),
  bool('explorer.lattice', 'Lattice lines', false, 'uLattice'),
  choice('explorer.colormap', 'Colours', COLORMAPS, 'grey', 'uColormap'),
  // The lecture's explicit noise: the slice stored over one period in a texture, read back filtered.
  choice('explorer.storage', 'Storage', STORAGES, 'procedural'),
  num('explorer.texels', 'Texels a cell', 8, 2, 64, 1),

  // Exports of the noise view's source (src/export-image.ts, src/export-glsl.ts).
  num('export.size', 'Size (px)', 1024, 64, 4096, 1),
  choice('export.bits', 'Bits', ['8', '16'], '16'),
  bool('export.tile', 'Tile (needs a Period)', false),
];

/** The Gabor controls, by key (planet and cloud each have them). */
export const GABOR_CONTROLS: readonly string[] = ['gaborDirections', 'gaborFrequency', 'orientation', 'bandwidth', 'impulses'];

/** The planet parameters its height field depends on (the bake and the analysis both follow these). */
export const NOISE_INPUTS: readonly string[] = ['octaves', 'persistence', 'frequency', 'lacunarity', 'warp', 'seed', 'period', 'basis', 'interpolation', 'fractal', 'worleyReturn', 'distance', 'jitter', ...GABOR_CONTROLS];
export const PLANET_HEIGHT_INPUTS: readonly string[] = NOISE_INPUTS.map((k) => `planet.${k}`);

/** The period an object's noise repeats with: its Period where its basis can tile (simplex cannot), else 0. */
export function tilePeriod(values: Params['planet']): number {
  return PERIODIC_BASES.includes(values.basis as string) ? (values.period as number) : 0;
}

/** The noise controls whose twin setting has the same name and value. */
const SAME_KEYS = ['octaves', 'persistence', 'lacunarity', 'frequency', 'basis', 'interpolation', 'fractal', 'warp', 'seed', 'worleyReturn', 'distance', 'jitter', 'gaborFrequency', 'bandwidth', 'impulses'] as const;

/** An object's noise controls as the twins' settings (src/noise/fbm.ts); Gabor's orientation in radians. */
export function fbmOf(values: Params['planet']): Omit<Fbm, 'perm'> {
  const same = Object.fromEntries(SAME_KEYS.map((k) => [k, values[k]])) as Pick<Fbm, (typeof SAME_KEYS)[number]>;
  return {
    ...same,
    orientation: ((values.orientation as number) * Math.PI) / 180,
    isotropic: values.gaborDirections === 'isotropic',
    period: tilePeriod(values),
  };
}

export const SPEC_BY_PATH: ReadonlyMap<string, ParamSpec> = new Map(SCHEMA.map((s) => [s.path, s]));

export type Params = Record<Group, Record<string, Value>>;

export function groupOf(spec: ParamSpec): Group {
  return spec.path.slice(0, spec.path.indexOf('.')) as Group;
}
export function keyOf(spec: ParamSpec): string {
  return spec.path.slice(spec.path.indexOf('.') + 1);
}

export function defaults(): Params {
  const p: Params = { planet: {}, cloud: {}, light: {}, animation: {}, view: {}, explorer: {}, export: {} };
  for (const s of SCHEMA) p[groupOf(s)][keyOf(s)] = s.default;
  return p;
}

/** What a uniform receives for this value: numbers as they are, enums as their index. */
export function uniformValue(spec: ParamSpec, value: Value): number | boolean {
  if (spec.kind === 'enum') return spec.options.indexOf(value as string);
  return value as number | boolean;
}

export type Coerced = { ok: true; value: Value; warning?: string } | { ok: false; warning: string };

const MAX_INPUT_LENGTH = 64;
const TRUE_WORDS = new Set(['', 'true', '1', 'on', 'yes']);
const FALSE_WORDS = new Set(['false', '0', 'off', 'no']);

/**
 * Validate one raw value (a URL string, or anything a script passes) against its spec.
 * Numbers are clamped and snapped to the step; junk is refused with a reason.
 */
export function coerce(spec: ParamSpec, raw: unknown): Coerced {
  const bad = (why: string): Coerced => ({ ok: false, warning: `${spec.path}: ${why}; keeping the current value` });
  if (typeof raw === 'string' && raw.length > MAX_INPUT_LENGTH) return bad(`value is ${raw.length} characters long`);
  const shown = typeof raw === 'string' ? JSON.stringify(raw) : String(raw);

  switch (spec.kind) {
    case 'number': {
      let n: number;
      if (typeof raw === 'number') n = raw;
      else if (typeof raw === 'string' && /^\s*[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?\s*$/i.test(raw)) n = Number(raw);
      else return bad(`${shown} is not a number`);
      if (!Number.isFinite(n)) return bad(`${shown} is not a finite number`);
      const clamped = clamp(snap(clamp(n, spec), spec), spec);
      if (n < spec.min || n > spec.max) return { ok: true, value: clamped, warning: `${spec.path}: ${n} is outside [${spec.min}, ${spec.max}]; clamped to ${clamped}` };
      return { ok: true, value: clamped };
    }
    case 'bool': {
      if (typeof raw === 'boolean') return { ok: true, value: raw };
      const s = typeof raw === 'string' ? raw.trim().toLowerCase() : typeof raw === 'number' ? String(raw) : null;
      // A bare `?view.wireframe` arrives as '' and means on.
      if (s !== null && TRUE_WORDS.has(s)) return { ok: true, value: true };
      if (s !== null && FALSE_WORDS.has(s)) return { ok: true, value: false };
      return bad(`${shown} is not a boolean`);
    }
    case 'enum': {
      const s = typeof raw === 'string' ? raw.trim().toLowerCase() : '';
      const hit = spec.options.find((o) => o.toLowerCase() === s);
      return hit !== undefined ? { ok: true, value: hit } : bad(`${shown} is not one of ${spec.options.join(', ')}`);
    }
  }
}

const clamp = (n: number, spec: NumberSpec): number => Math.min(spec.max, Math.max(spec.min, n));

/** Snap to the step grid measured from min, without float dust (0.1 + 0.2). */
function snap(n: number, spec: NumberSpec): number {
  const steps = Math.round((n - spec.min) / spec.step);
  const decimals = Math.max(0, -Math.floor(Math.log10(spec.step)) + 1);
  return Number((spec.min + steps * spec.step).toFixed(decimals));
}
