import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { luma as lumaAt } from '../../scripts/cloud-metrics.mjs';
import { cloudCover, differenceMask, diffFraction, openApp, shoot, toScreen } from './helpers';

/** Mean brightness of the 5×5 pixels around (x, y). */
const luma = (png: PNG, x: number, y: number): number => {
  let sum = 0;
  for (let dy = -2; dy <= 2; dy++) {
    for (let dx = -2; dx <= 2; dx++) {
      const i = ((Math.round(y) + dy) * png.width + Math.round(x) + dx) * 4;
      sum += 0.2126 * png.data[i]! + 0.7152 * png.data[i + 1]! + 0.0722 * png.data[i + 2]!;
    }
  }
  return sum / 25;
};

const onScreen = async (page: Page, p: readonly number[], far = false) => (await toScreen(page, [p], { far }))[0]!;

test('Light: the planet is lit from the azimuth and elevation set, and the cloud follows', async ({ page }) => {
  // The planet alone, the sun on the horizon: lit from the right, then from the left.
  await openApp(page, '?t=0&cloud.enabled=false&view.autoRotate=false&light.elevation=0&light.azimuth=0');
  const c = await onScreen(page, [0, 0, 0]);
  const r = (await onScreen(page, [0.6, 0, 0])).x - c.x;
  const sides = (png: PNG): [number, number] => [luma(png, c.x - r, c.y), luma(png, c.x + r, c.y)];
  const [leftA, rightA] = sides(await shoot(page));
  expect(rightA).toBeGreaterThan(2 * leftA + 10);
  await page.evaluate(() => (window.noiseLab!.set('light.azimuth', 180), window.noiseLab!.renderAt(0)));
  const [leftB, rightB] = sides(await shoot(page));
  expect(leftB).toBeGreaterThan(2 * rightB + 10);
  // From straight above: the top bright, the bottom dark.
  await page.evaluate(() => (window.noiseLab!.set('light.elevation', 90), window.noiseLab!.renderAt(0)));
  const top = await shoot(page);
  const [up, down] = [(await onScreen(page, [0, 0.6, 0])).y, (await onScreen(page, [0, -0.6, 0])).y];
  expect(luma(top, c.x, up)).toBeGreaterThan(2 * luma(top, c.x, down) + 10);

  // The cloud's own light march follows the same sun.
  await openApp(page, '?t=2&planet.enabled=false&cloud.quality=low');
  const before = await shoot(page);
  await page.evaluate(() => (window.noiseLab!.set('light.azimuth', 188.5), window.noiseLab!.renderAt(2)));
  expect(diffFraction(before, await shoot(page), 8)).toBeGreaterThan(0.02);
});

test('Light: the sky shows the sun where the light comes from', async ({ page }) => {
  // A sun low to the right of the view, clear of the planet and the cloud.
  await openApp(page, '?t=0&cloud.enabled=false&light.azimuth=305&light.elevation=12');
  const dir = await page.evaluate(() =>
    window.noiseLab!.app.planet.mesh.material.uniforms.uSunDirection!.value.toArray(),
  );
  const sun = await onScreen(page, dir, true);
  const size = page.viewportSize()!;
  expect(sun.inFront).toBe(true);
  expect(sun.x).toBeGreaterThan(10);
  expect(sun.x).toBeLessThan(size.width - 10);
  expect(sun.y).toBeGreaterThan(10);
  const shot = await shoot(page);
  expect(luma(shot, sun.x, sun.y)).toBeGreaterThan(200);
  // With the sun elsewhere, that part of the sky is dark.
  await page.evaluate(() => (window.noiseLab!.set('light.azimuth', 90), window.noiseLab!.renderAt(0)));
  expect(luma(await shoot(page), sun.x, sun.y)).toBeLessThan(40);
});

/** cloud.frag's tone-curve exposure. */
const EXPOSURE = 0.35;

/**
 * The march's light per unit opacity, RGB per texel, its tone curve (1 - exp(-EXPOSURE · light),
 * then gamma 2.2, premultiplied) undone; and its opacity. Texels bottom row first.
 */
