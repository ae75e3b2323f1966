// The cloud's look in numbers: the noise carves its silhouette, the light models it.
// At 640×360, the size the targets are set at; still frames (renderAt), planet off.
import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import {
  clippedShare,
  count,
  edgeWidth,
  flipRows,
  lightRatios,
  luma,
  meanAbsDifference,
  opacityMask,
  rightOverLeft,
  rimOverCore,
  silhouetteChange,
} from '../../scripts/cloud-metrics.mjs';
import { diffFraction, openApp, shoot } from './helpers';
import { PRESETS } from '../../src/panel/presets';

test.use({ viewport: { width: 640, height: 360 } });

type Value = number | string | boolean;

/** The still frame at t = 2 with `values` set (and left set), the frame without the cloud, and the opacity mask. */
async function look(
  page: Page,
  values: Record<string, Value> = {},
): Promise<{ frame: PNG; without: PNG; mask: Uint8Array }> {
  await page.evaluate(async (v) => {
    for (const [k, x] of Object.entries(v)) window.noiseLab!.set(k, x);
    await window.noiseLab!.renderAt(2);
  }, values);
  const frame = await shoot(page);
  await page.evaluate(() => (window.noiseLab!.set('cloud.enabled', false), window.noiseLab!.renderAt(2)));
  const without = await shoot(page);
  await page.evaluate(() => window.noiseLab!.set('cloud.enabled', true));
  return { frame, without, mask: opacityMask(frame, without, 25) };
}

/** The cloud's own march target (premultiplied), top row first, drawn at t = 2 with the sun set. */
async function march(page: Page, azimuth: number, elevation: number): Promise<ReturnType<typeof flipRows>> {
  const target = await page.evaluate(
    async ([az, el]) => {
      window.noiseLab!.set('light.azimuth', az);
      window.noiseLab!.set('light.elevation', el);
      await window.noiseLab!.renderAt(2);
      const t = window.noiseLab!.app.readCloudTarget();
      return { width: t.width, height: t.height, data: Array.from(t.data) };
    },
    [azimuth, elevation] as const,
  );
  return flipRows(target);
}

const DEFAULTS = '?t=2&planet.enabled=false&cloud.quality=high';

/** Over the march target's opaque pixels, the median luma of the right third of their columns against the left third's. */
function sideOverSide(cloud: ReturnType<typeof flipRows>, opaque = 0.9): number {
  const pixels: { x: number; l: number }[] = [];
  for (let i = 0; i < cloud.width * cloud.height; i++)
    if (cloud.data[i * 4 + 3]! >= opaque * 255) pixels.push({ x: i % cloud.width, l: luma(cloud, i) });
  const xs = pixels.map((p) => p.x).sort((a, b) => a - b);
  const low = xs[Math.floor(xs.length / 3)]!,
    high = xs[Math.floor((2 * xs.length) / 3)]!;
  const median = (v: number[]): number => v.sort((a, b) => a - b)[Math.floor(v.length / 2)]!;
  return (
    median(pixels.filter((p) => p.x > high).map((p) => p.l)) / median(pixels.filter((p) => p.x < low).map((p) => p.l))
  );
}

test('the noise carves the silhouette: another seed alters over 35% of it, Worley for Perlin over 35%, octaves 2 for 6 over 10%', async ({
  page,
}) => {
  await openApp(page, DEFAULTS);
  const base = (await look(page)).mask;
  const seed = (await look(page, { 'cloud.seed': 7 })).mask;
  expect(silhouetteChange(base, seed)).toBeGreaterThan(0.35);
  await page.evaluate(() => window.noiseLab!.set('cloud.seed', 0));
  const worley = (await look(page, { 'cloud.basis': 'worley' })).mask;
  expect(silhouetteChange(base, worley)).toBeGreaterThan(0.35);
  await page.evaluate(() => window.noiseLab!.set('cloud.basis', 'perlin'));
  const two = (await look(page, { 'cloud.octaves': 2 })).mask;
  const six = (await look(page, { 'cloud.octaves': 6 })).mask;
  expect(silhouetteChange(two, six)).toBeGreaterThan(0.1);
  // Each is a cloud of about the same size, not an empty or a filled box.
  for (const m of [seed, worley, two, six]) {
    expect(count(m)).toBeGreaterThan(0.5 * count(base));
    expect(count(m)).toBeLessThan(2 * count(base));
  }
  // The same settings give the same silhouette: the measure is not noise itself.
  expect(silhouetteChange(six, (await look(page)).mask)).toBe(0);
});

