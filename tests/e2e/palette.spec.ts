import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { differenceMask, openApp, shoot } from './helpers';

// The sun behind the camera (CAMERA_START, src/app/camera.ts: azimuth 90°, elevation 5.4°), so the
// whole disc is lit and a colour says which band a pixel is in.
const FRONT_LIT = '?t=2&cloud.enabled=false&light.azimuth=90&light.elevation=5.4';

interface Shares {
  pixels: number;
  sea: number;
  snow: number;
}

/**
 * The planet's pixels (those the planet changes, less a 4-pixel rim, which the sky's blue limb
 * light tints), by colour: the sea is blue, the snow near white.
 */
function shares(planet: PNG, background: PNG): Shares {
  const mask = differenceMask(planet, background, 8);
  const w = planet.width,
    h = planet.height,
    rim = 4;
  const inside = (x: number, y: number): boolean => x >= 0 && y >= 0 && x < w && y < h && mask[y * w + x] === 1;
  let pixels = 0,
    sea = 0,
    snow = 0;
  for (let i = 0; i < mask.length; i++) {
    const x = i % w,
      y = Math.floor(i / w);
    if (
      ![
        [0, 0],
        [rim, 0],
        [-rim, 0],
        [0, rim],
        [0, -rim],
      ].every(([dx, dy]) => inside(x + dx!, y + dy!))
    )
      continue;
    const [r, g, b] = [0, 1, 2].map((c) => planet.data[i * 4 + c]!) as [number, number, number];
    pixels++;
    if (b > 2 * r && b > 1.4 * g) sea++;
    else if (Math.min(r, g, b) > 150 && Math.max(r, g, b) - Math.min(r, g, b) < 40) snow++;
  }
  return { pixels, sea: sea / pixels, snow: snow / pixels };
}

async function frame(page: Page, values: Record<string, string | number>): Promise<PNG> {
  await page.evaluate(async (v) => {
    for (const [k, x] of Object.entries(v)) window.noiseLab!.set(k, x);
    await window.noiseLab!.renderAt(2);
  }, values);
  return shoot(page);
}

const NOISES: Record<string, string | number>[] = [
  ...['perlin', 'value', 'simplex', 'gabor'].map((basis) => ({ 'planet.basis': basis })),
  ...['f1', 'f2', 'f2-f1'].map((r) => ({ 'planet.basis': 'worley', 'planet.worleyReturn': r })),
];
const FRACTALS = ['fbm', 'ridged', 'turbulence'];

test("the terrain follows each noise's own range: sea level 0 is about half sea, and the snow only the peaks, for every basis, return and fractal", async ({
  page,
}) => {
  test.setTimeout(180_000);
  await openApp(page, `${FRONT_LIT}&planet.enabled=false`);
  const background = await frame(page, {});
  const report: string[] = [];
  try {
    // One control at a time (the noises back and forth, the fractal at each end), so each of a
    // basis, a Worley return and a fractal must measure the levels again on its own.
    for (const [f, fractal] of FRACTALS.entries()) {
      for (const noise of f % 2 ? [...NOISES].reverse() : NOISES) {
        const name = `${Object.values(noise).join(' ')} ${fractal}`;
        const s = shares(
          await frame(page, { 'planet.enabled': 'true', ...noise, 'planet.fractal': fractal }),
          background,
        );
        report.push(`${name}: sea ${(100 * s.sea).toFixed(1)}%, snow ${(100 * s.snow).toFixed(1)}%`);
        expect(s.pixels, name).toBeGreaterThan(4000);
        expect(s.sea, name).toBeGreaterThan(0.15);
        expect(s.sea, name).toBeLessThan(0.85);
        // The snow is the top tenth of the land (palette.glsl), about 5% of the disc: measured 1.7%
        // (Worley f2 ridged) to 11.3% (value turbulence) as the disc shows it; the top fifth doubles it.
        expect(s.snow, name).toBeLessThan(0.14);
        expect(s.snow, name).toBeGreaterThan(0.01);
      }
    }
  } finally {
    console.log(report.join('\n'));
  }
});