async function marchLight(page: Page): Promise<{ width: number; light: Float64Array; alpha: Float64Array }> {
  const t = await page.evaluate(() => window.noiseLab!.app.readCloudTarget());
  const data = Object.values(t.data) as number[];
  const light = new Float64Array(t.width * t.height * 3),
    alpha = new Float64Array(t.width * t.height);
  for (let i = 0; i < alpha.length; i++) {
    const a = data[i * 4 + 3]! / 255;
    alpha[i] = a;
    if (a === 0) continue;
    for (let c = 0; c < 3; c++)
      light[i * 3 + c] = -Math.log(1 - Math.min(0.999, (data[i * 4 + c]! / 255 / a) ** 2.2)) / EXPOSURE;
  }
  return { width: t.width, light, alpha };
}

test('the cloud casts its shadow on the planet: pixels it does not cover, but which lie under it toward the sun, are darker with it on', async ({
  page,
}) => {
  await openApp(page, '?t=2&view.autoRotate=false&cloud.quality=high');
  const shadowed = async () => {
    await page.evaluate(() => (window.noiseLab!.set('cloud.enabled', true), window.noiseLab!.renderAt(2)));
    const on = await shoot(page);
    const cover = await cloudCover(page, on.width, on.height);
    await page.evaluate(() => (window.noiseLab!.set('cloud.enabled', false), window.noiseLab!.renderAt(2)));
    const off = await shoot(page);
    await page.evaluate(() => (window.noiseLab!.set('planet.enabled', false), window.noiseLab!.renderAt(2)));
    const space = await shoot(page);
    await page.evaluate(() => window.noiseLab!.set('planet.enabled', true));
    const planet = differenceMask(off, space, 4);
    const darker: number[] = [];
    let brighter = 0,
      clear = 0;
    for (let i = 0; i < planet.length; i++) {
      if (!planet[i] || cover[i]! > 0) continue;
      clear++;
      const d = lumaAt(on, i) - lumaAt(off, i);
      if (d < -4) darker.push(i);
      if (d > 1) brighter++;
    }
    return { darker, brighter, clear, width: on.width };
  };
  const a = await shadowed();
  // Darker with the cloud on than off, and never brighter.
  expect(a.darker.length).toBeGreaterThan(0.03 * a.clear);
  expect(a.brighter).toBe(0);
  // The shadow is cast along the sun's direction: with the sun low in the lower right (below the
  // cloud) it is thrown up the planet's face, onto mostly other pixels. Measured: 1662 darkened
  // pixels at the default sun, 2745 at this one, 1664 of them new, 20 px higher on average.
  await page.evaluate(() => (window.noiseLab!.set('light.azimuth', 20), window.noiseLab!.set('light.elevation', -25)));
  const b = await shadowed();
  const first = new Set(a.darker);
  const fresh = b.darker.filter((i) => !first.has(i)).length;
  console.log(`cloud shadow: ${a.darker.length} darkened pixels, then ${b.darker.length}, ${fresh} of them new`);
  // A shadow as large as the first, not a few stray pixels: measured 35% of the clear planet.
  expect(b.darker.length).toBeGreaterThan(0.15 * b.clear);
  expect(b.brighter).toBe(0);
  expect(fresh).toBeGreaterThan(0.5 * b.darker.length);
  const meanRow = (px: number[]) => px.reduce((s, i) => s + Math.floor(i / a.width), 0) / px.length;
  expect(meanRow(b.darker)).toBeLessThan(meanRow(a.darker) - 10);
});

test("multiple scattering lights the cloud's shadowed side, and powder darkens its thin edges more than its core", async ({
  page,
}) => {
  await openApp(page, '?t=2&planet.enabled=false&cloud.quality=high&cloud.multiScatter=1&cloud.powder=0');
  const single = await shoot(page);
  const cover = await cloudCover(page, single.width, single.height);
  const inCloud = [...cover.keys()].filter((i) => cover[i]! > 200);
  const lumas = (png: PNG, px: number[]) => px.map((i) => lumaAt(png, i));
  const mean = (xs: number[]) => xs.reduce((s, x) => s + x, 0) / xs.length;
  // The darkest quarter of the thick cloud in single scattering: its shadowed side.
  const byLuma = [...inCloud].sort((i, j) => lumaAt(single, i) - lumaAt(single, j));
  const dark = byLuma.slice(0, byLuma.length >> 2);
  await page.evaluate(() => (window.noiseLab!.set('cloud.multiScatter', 6), window.noiseLab!.renderAt(2)));
  const multi = await shoot(page);
  expect(mean(lumas(multi, dark))).toBeGreaterThan(mean(lumas(single, dark)) * 1.5);

  // Powder: the same cloud with and without it; the loss is larger where the cloud is thin.
  const thin = [...cover.keys()].filter((i) => cover[i]! > 20 && cover[i]! < 140);
  await page.evaluate(() => (window.noiseLab!.set('cloud.powder', 1), window.noiseLab!.renderAt(2)));
  const powder = await shoot(page);
  const kept = (px: number[]) => mean(lumas(powder, px)) / mean(lumas(multi, px));
  expect(kept(inCloud)).toBeLessThan(0.99);
  // The thin parts lose at least half as much again as the whole (a powder that ignored the
  // density would take the same share everywhere).
  expect(1 - kept(thin)).toBeGreaterThan(1.5 * (1 - kept(inCloud)));
});

