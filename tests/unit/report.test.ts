// The report card's measures (src/analysis/measures.ts) on the float64 twins, each verdict on
// its known case with the opposite case beside it. The twins' points and values are rounded to
// float32, as the GPU's are.
import { describe, expect, it } from 'vitest';
import { fbm, type Fbm } from '../../src/noise/fbm';
import { integerHashBits } from '../../src/noise/hash';
import { fade, lerp, permutationTable } from '../../src/noise/perlin';
import { BASIS_PARTS, NOISE_PARTS, SLICE, basisSettings, band, continuity, isotropy, lattice, measure, plan, range, tiling, twinValues, type Part, type Settings } from '../../src/analysis/measures';
import { powerSpectrum2D } from '../../src/analysis/spectrum';
import { markdown, rows } from '../../src/analysis/report';
import { findStep } from '../../src/steps';

type F = (x: number, y: number, z: number) => number;
const one: Fbm = { octaves: 1, persistence: 0.5, lacunarity: 2, frequency: 1 };
const six: Settings = { octaves: 6, persistence: 0.5, lacunarity: 2, frequency: 1, basis: 'perlin' };
const twin = (s: Partial<Fbm>): F => {
  const spec = { ...one, ...s, perm: permutationTable(s.seed ?? 0) };
  return (x, y, z) => fbm(x, y, z, spec);
};
const f32 = Math.fround;
/** f at float32 points, its value rounded to float32: what the sampler returns. */
const at = (points: Float64Array, f: F): Float64Array => Float64Array.from({ length: points.length / 3 }, (_, i) => f32(f(f32(points[3 * i]!), f32(points[3 * i + 1]!), f32(points[3 * i + 2]!))));

/** Improved Noise as the e2e fixture writes it (tests/e2e/fixtures/improved-noise.glsl), with
 * its fade and its gradients swappable: the two custom bases the issue names. */
function improvedLike(fadeCurve: (t: number) => number, gradient: (h: number, x: number, y: number, z: number) => number): F {
  const p = permutationTable(0);
  return (x, y, z) => {
    const X = Math.floor(x) & 255, Y = Math.floor(y) & 255, Z = Math.floor(z) & 255;
    x -= Math.floor(x); y -= Math.floor(y); z -= Math.floor(z);
    const u = fadeCurve(x), v = fadeCurve(y), w = fadeCurve(z);
    const A = p[X]! + Y, AA = p[A]! + Z, AB = p[A + 1]! + Z, B = p[X + 1]! + Y, BA = p[B]! + Z, BB = p[B + 1]! + Z;
    return lerp(w,
      lerp(v, lerp(u, gradient(p[AA]!, x, y, z), gradient(p[BA]!, x - 1, y, z)), lerp(u, gradient(p[AB]!, x, y - 1, z), gradient(p[BB]!, x - 1, y - 1, z))),
      lerp(v, lerp(u, gradient(p[AA + 1]!, x, y, z - 1), gradient(p[BA + 1]!, x - 1, y, z - 1)), lerp(u, gradient(p[AB + 1]!, x, y - 1, z - 1), gradient(p[BB + 1]!, x - 1, y - 1, z - 1))));
  };
}
const smoothstep = (t: number): number => t * t * (3 - 2 * t);
/** Perlin's 12 edge gradients, by his low four bits. */
const twelve = (h: number, x: number, y: number, z: number): number => {
  h &= 15;
  const u = h < 8 ? x : y, v = h < 4 ? y : h === 12 || h === 14 ? x : z;
  return ((h & 1) === 0 ? u : -u) + ((h & 2) === 0 ? v : -v);
};
/** Every gradient (±1, ±1, 0). */
const flat = (h: number, x: number, y: number): number => ((h & 1) === 0 ? x : -x) + ((h & 2) === 0 ? y : -y);
/** The white-noise template's hash of the position's float32 bits (src/custom/templates.ts). */
const bits = new DataView(new ArrayBuffer(4));
const u32 = (v: number): number => (bits.setFloat32(0, v), bits.getUint32(0));
const white: F = (x, y, z) => 1 - integerHashBits(u32(x) ^ integerHashBits(u32(y) ^ integerHashBits(u32(z)))) / 1073741824;

const P = plan(six, false);
const spectra = (f: F, p = P): Float64Array[] => [0, 1, 2].map((k) => powerSpectrum2D(at(p.slices.subarray(3 * k * SLICE * SLICE, 3 * (k + 1) * SLICE * SLICE), f), SLICE));

