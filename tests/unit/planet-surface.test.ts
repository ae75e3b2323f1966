// The planet's surface in float64 (src/model/planet-surface.ts), the exports' source: its normal
// against the surface's own tangents, its sea and its floor, the shares' inverse, the palettes'
// ends. The e2e suite holds it to the GPU's frame (planet-export.spec.ts).
import { describe, expect, it } from 'vitest';
import {
  CORE_RADIUS,
  displace,
  heightShare,
  linearAlbedo,
  planetAlbedo,
  shareHeight,
  type SurfaceFrame,
} from '../../src/model/planet-surface';

/** Uneven levels: 17 heights from -0.8 to 0.9, closer near the middle. */
const LEVELS = Array.from({ length: 17 }, (_, i) => {
  const t = i / 16;
  return -0.8 + 1.7 * (t + 0.15 * Math.sin(2 * Math.PI * t));
});
const FRAME: SurfaceFrame = {
  amplitude: 0.12,
  centre: 0.05,
  scale: 1.6,
  levels: LEVELS,
  seaLevel: -0.2,
  palette: 'cosine',
};
/** A smooth height on the sphere and its exact gradient. */
const field = (x: number, y: number, z: number): number[] => [
  Math.sin(3 * x) * Math.cos(2 * y) + 0.5 * z * z,
  3 * Math.cos(3 * x) * Math.cos(2 * y),
  -2 * Math.sin(3 * x) * Math.sin(2 * y),
  z,
];
const unit = (v: number[]): number[] => {
  const l = Math.hypot(...v);
  return v.map((c) => c / l);
};

let s = 5;
const rnd = (): number => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296;