test('ambient light comes from the sky above and the lit planet below: without the sun the cloud still shows, brighter on top, and it follows the sun; with it, the shadowed underside gets sunlight tinted by the ground', async ({
  page,
}) => {
  await openApp(page, '?t=2&planet.enabled=false&cloud.quality=high&cloud.sunlight=0&view.autoRotate=false');
  const shot = await shoot(page);
  const cover = await cloudCover(page, shot.width, shot.height);
  const rows = [...cover.keys()].filter((i) => cover[i]! > 200).map((i) => Math.floor(i / shot.width));
  const top = Math.min(...rows),
    bottom = Math.max(...rows),
    third = (bottom - top) / 3;
  const band = (png: PNG, lo: number, hi: number) => {
    const px = [...cover.keys()].filter(
      (i) => cover[i]! > 200 && Math.floor(i / png.width) >= lo && Math.floor(i / png.width) <= hi,
    );
    return px.reduce((s, i) => s + lumaAt(png, i), 0) / px.length;
  };
  const upper = band(shot, top, top + third),
    lower = band(shot, bottom - third, bottom);
  expect(lower).toBeGreaterThan(5);
  expect(upper).toBeGreaterThan(lower * 1.1);
  // With the sun on the far side of the planet the sky is its night side: dimmer.
  await page.evaluate(
    () => (
      window.noiseLab!.set('light.azimuth', 188.5),
      window.noiseLab!.set('light.elevation', -19.1),
      window.noiseLab!.renderAt(2)
    ),
  );
  const night = await shoot(page);
  expect(band(night, top, bottom)).toBeLessThan(band(shot, top, bottom) * 0.85);

  // The planet's bounce: sunlight scaled by the ground's albedo (0.22, 0.27, 0.2), greener than
  // the sun's own (1, 0.95, 0.85), which grey extinction and phase leave at green/red 0.95. With
  // the sun on the horizon at the right and single scattering, little direct light reaches the
  // left half of the cloud's base, so there what the sun adds is mostly bounce: green/red 1.07
  // measured, 0.95 without the bounce.
  await page.evaluate(() => {
    for (const [k, v] of [
      ['light.azimuth', 0],
      ['light.elevation', 0],
      ['cloud.multiScatter', 1],
      ['cloud.powder', 1],
    ] as const)
      window.noiseLab!.set(k, v);
    return window.noiseLab!.renderAt(2);
  });
  const sky = await marchLight(page);
  await page.evaluate(() => (window.noiseLab!.set('cloud.sunlight', 1), window.noiseLab!.renderAt(2)));
  const sunlit = await marchLight(page);
  const thick = [...sky.alpha.keys()].filter((i) => sky.alpha[i]! > 200 / 255);
  const ys = thick.map((i) => Math.floor(i / sky.width)),
    xs = thick.map((i) => i % sky.width);
  const base = Math.min(...ys) + (Math.max(...ys) - Math.min(...ys)) / 3,
    middle = (Math.min(...xs) + Math.max(...xs)) / 2;
  const shaded = thick.filter((i) => Math.floor(i / sky.width) <= base && i % sky.width < middle);
  expect(shaded.length).toBeGreaterThan(40);
  const added = [0, 1].map((c) =>
    shaded.reduce((s, i) => s + (sunlit.light[i * 3 + c]! - sky.light[i * 3 + c]!) * sky.alpha[i]!, 0),
  );
  console.log(
    `sunlight added at the shaded base: green/red ${(added[1]! / added[0]!).toFixed(3)} over ${shaded.length} texels`,
  );
  expect(added[0]).toBeGreaterThan(0);
  expect(added[1]! / added[0]!).toBeGreaterThan(1.0);
});