test('Profile runs from a low flat sheet to a tall cumulus; Erosion and its frequency change the cloud', async ({
  page,
}) => {
  await openApp(page, DEFAULTS);
  const rows = (mask: Uint8Array): number => {
    let top = Infinity,
      bottom = -Infinity;
    mask.forEach((m, i) => {
      if (!m) return;
      top = Math.min(top, Math.floor(i / 640));
      bottom = Math.max(bottom, Math.floor(i / 640));
    });
    return bottom - top + 1;
  };
  const columns = (mask: Uint8Array): number => {
    let left = Infinity,
      right = -Infinity;
    mask.forEach((m, i) => {
      if (!m) return;
      left = Math.min(left, i % 640);
      right = Math.max(right, i % 640);
    });
    return right - left + 1;
  };
  const sheet = await look(page, { 'cloud.profile': 0 });
  const tall = await look(page, { 'cloud.profile': 1 });
  expect(rows(sheet.mask)).toBeGreaterThan(10);
  expect(rows(sheet.mask)).toBeLessThan(0.6 * rows(tall.mask));
  // A sheet, not a smaller cloud: about as wide as the cumulus.
  expect(columns(sheet.mask)).toBeGreaterThan(0.8 * columns(tall.mask));
  await page.evaluate(() => window.noiseLab!.set('cloud.profile', 0.75));
  const eroded = await look(page);
  const whole = await look(page, { 'cloud.erosion': 0 });
  // Erosion only takes cloud away: what it leaves lies inside the whole cloud.
  expect(silhouetteChange(eroded.mask, whole.mask)).toBeGreaterThan(0.1);
  expect(count(eroded.mask)).toBeLessThan(count(whole.mask));
  const added = eroded.mask.reduce((n, m, i) => n + (m && !whole.mask[i] ? 1 : 0), 0);
  console.log(`erosion: ${count(eroded.mask)} of ${count(whole.mask)} pixels left, ${added} outside the whole`);
  // Measured none; an erosion that thickens a twentieth of its cells adds 23.
  expect(added).toBeLessThanOrEqual(0.0005 * count(eroded.mask));
  await page.evaluate(() => window.noiseLab!.set('cloud.erosion', 0.4));
  const fine = await look(page, { 'cloud.erosionFrequency': 16 });
  expect(meanAbsDifference(fine.frame, eroded.frame, eroded.mask)).toBeGreaterThan(4);
});

test('the erosion is baked for High and computed for Reference, and the two draw the same cloud', async ({ page }) => {
  // Reference computes the erosion at every sample: a smaller canvas keeps its frames to seconds.
  await page.setViewportSize({ width: 320, height: 180 });
  await openApp(page, DEFAULTS);
  const defines = () =>
    page.evaluate(() => {
      const d = window.noiseLab!.app.cloud.mesh.material.defines;
      return { noise: 'BAKED_NOISE' in d, erosion: 'BAKED_EROSION' in d };
    });
  const high = await look(page);
  expect(await defines()).toEqual({ noise: true, erosion: true });
  const reference = await look(page, { 'cloud.quality': 'reference' });
  expect(await defines()).toEqual({ noise: false, erosion: false });
  expect(silhouetteChange(high.mask, reference.mask)).toBeLessThan(0.06);
  // Reference erodes too.
  const plain = await look(page, { 'cloud.erosion': 0 });
  expect(silhouetteChange(reference.mask, plain.mask)).toBeGreaterThan(0.1);
  // What each reads: put another texture where the baked erosion was. Reference, which computes
  // it, draws the same frame; High, which reads it, does not.
  const swapped = async (quality: string) => {
    const before = (await look(page, { 'cloud.erosion': 0.4, 'cloud.quality': quality })).frame;
    await page.evaluate(async () => {
      const u = window.noiseLab!.app.cloud.uniforms;
      const erosion = u.uBakedErosion.value;
      u.uBakedErosion.value = u.uBakedNoise.value;
      await window.noiseLab!.renderAt(2);
      (window as unknown as { erosion: unknown }).erosion = erosion;
    });
    const after = await shoot(page);
    await page.evaluate(
      () =>
        (window.noiseLab!.app.cloud.uniforms.uBakedErosion.value = (window as unknown as { erosion: never }).erosion),
    );
    return diffFraction(before, after, 0);
  };
  expect(await swapped('reference')).toBe(0);
  expect(await swapped('high')).toBeGreaterThan(0.01);
});