describe('continuity at the cell walls', () => {
  const order = (f: F): string => continuity(at(P.lines, f)).verdict;

  it('finds linear value noise C0 and cosine and cubic C1: a jump in f′, then only in f″', () => {
    expect(order(twin({ basis: 'value', interpolation: 'linear' }))).toBe('C0');
    expect(order(twin({ basis: 'value', interpolation: 'cosine' }))).toBe('C1');
    expect(order(twin({ basis: 'value', interpolation: 'cubic' }))).toBe('C1');
  });

  it('finds quintic value noise and Improved Noise C2, and the 3t² − 2t³ fade only C1', () => {
    expect(order(twin({ basis: 'value', interpolation: 'quintic' }))).toBe('C2');
    expect(order(twin({ basis: 'perlin' }))).toBe('C2');
    const c1 = continuity(at(P.lines, improvedLike(smoothstep, twelve)));
    const c2 = continuity(at(P.lines, improvedLike(fade, twelve)));
    expect(c1.verdict).toBe('C1');
    expect(c2.verdict).toBe('C2');
    // f″'s jump: O(1) at every step for the C1 fade, shrinking as h for the quintic.
    expect(c1.jump2).toBeGreaterThan(1);
    expect(c1.order2).toBeLessThan(0.2);
    expect(c2.order2).toBeGreaterThan(0.7);
    expect(c2.jump2).toBeLessThan(0.4);
  });

  it('finds Worley f1 C0 by its creases inside the cells, and simplex C2', () => {
    const worley = continuity(at(P.lines, twin({ basis: 'worley' })));
    expect(worley.verdict).toBe('C0');
    // The creases are not on the walls: the largest jump inside keeps its size as h shrinks.
    expect(worley.inside1[2]! / worley.inside1[0]!).toBeLessThan(1.5);
    expect(order(twin({ basis: 'simplex' }))).toBe('C2');
    // Creases a quarter cell from every wall, smooth at the walls: only the lines' insides see them.
    const creased = continuity(at(P.lines, (x) => Math.abs(Math.sin(2 * Math.PI * (x - 0.25)))));
    expect(creased.verdict).toBe('C0');
    expect(creased.order1).toBeGreaterThan(1.5);
  });

  it('finds white noise discontinuous', () => {
    expect(order(white)).toBe('C-1');
  });
});

describe('isotropy', () => {
  it('finds Improved Noise round, and gradients with no z axis-aligned: no power along z', () => {
    const perlin = isotropy(spectra(twin({ basis: 'perlin' })));
    expect(perlin.verdict).toBe('isotropic');
    for (const share of perlin.along) expect(Math.abs(share - 1 / 8)).toBeLessThan(0.05);
    const noZ = isotropy(spectra(improvedLike(fade, flat)));
    expect(noZ.verdict).toBe('axis-aligned');
    expect(noZ.along[2]).toBeLessThan(0.01);
    expect(noZ.detail).toMatch(/^z lacks power/);
  });

  it('finds value and simplex noise round too (32 cells a slice: a slice of 16 leaned by chance)', () => {
    expect(isotropy(spectra(twin({ basis: 'value', interpolation: 'quintic' }))).verdict).toBe('isotropic');
    expect(isotropy(spectra(twin({ basis: 'simplex' }))).verdict).toBe('isotropic');
  });

  it('finds anisotropic Gabor directional at its orientation, and isotropic Gabor round', () => {
    const gabor: Partial<Fbm> = { basis: 'gabor', impulses: 4, gaborFrequency: 2 };
    // Its slices span 16 cells, not 32: at F0 = 2, 4 samples a cycle.
    const p = plan({ ...six, ...gabor }, false);
    expect(p.slices[3 * (SLICE * SLICE - 1)]).toBeCloseTo(16 - 8 / SLICE, 9);
    const aniso = isotropy(spectra(twin({ ...gabor, isotropic: false, orientation: 0.5 }), p));
    expect(aniso.verdict).toBe('directional');
    expect(aniso.detail).toMatch(/in xy$/);
    expect(Math.abs(aniso.angle[0]! - (0.5 * 180) / Math.PI)).toBeLessThan(5);
    expect(isotropy(spectra(twin({ ...gabor, isotropic: true }), p)).verdict).toBe('isotropic');
  }, 30_000);
});

describe('band', () => {
  const slope = at(P.slope, twin({ ...six }));
  it('passes one octave of Improved Noise and fails white noise, by the power above twice the lattice frequency', () => {
    const perlin = band(at(P.band, twin({ basis: 'perlin' })), slope, six);
    expect(perlin.verdict).toBe('band-limited');
    expect(perlin.high).toBeLessThan(0.005);
    const w = band(at(P.band, white), slope, six);
    expect(w.verdict).toBe('broadband');
    // Flat: the share of the disc's area beyond half its radius, and the corners'.
    expect(w.high).toBeGreaterThan(0.7);
  });

  it('fits the noise\'s slope as the panel does: −4 for persistence ½, lacunarity 2', () => {
    const b = band(at(P.band, twin({ basis: 'perlin' })), slope, six);
    expect(b.theory).toBeCloseTo(-4, 12);
    expect(Math.abs(b.slope + 4)).toBeLessThan(0.3);
  });
});

