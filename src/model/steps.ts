import type { Value } from './params';

/**
 * The lecture, step by step, in the noise view: each step sets the planet's noise controls (from
 * their defaults) and the view, and says what changed and why it matters. `?step=NAME` opens one.
 */
export interface Step {
  readonly name: string;
  readonly values: Readonly<Record<string, Value>>;
  readonly text: string;
  /** Open the spectrum panel: the step is about the spectrum. */
  readonly spectrum?: boolean;
}

const ONE_OCTAVE = { 'planet.octaves': 1, 'explorer.lattice': true, 'explorer.width': 6 };

/** fBm with `octaves` octaves, about its spectrum. */
function fbmStep(octaves: number, text: string): Step {
  return {
    name: `fBm, ${octaves} octaves`,
    values: { 'planet.octaves': octaves, 'explorer.width': 6 },
    text,
    spectrum: true,
  };
}

/** One octave of value noise with the lattice drawn, by its interpolation. */
function valueStep(interpolation: string, text: string): Step {
  return {
    name: `Value noise, ${interpolation}`,
    values: { ...ONE_OCTAVE, 'planet.basis': 'value', 'planet.interpolation': interpolation },
    text,
  };
}

export const STEPS: readonly Step[] = [
  {
    name: 'White noise',
    values: { 'explorer.layer': 'hash', 'planet.frequency': 8, 'explorer.width': 12 },
    text: 'The integer hash gives each lattice cell one random value, unrelated to its neighbours: white noise. Its spectrum is flat, every frequency as strong as any other, so it has no features at any scale. Everything that follows smooths this.',
    spectrum: true,
  },
  valueStep(
    'linear',
    'Value noise keeps the hash on the lattice points and interpolates in between. Linear interpolation is continuous, but its slope jumps at every cell line (orange): the creases draw the grid.',
  ),
  valueStep(
    'cosine',
    'A cosine weight has zero slope at each lattice point, so the creases go. But the slope is zero there in every direction: the noise flattens at the lattice points, and the grid still shows as plateaus.',
  ),
  valueStep(
    'cubic',
    'The cubic reads four lattice values along each axis, so the slope at a lattice point follows its neighbours instead of vanishing. It is smoother, at 64 hashes a point instead of 8, and it overshoots the lattice values.',
  ),
  valueStep(
    'quintic',
    'The quintic fade 6t⁵ − 15t⁴ + 10t³ has zero first and second derivatives at the cell lines: no creases, and no kinks in shading or normals. Value noise still looks blocky, because every extreme sits on a lattice point.',
  ),
  {
    name: 'Perlin noise',
    values: { ...ONE_OCTAVE, 'planet.basis': 'perlin' },
    text: 'Gradient noise hashes a direction, not a value, at each lattice point, and is zero there. Its hills and valleys fall between the lattice points, so the grid is much harder to see. This is Perlin\u2019s Improved Noise (2002), with his permutation table.',
  },
  fbmStep(
    2,
    'Fractal Brownian motion adds octaves: copies of the noise at twice the frequency (the lacunarity) and half the amplitude (the persistence). The second octave adds detail inside each first-octave feature.',
  ),
  fbmStep(
    3,
    'A third octave, at four times the first frequency and a quarter of its amplitude. Each octave fills the next band of the spectrum: watch the shaded band grow to the right.',
  ),
  fbmStep(
    4,
    'Four octaves. With each band filled the spectrum turns into a straight line on log–log axes: a power law, so the noise looks the same at every zoom within the band.',
  ),
  fbmStep(
    5,
    'Five octaves. The finest now has 1/16 of the first one’s amplitude: it changes the texture more than the shapes, and zooming in shows it.',
  ),
  fbmStep(
    6,
    'Six octaves, the planet’s default: detail down to a few pixels. The fitted slope follows the theory, −(2H + 2) with H = −log(persistence) / log(lacunarity): 1/f⁴ in power at persistence ½ and lacunarity 2, as the lecture derives.',
  ),
  {
    name: 'Persistence',
    values: { 'planet.persistence': 0.75, 'explorer.width': 6 },
    text: 'Persistence ¾ keeps more of each finer octave: rougher noise, and a shallower spectrum (H smaller). Lower it toward ¼ and the fine octaves fade, and the spectrum steepens.',
    spectrum: true,
  },
  {
    name: 'Lacunarity',
    values: { 'planet.octaves': 6, 'planet.lacunarity': 3, 'explorer.width': 6 },
    text: 'Lacunarity 3 spaces the octaves further apart in frequency, so the same number of octaves reaches finer detail. Too far apart, and the gaps between their bands show as distinct scales instead of one continuous roughness.',
    spectrum: true,
  },
  {
    name: 'Ridged',
    values: { 'planet.octaves': 6, 'planet.fractal': 'ridged', 'explorer.width': 6 },
    text: 'Ridged noise sums (1 − |n|)² per octave: where the noise crosses zero it makes a sharp crest. Mountain ranges come from this.',
  },
  {
    name: 'Turbulence',
    values: { 'planet.octaves': 6, 'planet.fractal': 'turbulence', 'explorer.width': 6 },
    text: 'Turbulence sums |n|: the zero crossings become creases pointing down, billows between them. Perlin used it for fire and marble.',
  },
  {
    name: 'Domain warp',
    values: { 'planet.octaves': 6, 'planet.warp': 0.8, 'explorer.width': 6 },
    text: 'Domain warping evaluates the noise at a point moved by the noise itself, f(p + k f(p)): the lecture\u2019s perturbation. Features stretch and fold, like flowing rock or gas.',
  },
  {
    name: 'Simplex',
    values: { ...ONE_OCTAVE, 'planet.basis': 'simplex' },
    text: 'Simplex noise sums kernels over the 4 corners of a skewed tetrahedral lattice instead of 8 cube corners. It shows fewer axis-aligned artefacts and costs less in higher dimensions. Its lattice is skewed, so the cell lines here do not frame it.',
  },
  {
    name: 'Cellular',
    values: { ...ONE_OCTAVE, 'planet.basis': 'worley' },
    text: 'Worley (cellular) noise is the distance to the nearest of one jittered feature point per cell. It makes cells, stones and scales; f2 − f1 draws their borders; inverted, the billows that shape cumulus clouds.',
  },
  {
    name: 'Gabor',
    values: {
      ...ONE_OCTAVE,
      'planet.basis': 'gabor',
      'planet.gaborDirections': 'anisotropic',
      'planet.orientation': 30,
    },
    text: 'Gabor noise is sparse convolution: random impulses, each a Gaussian times a cosine. You set its spectrum: a band around F0 in the direction you choose, which the spectrum panel shows as a peak instead of a power law.',
    spectrum: true,
  },
];

/** The step whose name matches, ignoring case and surrounding space. */
export function findStep(name: string): Step | undefined {
  const key = name.trim().toLowerCase();
  return STEPS.find((s) => s.name.toLowerCase() === key);
}