describe("the planet's surface", () => {
  it('has the normal of the displaced surface itself: perpendicular to its tangents, facing out', () => {
    const surface = (n: number[]) => displace(n, field(n[0]!, n[1]!, n[2]!), FRAME).position;
    for (let k = 0; k < 200; k++) {
      const n = unit([rnd() - 0.5, rnd() - 0.5, rnd() - 0.5]);
      const { normal, position } = displace(n, field(n[0]!, n[1]!, n[2]!), FRAME);
      // Two tangents of the sphere at n, and the surface's derivative along each.
      const a = unit([n[1]!, -n[0]!, 0]);
      const b = [n[1]! * a[2]! - n[2]! * a[1]!, n[2]! * a[0]! - n[0]! * a[2]!, n[0]! * a[1]! - n[1]! * a[0]!];
      const h = 1e-6;
      for (const t of [a, b]) {
        const plus = surface(unit(n.map((c, i) => c + h * t[i]!)));
        const minus = surface(unit(n.map((c, i) => c - h * t[i]!)));
        const d = unit(plus.map((c, i) => c - minus[i]!));
        expect(Math.abs(d.reduce((sum, c, i) => sum + c * normal[i]!, 0))).toBeLessThan(1e-6);
      }
      expect(Math.hypot(...normal)).toBeCloseTo(1, 12);
      expect(normal.reduce((sum, c, i) => sum + c * n[i]!, 0)).toBeGreaterThan(0);
      // r = 1 + Amplitude × scale × (h − centre).
      const r = 1 + 0.12 * 1.6 * (field(n[0]!, n[1]!, n[2]!)[0]! - 0.05);
      expect(Math.hypot(...position)).toBeCloseTo(r, 12);
    }
  });

  it("flattens the terrain's sea at its share of the surface, level and with the sphere's normal, and only the terrain's", () => {
    const terrain = { ...FRAME, palette: 'terrain' as const };
    const sea = shareHeight(0.4, LEVELS);
    let wet = 0;
    for (let k = 0; k < 400; k++) {
      const n = unit([rnd() - 0.5, rnd() - 0.5, rnd() - 0.5]);
      const jet = field(n[0]!, n[1]!, n[2]!);
      const p = displace(n, jet, terrain);
      expect(p.sea).toBe(jet[0]! < sea);
      if (p.sea) {
        wet++;
        expect(Math.hypot(...p.position)).toBeCloseTo(1 + 0.12 * 1.6 * (sea - 0.05), 12);
        p.normal.forEach((c, i) => expect(c).toBeCloseTo(n[i]!, 12));
      }
      expect(displace(n, jet, FRAME).sea).toBe(false);
    }
    expect(wet).toBeGreaterThan(40);
  });

  it('keeps the core: no point nearer the centre than CORE_RADIUS, its normal then the sphere’s', () => {
    const deep = displace([0, 0, 1], [-9, 3, 1, 0], { ...FRAME, amplitude: 1 });
    expect(deep.position).toEqual([0, 0, CORE_RADIUS]);
    expect(deep.normal).toEqual([0, 0, 1]);
  });

  it("finds each share's height and back: heightShare inverts shareHeight, and clamps outside", () => {
    for (let share = 0; share <= 1; share += 1 / 64)
      expect(heightShare(shareHeight(share, LEVELS), LEVELS)).toBeCloseTo(share, 9);
    expect(heightShare(-5, LEVELS)).toBe(0);
    expect(heightShare(5, LEVELS)).toBe(1);
    expect(shareHeight(-1, LEVELS)).toBe(LEVELS[0]);
    expect(shareHeight(2, LEVELS)).toBe(LEVELS[16]);
    expect(shareHeight(0.5, LEVELS)).toBe(LEVELS[8]);
  });

  it("colours by the palette.glsl's ends: the terrain's deep sea and snow, the lunar greys, the gas giant's bands by latitude", () => {
    const at = (palette: SurfaceFrame['palette'], h: number, surface = [1, 0, 0]) =>
      planetAlbedo(h, surface, { ...FRAME, palette });
    expect(at('terrain', -1)).toEqual([0.01, 0.05, 0.18]);
    at('terrain', 1).forEach((c) => expect(c).toBeCloseTo(0.95, 12));
    // Just above the sea: the beach.
    at('terrain', shareHeight(0.4 + 1e-9, LEVELS)).forEach((c, i) => expect(c).toBeCloseTo([0.76, 0.7, 0.5][i]!, 6));
    expect(at('lunar', -1)).toEqual([0.22, 0.21, 0.2]);
    at('lunar', 1).forEach((c, i) => expect(c).toBeCloseTo([0.62, 0.6, 0.57][i]!, 12));
    // Cosine: a + b cos(2π(c t + d)) at t = share × 1.2 − 0.1.
    at('cosine', shareHeight(0.25, LEVELS)).forEach((c, i) =>
      expect(c).toBeCloseTo(0.5 + 0.5 * Math.cos(6.2831853 * ([1, 1, 0.5][i]! * 0.2 + [0.8, 0.9, 0.3][i]!)), 9),
    );
    expect(at('gas giant', 0.1, [0, 0.5, 0.7])).not.toEqual(at('gas giant', 0.1, [0, -0.5, 0.7]));
    // Inside the bands, at each smoothstep's middle (palette.glsl's numbers, by hand): sea level
    // -0.2 puts 40% of the surface under the sea.
    const land = (l: number) => shareHeight(0.4 + 0.6 * l, LEVELS);
    const near = (got: number[], want: number[]) => got.forEach((c, i) => expect(c).toBeCloseTo(want[i]!, 9));
    near(at('terrain', shareHeight(0.3, LEVELS)), [0.02, 0.135, 0.3]);
    near(at('terrain', land(0.02)), [0.47, 0.56, 0.31]);
    near(at('terrain', land(0.5)), [0.24, 0.34, 0.15]);
    near(at('terrain', land(0.735)), [0.375, 0.34, 0.29]);
    near(at('terrain', land(0.89)), [0.7, 0.685, 0.675]);
    near(at('lunar', shareHeight(0.625, LEVELS)), [0.42, 0.405, 0.385]);
    // The gas giant's band at latitude y = 0.25, halfway up the surface: 1, so a + b cos(2π d).
    near(at('gas giant', shareHeight(0.5, LEVELS), [0, 0.25, 0.97]), [
      0.62 + 0.28,
      0.5 + 0.22 * Math.cos(6.2831853 * 1.08),
      0.38 + 0.16 * Math.cos(6.2831853 * 1.16),
    ]);
    // And bent by the height: three quarters up at y = 0.1, band 0.4 + 0.25 × 1.8 = 0.85.
    near(
      at('gas giant', shareHeight(0.75, LEVELS), [0, 0.1, 0.99]),
      [0.62, 0.5, 0.38].map((a, i) => a + [0.28, 0.22, 0.16][i]! * Math.cos(6.2831853 * (0.85 + [0, 0.08, 0.16][i]!))),
    );
    // glTF's colours are linear: planet.frag's pow(albedo, 2.2).
    expect(linearAlbedo([0.5, 0, 1])).toEqual([0.5 ** 2.2, 0, 1]);
  });
});