describe('lattice artefacts', () => {
  const l = (f: F) => lattice(at(P.lattice, f), at(P.elsewhere, f));
  it('finds Improved Noise zero at every lattice point, value noise peaking there, simplex neither', () => {
    const perlin = l(twin({ basis: 'perlin' }));
    expect(perlin.atLattice).toBe(0);
    expect(perlin.verdict).toBe('zero at the lattice');
    const value = l(twin({ basis: 'value', interpolation: 'quintic' }));
    expect(value.verdict).toBe('peaks at the lattice');
    // Lattice values are uniform on ±1 (std 1/√3); in between they are averaged.
    expect(value.atLattice).toBeGreaterThan(0.55);
    expect(value.atLattice).toBeLessThan(0.6);
    expect(l(twin({ basis: 'simplex' })).verdict).toBe('no lattice signature');
  });
});

describe('range', () => {
  it('finds fBm inside ±1, and a noise scaled past it outside, with its share', () => {
    const points = P.range;
    const inside = range(at(points, twin({ ...six })), six);
    expect(inside.inside).toBe(true);
    expect(inside.max).toBeLessThan(1);
    expect(Math.abs(inside.mean)).toBeLessThan(0.02);
    const f = twin({ ...six });
    const loud = range(at(points, (x, y, z) => 3 * f(x, y, z)), six);
    expect(loud.inside).toBe(false);
    expect(loud.outside).toBeGreaterThan(0.001);
    expect(loud.std).toBeCloseTo(3 * inside.std, 5);
    // Ridged and turbulence document [0, 1]: fBm's negative half is outside it.
    expect(range(at(points, f), { ...six, fractal: 'ridged' }).outside).toBeGreaterThan(0.3);
  });
});

describe('tiling', () => {
  it('finds a Period tiles, and the same points on a noise without one seams', () => {
    const s: Settings = { ...six, frequency: 1.5, period: 8, tile: true };
    const p = plan(s, true);
    expect(p.shift).toBeCloseTo(8 / 1.5, 12);
    const tiled = tiling(at(p.tiles, twin(s)), 0, p.shift);
    expect(tiled.verdict).toBe('tiles');
    expect(tiled.largest).toBeLessThan(1e-5);
    const seams = tiling(at(p.tiles, twin({ ...s, period: 0, tile: true })), 0, p.shift);
    expect(seams.verdict).toBe('seams');
    expect(seams.largest).toBeGreaterThan(0.1);
    expect(plan(six, false).tiles).toHaveLength(0);
  });
});

describe('the report', () => {
  it('measures Improved Noise with its own verdicts, rows a measure with a step of the lecture each but tiling', () => {
    const values = twinValues(six, P);
    expect(Object.keys(values).sort()).toEqual([...BASIS_PARTS, ...NOISE_PARTS].sort());
    const m = measure(six, P, values);
    expect([m.continuity.verdict, m.isotropy.verdict, m.band.verdict, m.lattice.verdict, m.range.inside, m.tiling]).toEqual(['C2', 'isotropic', 'band-limited', 'zero at the lattice', true, null]);
    const report = { ...m, source: 'planet' as const, noise: 'perlin; fbm, 6 octaves', settings: six, cost: { nsPerSample: 300, reference: 200, ratio: 1.5 }, reference: m };
    const table = rows(report);
    expect(table.map((r) => r.measure)).toEqual(['Range', 'Continuity', 'Isotropy', 'Band', 'Lattice', 'Tiling', 'Cost']);
    for (const r of table) if (r.step !== null) expect(findStep(r.step), r.step).toBeDefined();
    expect(table.filter((r) => r.step === null).map((r) => r.measure)).toEqual(['Tiling']);
    expect(table.find((r) => r.measure === 'Cost')!.verdict).toBe('1.50 × Improved Noise');
    const md = markdown({ ...report, rows: table }, 'https://x/noise-lab/');
    expect(md.split('\n').filter((l) => l.startsWith('| '))).toHaveLength(2 + 7);
    expect(md).toContain('[Value noise, quintic](https://x/noise-lab/?step=Value%20noise%2C%20quintic)');
  });

  it('measures the basis alone at one octave and frequency 1, whatever the fractal', () => {
    expect(basisSettings({ ...six, fractal: 'ridged', warp: 0.5, frequency: 3 })).toMatchObject({ octaves: 1, frequency: 1, fractal: 'fbm', warp: 0 });
    // The plan's points do not depend on the basis: subject and reference are sampled alike.
    expect(plan({ ...six, basis: 'value' }, false).lines).toEqual(P.lines);
    const parts: Part[] = [...BASIS_PARTS, ...NOISE_PARTS];
    expect(parts).toHaveLength(8);
    // The range's points span 16 first-octave cells, whatever the frequency (the plan is kept for the same settings only).
    const extent = (p: ReturnType<typeof plan>): number => Math.max(...Array.from(p.range, Math.abs));
    expect(extent(plan({ ...six, frequency: 0.5 }, false))).toBeGreaterThan(15);
    expect(extent(plan(six, false))).toBeLessThanOrEqual(8);
  });
});