test('the light models it: a side sun lights one side twice as bright as the other, a high sun the tops, and a sun behind it lines the rim', async ({
  page,
}) => {
  await openApp(page, DEFAULTS);
  // The sun low, to the right of the view.
  const right = await march(page, 0, 5);
  const side = lightRatios(right);
  expect(side.opaquePixels).toBeGreaterThan(500);
  expect(side.litOverShaded).toBeGreaterThan(2);
  // The lit side is the sun's: the right, then with the sun on the left, the left.
  expect(rightOverLeft(right)).toBeGreaterThan(1.3);
  const left = await march(page, 180, 5);
  expect(rightOverLeft(left)).toBeLessThan(1 / 1.3);
  // Twice as bright side against side: the sun's outer third of the cloud against the far third,
  // with the sun on either side, and on the two together (their geometric mean) 2.5×: measured
  // 2.19 and 3.40, 2.73 together; a light march bent a third of the way up draws 2.02 and 2.74,
  // 2.35 together, passing the brightest third against the darkest (2.06).
  const lit = sideOverSide(right),
    litLeft = 1 / sideOverSide(left);
  console.log(
    `light: the sun's third of the cloud ${lit.toFixed(2)}× the far third, ${litLeft.toFixed(2)}× with the sun on the left`,
  );
  expect(lit).toBeGreaterThan(2);
  expect(litLeft).toBeGreaterThan(2);
  expect(Math.sqrt(lit * litLeft)).toBeGreaterThan(2.5);
  const high = lightRatios(await march(page, 0, 80));
  expect(high.topOverBase).toBeGreaterThan(1.5);
  // Behind the cloud, 6° from the view: the thin rim brighter than the thick core.
  const behind = rimOverCore(await march(page, 285, -3));
  expect(behind.core).toBeGreaterThan(5);
  expect(behind.ratio).toBeGreaterThan(1.25);
  // The sun in front of the cloud instead: no silver lining.
  expect(rimOverCore(await march(page, 105, 3)).ratio).toBeLessThan(behind.ratio / 1.25);
});

test('Powder still shows, and no preset clips its whites', async ({ page }) => {
  await openApp(page, DEFAULTS);
  const off = await look(page, { 'cloud.powder': 0 });
  const on = await look(page, { 'cloud.powder': 1 });
  expect(meanAbsDifference(off.frame, on.frame, off.mask)).toBeGreaterThan(2);
  const brightness = new Map<string, number>();
  for (const preset of PRESETS) {
    if (preset.values['cloud.enabled'] === false) continue;
    await openApp(page, `?preset=${encodeURIComponent(preset.name)}&t=2&cloud.quality=high`);
    const { frame, without, mask } = await look(page);
    expect(count(mask), preset.name).toBeGreaterThan(1000);
    expect(clippedShare(frame, mask), preset.name).toBeLessThan(0.005);
    let added = 0;
    mask.forEach((m, i) => (added += m * (luma(frame, i) - luma(without, i))));
    brightness.set(preset.name, added / count(mask));
  }
  // Storm cloud stays dark and heavy.
  expect(brightness.get('Storm cloud')!).toBeLessThan(0.6 * brightness.get('Blue marble')!);
});

test('the edge is crisp: within 5 px of the silhouette the cloud reaches 80% of its brightness', async ({ page }) => {
  await openApp(page, DEFAULTS);
  const { frame, without, mask } = await look(page);
  expect(edgeWidth(frame, without, mask).px).toBeLessThanOrEqual(5);
});