test('sea level is the share of the surface under the sea, whatever the noise: none at −1, more at each step up, all at 1', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openApp(page, `${FRONT_LIT}&planet.enabled=false`);
  const background = await frame(page, {});
  for (const noise of [
    { 'planet.fractal': 'fbm' },
    { 'planet.fractal': 'ridged' },
    { 'planet.basis': 'worley', 'planet.worleyReturn': 'f2-f1' },
  ] as Record<string, string>[]) {
    const name = Object.values(noise).join(' ');
    const sea = [];
    for (const level of [-1, -0.5, 0, 0.5, 1])
      sea.push(
        shares(await frame(page, { 'planet.enabled': 'true', ...noise, 'planet.seaLevel': level }), background).sea,
      );
    console.log(
      `${name}: sea ${sea.map((x) => `${(100 * x).toFixed(0)}%`).join(' ')} at sea level −1, −0.5, 0, 0.5, 1`,
    );
    expect(sea[0], name).toBeLessThan(0.02);
    // Each half step floods about a quarter of the surface more (the disc shows one side of it).
    for (let i = 1; i < sea.length; i++) expect(sea[i]! - sea[i - 1]!, `${name}, step ${i}`).toBeGreaterThan(0.1);
    // All sea, less the sun's glint on it, which is too white to count as sea.
    expect(sea[4], name).toBeGreaterThan(0.85);
    await frame(page, { 'planet.basis': 'perlin', 'planet.fractal': 'fbm', 'planet.seaLevel': 0 });
  }
});

/** The spread of a palette over the noise view's slice: the largest 10th-to-90th-percentile range of a channel. */
function spread(png: PNG): number {
  let best = 0;
  for (let c = 0; c < 3; c++) {
    const v = Array.from({ length: png.width * png.height }, (_, i) => png.data[i * 4 + c]!).sort((x, y) => x - y);
    best = Math.max(best, v[Math.floor(0.9 * v.length)]! - v[Math.floor(0.1 * v.length)]!);
  }
  return best;
}

test("the other palettes spread over each noise's own range: the same spread of colours for every fractal and basis", async ({
  page,
}) => {
  // The noise view's palette colours: the palettes unlit, over a slice of the planet's noise.
  // Worley's return set first, where Perlin ignores it: from here each step changes one control
  // (the palettes back and forth), so a basis or a fractal must measure the levels again alone.
  await openApp(page, '?t=2&view.mode=noise&explorer.colormap=palette&explorer.width=8&planet.worleyReturn=f2-f1');
  const noises: Record<string, string>[] = [
    { 'planet.basis': 'perlin', 'planet.fractal': 'ridged' },
    { 'planet.basis': 'perlin', 'planet.fractal': 'turbulence' },
    { 'planet.basis': 'perlin', 'planet.fractal': 'fbm' },
    { 'planet.basis': 'gabor', 'planet.fractal': 'fbm' },
    { 'planet.basis': 'worley', 'planet.fractal': 'fbm' },
  ];
  for (const [k, palette] of ['lunar', 'cosine', 'gas giant'].entries()) {
    const spreads: string[] = [];
    const values: number[] = [];
    for (const noise of k % 2 ? [...noises].reverse() : noises) {
      const v = spread(await frame(page, { 'planet.palette': palette, ...noise }));
      values.push(v);
      spreads.push(`${Object.values(noise).join(' ')} ${v}`);
    }
    console.log(`${palette}: ${spreads.join(', ')}`);
    // Each noise spans the same share of the palette: ridged's [0, 1] no longer pushes it to one
    // end. (Measured within 0.95 of the largest.)
    expect(Math.min(...values), palette).toBeGreaterThan(40);
    expect(Math.min(...values), palette).toBeGreaterThan(0.9 * Math.max(...values));
  }
});
