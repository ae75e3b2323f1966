// Amplitude is the largest displacement, whatever the noise: a vertex moves to
// r = 1 + Amplitude × (h − centre) × scale, the centre and scale from the planet's own measure of
// its noise (twinHeights, 512 points, then heightFrame). Checked here against a far denser measure
// of each noise on the sphere, on the float64 twin; planet.spec.ts checks the GPU draws the rule.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { defaults, fbmOf, type Params } from '../../src/model/params';
import { fbm } from '../../src/noise/fbm';
import { fibonacciSphere, surfaceHeights } from '../../src/noise/stats';
import { permutationTable } from '../../src/noise/perlin';
import { twinHeights } from '../../src/gpu/palette-levels';
import { heightFrame, heightKind, type HeightRule } from '../../src/model/planet-heights';
import { AMPLITUDE_AS_IT_CAME, PRESETS } from '../../src/panel/presets';
import { compass } from '../../src/gpu/gpu-noise';

/** The planet's noise at the defaults with these controls. */
const planet = (values: Record<string, string | number>): Params['planet'] => ({ ...defaults().planet, ...values });

/** The rows of docs/planet-and-cloud.md's table of heights, in its order: the name, then the controls. */
const CASES: [string, Record<string, string | number>][] = [
  ['Perlin fBm (the default)', {}],
  ['Perlin, ridged', { fractal: 'ridged' }],
  ['Perlin, turbulence', { fractal: 'turbulence' }],
  ['Value noise (quintic)', { basis: 'value' }],
  ['Simplex', { basis: 'simplex' }],
  ['Worley f1', { basis: 'worley' }],
  ['Worley f2', { basis: 'worley', worleyReturn: 'f2' }],
  ['Worley f2, manhattan', { basis: 'worley', worleyReturn: 'f2', distance: 'manhattan' }],
  ['Worley f2 − f1', { basis: 'worley', worleyReturn: 'f2-f1' }],
  ['Gabor', { basis: 'gabor' }],
];

/** h at n points of a Fibonacci spiral on the unit sphere, sorted. */
function dense(values: Params['planet'], n: number): Float64Array {
  const s = { ...fbmOf(values), perm: permutationTable(values.seed as number) };
  const p = fibonacciSphere(n);
  return Float64Array.from({ length: n }, (_, k) => fbm(p[3 * k]!, p[3 * k + 1]!, p[3 * k + 2]!, s)).sort();
}

/** The displacement r − 1 the planet gives a height h, as planet.vert computes it. */
function displacement(values: Params['planet'], rule: HeightRule = 'normalised'): (h: number) => number {
  const { centre, scale } = heightFrame(
    twinHeights(fbmOf(values)),
    heightKind(values as { basis?: string; fractal?: string }),
    rule,
  );
  return (h) => (values.amplitude as number) * (h - centre) * scale;
}

const points = (controls: Record<string, string | number>) => (controls.basis === 'gabor' ? 3000 : 20000);

describe('Amplitude is the largest displacement, whatever the noise', () => {
  for (const [name, controls] of CASES) {
    it(`${name}: its highest peak or deepest pit lies Amplitude from the sphere, within 10%`, () => {
      const values = planet(controls);
      const amplitude = values.amplitude as number;
      const h = dense(values, points(controls));
      const d = displacement(values);
      const lowest = d(h[0]!),
        highest = d(h[h.length - 1]!);
      expect(Math.max(highest, -lowest) / amplitude, 'the largest displacement over Amplitude').toBeGreaterThan(0.9);
      expect(Math.max(highest, -lowest) / amplitude).toBeLessThan(1.1);
      const kind = heightKind(values as { basis?: string; fractal?: string });
      if (kind === 'one-signed') {
        // Ridged and turbulence never dip below the sphere; their crests reach Amplitude.
        expect(lowest).toBeGreaterThanOrEqual(0);
        expect(highest / amplitude).toBeGreaterThan(0.9);
      } else if (kind === 'centred') {
        // Worley's distances sit on the sphere by their median: half the surface above it.
        expect(Math.abs(d(h[h.length >> 1]!)) / amplitude).toBeLessThan(0.02);
        expect(lowest).toBeLessThan(-0.3 * amplitude);
        expect(highest).toBeGreaterThan(0.3 * amplitude);
      } else {
        // Zero-mean noise keeps its zero on the sphere: both sides reach out.
        expect(d(0)).toBe(0);
        expect(lowest).toBeLessThan(-0.6 * amplitude);
        expect(highest).toBeGreaterThan(0.6 * amplitude);
      }
    });
  }

  it('keeps the default picture: Perlin fBm at the default Amplitude lies where 0.24 × h put it, within a pixel at 1280×720', () => {
    const values = planet({});
    const d = displacement(values);
    const h = dense(values, 20000);
    // The planet is about 220 px in radius on the default 1280×720 page (planet.spec.ts measures it).
    let worst = 0;
    for (const x of h) worst = Math.max(worst, Math.abs(d(x) - 0.24 * x));
    expect(worst * 220).toBeLessThan(1);
  });

  it("as it comes, a vertex moves by Amplitude × h: each basis's own range shows", () => {
    for (const [, controls] of CASES) {
      const values = planet({ ...controls, amplitude: 0.24 });
      const d = displacement(values, 'as it comes');
      expect(d(0.7)).toBeCloseTo(0.24 * 0.7, 12);
      expect(d(-0.3)).toBeCloseTo(-0.24 * 0.3, 12);
    }
  });

  it('a flat noise makes the unit sphere, not a division by zero, whatever its kind', () => {
    const flat = (c: number) => ({ levels: new Array(17).fill(c), lowest: c, highest: c });
    for (const kind of ['signed', 'one-signed', 'centred'] as const)
      expect(heightFrame(flat(0), kind)).toEqual({ centre: 0, scale: 0 });
    // Centred, a constant is centred on itself: no vertex moves.
    expect(heightFrame(flat(0.7), 'centred')).toEqual({ centre: 0.7, scale: 0 });
  });

  it('sorts each noise by how its heights sit: zero-mean bases and your own GLSL signed, ridged and turbulence one-signed, Worley centred', () => {
    const kinds = ['perlin', 'value', 'simplex', 'gabor', 'worley', 'custom'].map((basis) =>
      heightKind({ basis, fractal: 'fbm' }),
    );
    // Your own GLSL keeps its zero on the sphere: written out as a built-in, it draws that planet.
    expect(kinds).toEqual(['signed', 'signed', 'signed', 'signed', 'centred', 'signed']);
    for (const basis of ['perlin', 'worley', 'custom'])
      for (const fractal of ['ridged', 'turbulence'])
        expect(heightKind({ basis, fractal }), `${basis} ${fractal}`).toBe('one-signed');
    // Distances all above zero: half their surface above the sphere, the farther side at Amplitude.
    const levels = Array.from({ length: 17 }, (_, i) => 0.2 + 0.6 * (i / 16) ** 2);
    const { centre, scale } = heightFrame({ levels, lowest: 0.2, highest: 0.8 }, 'centred');
    expect(centre).toBeCloseTo(levels[8]!, 12);
    expect(Math.max((0.8 - centre) * scale, (centre - 0.2) * scale)).toBeCloseTo(1, 12);
  });

  it('each preset draws its planet as it did before Amplitude was normalised: Amplitude × scale is its Amplitude of then, within 0.5%', () => {
    for (const preset of PRESETS) {
      const controls = Object.fromEntries(
        Object.entries(preset.values)
          .filter(([k]) => k.startsWith('planet.'))
          .map(([k, v]) => [k.slice(7), v as string | number]),
      );
      const values = planet(controls);
      const then = preset.amplitudeAsItCame ?? AMPLITUDE_AS_IT_CAME;
      const { centre, scale } = heightFrame(
        twinHeights(fbmOf(values)),
        heightKind(values as { basis?: string; fractal?: string }),
      );
      // The presets' noises keep zero on the sphere (Perlin fBm, ridged, turbulence): the rule is a scale.
      expect(centre, preset.name).toBe(0);
      const drawn = (values.amplitude as number) * scale;
      if (then === 0) expect(drawn, preset.name).toBe(0);
      else expect(Math.abs(drawn / then - 1), preset.name).toBeLessThan(0.005);
    }
  });
});

