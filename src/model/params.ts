// The one parameter schema. GUI ranges, shader uniforms and URL parsing all read it:
// adding a control is one entry here.
import { PERIODIC_BASES, type Fbm } from '../noise/fbm';
import { CYCLE_CHOICES, QUALITIES } from './quality';
import { HEIGHT_RULES } from './planet-heights';
import { DEFAULT_CODE } from './default-code';
import { MAX_CODE_BYTES, codeBytes } from './codec';
import { CODE_PATHS } from '../noise/code-paths';

export type Group = 'planet' | 'cloud' | 'light' | 'animation' | 'view' | 'explorer' | 'export';

interface Base<K extends string, V> {
  /** Dotted path, also the URL key: `planet.octaves`. */
  readonly path: `${Group}.${K}`;
  /** Label shown in the GUI (unique inside its folder: lil-gui save/load needs it). */
  readonly name: string;
  /** One sentence on what the control does: the name's tooltip and `title`. */
  readonly help: string;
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
/** GLSL source: the custom basis's code (src/custom), edited in its own editor, not a panel row. */
export interface CodeSpec extends Base<string, string> {
  readonly kind: 'code';
}
export type ParamSpec = NumberSpec | BoolSpec | EnumSpec | CodeSpec;
export type Value = number | boolean | string;

/** An entry that keeps its path and uniform's name as literal types, so the uniforms are typed by the schema. */
type Named<S, P extends string, U extends string> = S & { readonly path: P; readonly uniform?: U };

const num = <P extends NumberSpec['path'], U extends string = never>(
  path: P,
  name: string,
  help: string,
  def: number,
  min: number,
  max: number,
  step: number,
  uniform?: U,
): Named<NumberSpec, P, U> => ({ kind: 'number', path, name, help, default: def, min, max, step, uniform });
const bool = <P extends BoolSpec['path'], U extends string = never>(
  path: P,
  name: string,
  help: string,
  def: boolean,
  uniform?: U,
): Named<BoolSpec, P, U> => ({
  kind: 'bool',
  path,
  name,
  help,
  default: def,
  uniform,
});
const choice = <P extends EnumSpec['path'], U extends string = never>(
  path: P,
  name: string,
  help: string,
  options: readonly string[],
  def: string,
  uniform?: U,
): Named<EnumSpec, P, U> => ({ kind: 'enum', path, name, help, options, default: def, uniform });
const variant = <P extends EnumSpec['path']>(
  path: P,
  name: string,
  help: string,
  options: readonly string[],
  def: string,
  define: string,
): Named<EnumSpec, P, never> => ({ kind: 'enum', path, name, help, options, default: def, define });

export const NOISE_SOURCES = ['procedural', 'baked'] as const;

export const PALETTES = ['terrain', 'cosine', 'gas giant', 'lunar'] as const;
/** The exported mesh's finest detail (src/exports/planet.ts): 655,362 vertices. */
export const MAX_MESH_DETAIL = 255;
/** The planet maps' shapes (src/exports/maps.ts). */
export const MAP_LAYOUTS = ['equirectangular', 'cube'] as const;
export const MESH_COLOURS = ['texture', 'vertex'] as const;
export const VIEW_MODES = ['scene', 'noise'] as const;
export const COLORMAPS = ['grey', 'viridis', 'palette'] as const;
export const LAYERS = ['noise', 'hash', 'difference'] as const;
/** What the noise view shows the noise on: a flat slice, or a sphere's surface unrolled. */
export const SURFACES = ['plane', 'sphere'] as const;
/** What the difference layer and the editor's readout set an object's basis beside (src/custom). */
export const COMPARES = ['perlin', 'value', 'simplex', 'worley'] as const;
export const STORAGES = ['procedural', 'baked'] as const;
/** The cloud's shape: a cumulus in its box beside the planet, or a layer of weather around it (src/cloud). */
export const CLOUD_SHAPES = ['box', 'layer'] as const;

/** The noise controls planet and cloud share, each with its own values. */
function noiseControls<G extends 'planet' | 'cloud'>(
  g: G,
  d: { octaves: number; persistence: number; frequency: number; lacunarity: number; seed: number },
) {
  return [
    variant(
      `${g}.basis`,
      'Basis',
      "The noise each octave is made of: Perlin's gradients, value noise, simplex, Worley's cells, Gabor's kernels, or your own GLSL (custom).",
      CODE_PATHS.basis.options,
      'perlin',
      CODE_PATHS.basis.define,
    ),
    {
      kind: 'code',
      path: `${g}.code`,
      name: 'Code',
      help: 'Your own noise, a GLSL function float userNoise(vec3 p): the custom basis.',
      default: DEFAULT_CODE,
    } satisfies CodeSpec,
    choice(
      `${g}.compare`,
      'Compare with',
      "The built-in function the difference layer and the code editor's readout set the basis beside: Perlin, value noise (with the Interpolation above), simplex, or Worley's distance (f1 unless the cells' controls say otherwise).",
      COMPARES,
      'perlin',
    ),
    variant(
      `${g}.interpolation`,
      'Interpolation',
      "How value noise blends the random values at a cell's corners: linear shows the lattice, the smoother curves hide it.",
      CODE_PATHS.interpolation.options,
      'quintic',
      CODE_PATHS.interpolation.define,
    ),
    // Worley only: f1 the nearest feature point's distance, f2 the second's, f2-f1 the borders.
    variant(
      `${g}.worleyReturn`,
      'Cells: f1 near, f2 next',
      "What Worley noise returns: the distance to the nearest feature point (f1), to the next nearest (f2), or their difference, which traces the cells' borders.",
      CODE_PATHS.worleyReturn.options,
      'f1',
      CODE_PATHS.worleyReturn.define,
    ),
    variant(
      `${g}.distance`,
      'Cells: distance',
      'How Worley noise measures distance: euclidean makes round cells, manhattan diamonds, chebyshev squares.',
      CODE_PATHS.distance.options,
      'euclidean',
      CODE_PATHS.distance.define,
    ),
    num(
      `${g}.jitter`,
      'Cells: jitter',
      "How far each cell's feature point strays from the cell's centre: 0 is a regular grid, 1 fully random.",
      1,
      0,
      1,
      0.01,
      'uJitter',
    ),
    // Gabor only: kernels in random directions or one, their cosine's frequency F0 (cycles per
    // lattice cell), the one direction, the Gaussian's bandwidth, and impulses per cell.
    variant(
      `${g}.gaborDirections`,
      'Gabor: directions',
      'Gabor kernels pointing every way (isotropic) or all along one orientation (anisotropic).',
      CODE_PATHS.gaborDirections.options,
      'isotropic',
      CODE_PATHS.gaborDirections.define,
    ),
    num(
      `${g}.gaborFrequency`,
      'Gabor: F0 (cycles a cell)',
      "The frequency of each Gabor kernel's cosine, in cycles per lattice cell.",
      2,
      0.25,
      8,
      0.01,
      'uGaborFrequency',
    ),
    num(
      `${g}.orientation`,
      'Gabor: orientation (°)',
      'The one direction of the anisotropic Gabor kernels, in degrees.',
      0,
      0,
      180,
      1,
    ),
    num(
      `${g}.bandwidth`,
      'Gabor: bandwidth',
      "The width of each Gabor kernel's Gaussian: larger makes shorter kernels with a broader spectrum.",
      2,
      1.5,
      4,
      0.01,
      'uGaborBandwidth',
    ),
    num(
      `${g}.impulses`,
      'Gabor: impulses a cell',
      'How many Gabor kernels each lattice cell scatters: more is smoother and slower.',
      8,
      1,
      32,
      1,
    ),
    variant(
      `${g}.fractal`,
      'Fractal',
      'How the octaves combine: fBm adds them, ridged folds each into sharp crests, turbulence adds their absolute values.',
      CODE_PATHS.fractal.options,
      'fbm',
      CODE_PATHS.fractal.define,
    ),
    num(
      `${g}.octaves`,
      'Octaves',
      'How many layers of noise are added, each finer than the one before.',
      d.octaves,
      1,
      10,
      1,
      'uOctaves',
    ),
    num(
      `${g}.persistence`,
      'Persistence',
      "Each octave's amplitude against the one before: low is smooth, high is rough.",
      d.persistence,
      0,
      1,
      0.01,
      'uPersistence',
    ),
    num(
      `${g}.frequency`,
      'Frequency',
      "The first octave's frequency, in lattice cells per unit: higher makes smaller features.",
      d.frequency,
      0.1,
      8,
      0.01,
      'uFrequency',
    ),
    num(
      `${g}.lacunarity`,
      'Lacunarity',
      "Each octave's frequency against the one before.",
      d.lacunarity,
      1,
      4,
      0.01,
      'uLacunarity',
    ),
    num(
      `${g}.warp`,
      'Warp',
      'Domain warp: how far the noise moves its own input before it is read, which swirls it (0 off).',
      0,
      0,
      2,
      0.01,
      'uWarp',
    ),
    num(
      `${g}.seed`,
      'Seed',
      'Another random table for the lattice: the same settings, another noise.',
      d.seed,
      0,
      9999,
      1,
      'uSeed',
    ),
    // Tileable noise: repeats every period / frequency along each axis (src/noise/fbm.ts).
    num(
      `${g}.period`,
      'Period (cells, 0 off)',
      'Lattice cells after which the noise repeats (0 off); the octaves then tile every Period / Frequency units.',
      0,
      0,
      256,
      1,
    ),
  ];
}

const ENTRIES = [
  bool('planet.enabled', 'Show planet', 'Draws the planet; off, the cloud and the sky remain.', true),
  num(
    'planet.detail',
    'Detail',
    'How finely the icosphere is divided: more triangles show finer terrain and cost more.',
    40,
    1,
    160,
    1,
  ),
  ...noiseControls('planet', { octaves: 6, persistence: 0.5, frequency: 1.4, lacunarity: 2, seed: 0 }),
  // The largest displacement, whatever the noise (src/model/planet-heights.ts): 0.123 keeps Perlin's fBm at 0.24 × h, the scale its old links drew.
  num(
    'planet.amplitude',
    'Amplitude',
    'How far the highest peak or deepest pit lies from the sphere, in planet radii, whatever the noise.',
    0.123,
    0,
    0.5,
    0.001,
    'uAmplitude',
  ),
  choice(
    'planet.heights',
    'Heights',
    "Normalised: Amplitude is the largest displacement, whatever the noise; as it comes: r = 1 + Amplitude × h, so each basis's range shows (as older links drew it).",
    HEIGHT_RULES,
    'normalised',
  ),
  num(
    'planet.seaLevel',
    'Sea level',
    'The share of the surface under the sea, for any noise: -1 none, 0 half, 1 all.',
    0,
    -1,
    1,
    0.01,
    'uSeaLevel',
  ),
  choice(
    'planet.palette',
    'Palette',
    "How heights are coloured: terrain with a sea, a cosine palette, a banded gas giant or lunar greys, each spread over the noise's own range.",
    PALETTES,
    'terrain',
    'uPalette',
  ),

  bool(
    'cloud.enabled',
    'Show cloud',
    'Draws the cloud, beside the planet or around it; off, the planet and the sky remain.',
    true,
  ),
  // The shape picks the march's code path itself (src/cloud/index.ts), on the march and the shadow only.
  choice(
    'cloud.shape',
    'Shape',
    'A cumulus in a box beside the planet, or a layer of weather wrapped around it, turning with it.',
    CLOUD_SHAPES,
    'box',
  ),
  // A deck a few percent of the radius thick, low enough for the peaks to stand out of it (src/cloud/index.ts).
  num(
    'cloud.layerBase',
    'Layer base (radii)',
    "The layer's lower edge, in planet radii from the centre: mountains higher than it cut through the deck.",
    1.015,
    1,
    1.5,
    0.005,
  ),
  num(
    'cloud.layerTop',
    'Layer top (radii)',
    "The layer's upper edge, in planet radii from the centre.",
    1.055,
    1.01,
    1.6,
    0.005,
  ),
  // The layer's coverage by latitude (src/model/climate.ts): the ITCZ, the dry subtropics, the storm tracks.
  num(
    'cloud.bands',
    'Climate bands',
    "How much the layer's coverage follows an Earth-like climate by latitude: 0 the same everywhere, 1 a cloudy equator, clear subtropics, stormy mid-latitudes and thinner poles.",
    0,
    0,
    1,
    0.01,
    'uBands',
  ),
  choice(
    'cloud.quality',
    'Quality',
    'How finely the cloud is marched: Auto steps down to keep frames smooth; Reference is the full march the others are measured against.',
    QUALITIES,
    'auto',
  ),
  // While time runs, march a part of the pixels a frame and reproject the rest (src/cloud/temporal.ts).
  bool(
    'cloud.temporal',
    'Temporal reuse',
    "While anything moves, march a part of the cloud's pixels each frame and reuse the rest from earlier frames.",
    true,
  ),
  choice(
    'cloud.cycle',
    'Reuse cycle',
    'Under temporal reuse, how many frames it takes to march every pixel once: 16 (one pixel in 16 a frame, the cheapest), 4, or 1 (every pixel every frame); Auto picks it with the quality level from the frame time.',
    CYCLE_CHOICES,
    'auto',
  ),
  // The basis computed at every sample, or baked once into a tileable 3D texture (src/cloud/bake.ts).
  choice(
    'cloud.noiseSource',
    'Noise source',
    'Compute the noise at every step of the march, or bake it once into a 3D texture and read that back, which is faster.',
    NOISE_SOURCES,
    'baked',
  ),
  ...noiseControls('cloud', { octaves: 5, persistence: 0.5, frequency: 1.2, lacunarity: 2.1, seed: 0 }),
  num(
    'cloud.density',
    'Density',
    'How much light each unit of cloud absorbs and scatters: higher is thicker, darker cloud.',
    40,
    0,
    100,
    0.1,
    'uDensity',
  ),
  // The cumulus model (src/shaders/cloud/density.glsl): how much of the noise becomes cloud, the
  // vertical profile, and the detail that erodes its edges.
  num(
    'cloud.coverage',
    'Coverage',
    'How much of the noise becomes cloud: 0 none, 1 nearly all of its box or layer.',
    0.6,
    0,
    1,
    0.01,
    'uCoverage',
  ),
  num(
    'cloud.profile',
    'Profile (stratus–cumulus)',
    "The cloud's vertical shape: 0 a flat stratus sheet, 1 a tall cumulus with a flat base and billowing top.",
    0.75,
    0,
    1,
    0.01,
    'uProfile',
  ),
  num(
    'cloud.erosion',
    'Erosion',
    "How strongly a finer, inverted Worley noise eats the cloud's edges into wisps (0 off).",
    0.4,
    0,
    1,
    0.01,
    'uErosion',
  ),
  num(
    'cloud.erosionFrequency',
    'Erosion frequency',
    "The eroding noise's frequency: higher makes finer wisps.",
    6,
    1,
    16,
    0.1,
    'uErosionFrequency',
  ),
  num(
    'cloud.anisotropy',
    'Forward scatter',
    'How much of the light scatters forward: with the sun behind the cloud, its thin rim glows.',
    0.5,
    -0.9,
    0.9,
    0.01,
    'uAnisotropy',
  ),
  num('cloud.sunlight', 'Sunlight', "The sun's strength on the cloud.", 1, 0, 2, 0.01, 'uSunlight'),
  num(
    'cloud.multiScatter',
    'Scattering octaves',
    "How many orders of multiple scattering light the cloud's inside.",
    4,
    1,
    8,
    1,
    'uMultiScatter',
  ),
  num(
    'cloud.powder',
    'Powder',
    "Darkens the cloud's thin, sunward parts, where light has scattered too little to brighten them.",
    0.5,
    0,
    1,
    0.01,
    'uPowder',
  ),

  // Where the sun is (src/model/light.ts): the planet's shading, the cloud's light and the sky follow.
  num('light.azimuth', 'Azimuth', "The sun's direction around the vertical, in degrees.", 8.5, 0, 360, 0.1),
  num(
    'light.elevation',
    'Elevation',
    "The sun's height above the horizon, in degrees; below 0 it sets.",
    19.1,
    -90,
    90,
    0.1,
  ),

  num('animation.speed', 'Speed', "How fast scene time runs: the cloud's drift and the planet's spin.", 1, 0, 5, 0.01),
  // Time that loops: what moves comes back to where it was every `loop` seconds of scene time.
  num(
    'animation.loop',
    'Loop (s, 0 off)',
    'Seconds after which everything that moves is back where it started, for looping captures (0 off).',
    0,
    0,
    120,
    0.5,
  ),
  bool('animation.paused', 'Pause', 'Holds scene time (shortcut: Space).', false),

  // The scene, or a 2D slice of one object's noise (src/noise-view/explorer.ts).
  choice('view.mode', 'Show', "The 3D scene, or a flat slice through one object's noise.", VIEW_MODES, 'scene'),
  bool('view.wireframe', 'Wireframe', "Shows the triangles of the planet's icosphere.", false),
  bool('view.autoRotate', 'Auto-rotate', 'Turns the planet about its axis as time runs.', true),
  bool('view.stats', 'Frame time', "Shows the frame time and the cloud's quality level in use.", false),

  // The noise view: which object's noise, where the slice is, and how it is drawn.
  choice(
    'explorer.source',
    'Noise of',
    "Whose noise the slice shows: the planet's or the cloud's, each with its own settings.",
    ['planet', 'cloud'],
    'planet',
  ),
  // The lattice hash alone (one random value a cell, the lecture's white noise), or the noise.
  choice(
    'explorer.layer',
    'Layer',
    "The noise; the lattice's hash alone, one random value per cell, the lecture's white noise; or the difference between the basis and the function it is compared with, black where they agree.",
    LAYERS,
    'noise',
    'uLayer',
  ),
  // Solid texturing: the noise on a sphere about the centre, unrolled (src/noise-view/explorer.ts).
  choice(
    'explorer.surface',
    'Surface',
    "A flat slice through the 3D noise, or the noise on a sphere's surface unrolled, longitude across and latitude up, in units of arc: the planet's at its radius, the cloud layer's at the middle of its shell, with no seam and no pinched poles.",
    SURFACES,
    'plane',
    'uSurface',
  ),
  num(
    'explorer.x',
    'Centre x',
    "Where the slice's centre lies along x, in noise units (drag the view to pan).",
    0,
    -1000,
    1000,
    0.001,
    'uViewX',
  ),
  num(
    'explorer.y',
    'Centre y',
    "Where the slice's centre lies along y, in noise units (drag the view to pan).",
    0,
    -1000,
    1000,
    0.001,
    'uViewY',
  ),
  num(
    'explorer.z',
    'Slice z',
    'The depth of the slice through the 3D noise, in noise units.',
    0,
    -1000,
    1000,
    0.001,
    'uSliceZ',
  ),
  num(
    'explorer.width',
    'Width (units)',
    'How many noise units the view spans from left to right (the wheel zooms).',
    4,
    0.05,
    400,
    0.01,
    'uViewWidth',
  ),
  bool('explorer.lattice', 'Lattice lines', "Draws the lattice's cell lines over the slice.", false, 'uLattice'),
  choice(
    'explorer.colormap',
    'Colours',
    "Colours the values in grey, viridis or the planet's palette.",
    COLORMAPS,
    'grey',
    'uColormap',
  ),
  // The lecture's explicit noise: the slice stored over one period in a texture, read back filtered.
  choice(
    'explorer.storage',
    'Storage',
    "Compute the noise for each pixel, or store one period of it in a texture and read that back filtered: the lecture's explicit noise.",
    STORAGES,
    'procedural',
  ),
  num(
    'explorer.texels',
    'Texels a cell',
    "How many texels store each lattice cell when the slice is stored: fewer show the filter's error.",
    8,
    2,
    64,
    1,
  ),

  // Exports of the noise view's source (src/exports/image.ts, src/exports/glsl.ts) and of the planet.
  num('export.size', 'Size (px)', "The exported PNG's width and height, in pixels.", 1024, 64, 4096, 1),
  choice('export.bits', 'Bits', '8 or 16 bits per pixel in the exported PNG.', ['8', '16'], '16'),
  bool(
    'export.tile',
    'Tile (needs a Period)',
    'Export one period of the noise, so that the PNG tiles without a seam.',
    false,
  ),
  // The planet's mesh (src/exports/planet.ts): 255 gives 655,362 vertices.
  num(
    'export.detail',
    'Mesh detail',
    "The exported mesh's division, as Detail, up to 255 (655,362 vertices).",
    160,
    1,
    MAX_MESH_DETAIL,
    1,
  ),
  choice(
    'export.colour',
    'Mesh colour',
    "The .glb's colour: a texture as fine as the mesh, or per vertex.",
    MESH_COLOURS,
    'texture',
  ),
  choice(
    'export.layout',
    'Map layout',
    "The maps' shape: equirectangular (longitude across, latitude up) or a cube's six faces.",
    MAP_LAYOUTS,
    'equirectangular',
  ),
];

/** Every control, in the panel's order. */
export const SCHEMA: readonly ParamSpec[] = ENTRIES;

type GroupOfPath<P> = P extends `${infer G}.${string}` ? G : never;
type UniformOf<S, G extends Group> = S extends { readonly path: infer P; readonly uniform?: infer U }
  ? G extends GroupOfPath<P>
    ? [U] extends [string]
      ? U
      : never
    : never
  : never;
/** The uniforms the schema feeds in a group, by name: what `ParamStore.uniforms(group)` holds. */
export type UniformName<G extends Group> = UniformOf<(typeof ENTRIES)[number], G>;

/** The Gabor controls, by key (planet and cloud each have them). */
export const GABOR_CONTROLS: readonly string[] = [
  'gaborDirections',
  'gaborFrequency',
  'orientation',
  'bandwidth',
  'impulses',
];

/** The planet parameters its height field depends on (the bake and the analysis both follow these). */
export const NOISE_INPUTS: readonly string[] = [
  'octaves',
  'persistence',
  'frequency',
  'lacunarity',
  'warp',
  'seed',
  'period',
  'basis',
  'interpolation',
  'fractal',
  'worleyReturn',
  'distance',
  'jitter',
  ...GABOR_CONTROLS,
  'code',
];
export const PLANET_HEIGHT_INPUTS: readonly string[] = NOISE_INPUTS.map((k) => `planet.${k}`);
/** Every noise input of both objects, by path: what an analysis of either's noise follows. */
export const NOISE_PATHS: readonly string[] = (['planet', 'cloud'] as const).flatMap((g) =>
  NOISE_INPUTS.map((k) => `${g}.${k}`),
);

/** The period an object's noise repeats with: its Period where its basis can tile (simplex cannot), else 0. */
export function tilePeriod(values: Params['planet']): number {
  return PERIODIC_BASES.includes(values.basis as string) ? (values.period as number) : 0;
}

/** The noise controls whose twin setting has the same name and value. */
const SAME_KEYS = [
  'octaves',
  'persistence',
  'lacunarity',
  'frequency',
  'basis',
  'interpolation',
  'fractal',
  'warp',
  'seed',
  'worleyReturn',
  'distance',
  'jitter',
  'gaborFrequency',
  'bandwidth',
  'impulses',
] as const;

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
  if (spec.kind === 'code') {
    if (typeof raw !== 'string') return bad(`${String(raw).slice(0, 32)} is not GLSL text`);
    const bytes = codeBytes(raw);
    return bytes > MAX_CODE_BYTES
      ? bad(`the code is ${bytes} bytes, over the ${MAX_CODE_BYTES / 1024} KB limit`)
      : { ok: true, value: raw };
  }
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
      if (n < spec.min || n > spec.max)
        return {
          ok: true,
          value: clamped,
          warning: `${spec.path}: ${n} is outside [${spec.min}, ${spec.max}]; clamped to ${clamped}`,
        };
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