describe("docs/planet-and-cloud.md's table of heights", () => {
  const readme = readFileSync('docs/planet-and-cloud.md', 'utf8');
  const table = readme.slice(readme.indexOf('<!-- amplitude-ranges -->'), readme.indexOf('<!-- /amplitude-ranges -->'));
  for (const [name, controls] of CASES) {
    it(`${name}: h's range on the sphere, and r's at the default Amplitude, are the measured ones`, () => {
      const values = planet(controls);
      const h = dense(values, points(controls));
      const d = displacement(values);
      const lo = h[0]!,
        hi = h[h.length - 1]!;
      const kind = heightKind(values as { basis?: string; fractal?: string });
      const row = [name, kind, lo, hi, 1 + 0.24 * lo, 1 + 0.24 * hi, 1 + d(lo), 1 + d(hi)];
      if (process.env.AMPLITUDE_TABLE)
        console.log(`| ${row.map((v) => (typeof v === 'number' ? v.toFixed(2).replace('-', '−') : v)).join(' | ')} |`);
      const line = table.split('\n').find((l) => l.startsWith(`| ${name} |`));
      expect(line, `a row for ${name}`).toBeDefined();
      const cells = line!
        .split('|')
        .slice(1, -1)
        .map((c) => c.trim());
      expect(cells[1]).toBe(kind);
      cells
        .slice(2)
        .forEach((c, i) =>
          expect(
            Math.abs(Number(c.replace('−', '-')) - (row[i + 2] as number)),
            `${name}, column ${i + 3}`,
          ).toBeLessThanOrEqual(0.006),
        );
    });
  }
});

describe('the reach of a noise with no twin (your own GLSL, sampled on the GPU)', () => {
  // The GPU's values stand in as a function of points, with no gradient: the compass search.
  for (const [name, controls] of [
    ['Simplex', { basis: 'simplex' }],
    ['Worley f2', { basis: 'worley', worleyReturn: 'f2' }],
  ] as const) {
    it(`${name} through a function of points: its climbed extremes lie within 2% of a measure 200 times denser`, () => {
      const values = planet(controls);
      const s = { ...fbmOf(values), perm: permutationTable(values.seed as number) };
      let calls = 0;
      const at = (p: Float64Array) => (
        calls++, Float64Array.from({ length: p.length / 3 }, (_, k) => fbm(p[3 * k]!, p[3 * k + 1]!, p[3 * k + 2]!, s))
      );
      const measured = surfaceHeights(at, 512, { search: compass(at) });
      // Simplex's extremes, climbed one round instead of ten, lie 5% short of this measure's.
      const h = dense(values, 100_000);
      const spread = h[h.length - 1]! - h[0]!;
      expect(Math.abs(measured.highest - h[h.length - 1]!) / spread, 'highest').toBeLessThan(0.02);
      expect(Math.abs(measured.lowest - h[0]!) / spread, 'lowest').toBeLessThan(0.02);
      // One call for the points and one a round: the GPU is asked a few times, not once a point.
      expect(calls).toBeLessThanOrEqual(11);
    });
  }
});
