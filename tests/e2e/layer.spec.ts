// The cloud layer around the planet (cloud.shape layer, issue 19): where it is, how the planet and
// the sun light it, the shadow it casts, and how it moves. Still frames (renderAt) at Low, the
// tests' 320×200 unless a test says otherwise.
import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { count, luma as lumaAt, silhouetteChange } from '../../scripts/cloud-metrics.mjs';
import { cloudCover, differenceMask, diffFraction, openApp, runPaused, shoot, toScreen } from './helpers';

const T = 2;
const WEATHER = `?t=${T}&preset=Weather&view.autoRotate=false&cloud.quality=low`;

/** Set these, draw at t, and shoot. */
async function frame(page: Page, values: Record<string, number | string | boolean> = {}, t = T): Promise<PNG> {
  await page.evaluate(async ([v, time]) => {
    for (const [k, x] of Object.entries(v)) if (!window.noiseLab!.set(k, x)) throw new Error(`could not set ${k}`);
    await window.noiseLab!.renderAt(time);
  }, [values, t] as const);
  return shoot(page);
}

/** The layer, the planet alone and empty space at t: the planet's pixels, and the cloud's over them and beyond. */
async function masks(page: Page): Promise<{ on: PNG; planetOnly: PNG; planet: Uint8Array; cloud: Uint8Array }> {
  const on = await frame(page);
  const planetOnly = await frame(page, { 'cloud.enabled': false });
  const empty = await frame(page, { 'planet.enabled': false });
  await page.evaluate(() => (window.noiseLab!.set('planet.enabled', true), window.noiseLab!.set('cloud.enabled', true)));
  return { on, planetOnly, planet: differenceMask(planetOnly, empty, 3), cloud: differenceMask(on, planetOnly, 3) };
}

/** The planet's centre on screen and the radius, in px, of the outline of a sphere of radius r about it. */
async function outline(page: Page, r: number): Promise<{ x: number; y: number; radius: number }> {
  const tangent = await page.evaluate((radius) => {
    const { camera } = window.noiseLab!.app;
    const d = camera.position.length();
    // In the plane through the centre, the outline is d / sqrt(d² − r²) times the sphere's radius.
    const right = camera.position.clone().set(1, 0, 0).applyQuaternion(camera.quaternion);
    return right.multiplyScalar((radius * d) / Math.sqrt(d * d - radius * radius)).toArray();
  }, r);
  const [c, edge] = await toScreen(page, [[0, 0, 0], tangent]);
  return { x: c!.x, y: c!.y, radius: Math.hypot(edge!.x - c!.x, edge!.y - c!.y) };
}

test('the layer wraps the planet: cloud over part of its disc, and all round its limb beyond the silhouette, within the shell', async ({ page }) => {
  await openApp(page, WEATHER);
  const { on, planet, cloud } = await masks(page);
  const volume = await page.evaluate(() => window.noiseLab!.app.cloud.volume);
  expect(volume).toEqual({ shape: 'layer', base: 1.28, top: 1.38 });
  const c = await outline(page, 1);
  const top = (await outline(page, 1.38)).radius;
  // The disc: broken cloud, neither none nor all of it.
  let disc = 0, covered = 0;
  for (let i = 0; i < planet.length; i++) if (planet[i]) (disc++, (covered += cloud[i]!));
  expect(disc).toBeGreaterThan(3000);
  expect(covered / disc).toBeGreaterThan(0.15);
  expect(covered / disc).toBeLessThan(0.85);
  // The limb: beyond the planet, inside the shell's outline, cloud in each quarter round it.
  const quarters = [0, 0, 0, 0], inQuarter = [0, 0, 0, 0];
  let outside = 0;
  for (let i = 0; i < planet.length; i++) {
    const dx = (i % on.width) + 0.5 - c.x, dy = Math.floor(i / on.width) + 0.5 - c.y, r = Math.hypot(dx, dy);
    if (r > top + 2) outside += cloud[i]!;
    if (planet[i] || r > top || r < c.radius) continue;
    const q = (dx > 0 ? 1 : 0) + (dy > 0 ? 2 : 0);
    inQuarter[q]!++;
    quarters[q]! += cloud[i]!;
  }
  for (let q = 0; q < 4; q++) {
    expect(inQuarter[q]).toBeGreaterThan(200);
    expect(quarters[q]! / inQuarter[q]!, `quarter ${q}`).toBeGreaterThan(0.25);
  }
  // Nothing drawn beyond the shell.
  expect(outside).toBe(0);

  // The box, beside the planet low on the right, draws none of the ring's upper left: the layer is the shape's doing.
  await page.evaluate(() => window.noiseLab!.set('cloud.shape', 'box'));
  const box = await masks(page);
  let ring = 0, boxRing = 0;
  for (let i = 0; i < planet.length; i++) {
    const r = Math.hypot((i % on.width) + 0.5 - c.x, Math.floor(i / on.width) + 0.5 - c.y);
    if (planet[i] || r > top || r < c.radius || (i % on.width) > c.x || Math.floor(i / on.width) > c.y) continue;
    ring += cloud[i]!;
    boxRing += box.cloud[i]!;
  }
  expect(boxRing).toBeLessThan(0.1 * ring);
});

// Beside the planet, between its outline and the base's, a ray crosses the shell twice. Measured
// 0.825 of that ring clouded; 0.62 when the march stopped at the joint length as a distance along
// the ray (cutting the far segment short by the gap below the base), or dropped the far segment.
test('the layer\'s far side: rays that pass below the base beside the planet go on through the far side of the shell', async ({ page }) => {
  await openApp(page, WEATHER);
  const { on, planet, cloud } = await masks(page);
  const c = await outline(page, 1);
  const base = (await outline(page, 1.28)).radius;
  let ring = 0, clouded = 0;
  for (let i = 0; i < planet.length; i++) {
    const r = Math.hypot((i % on.width) + 0.5 - c.x, Math.floor(i / on.width) + 0.5 - c.y);
    if (planet[i] || r < c.radius + 2 || r > base - 2) continue;
    ring++;
    clouded += cloud[i]!;
  }
  expect(ring).toBeGreaterThan(2000);
  // Two crossings of broken cloud (0.59 of the disc's one) cover more than one.
  expect(clouded / ring).toBeGreaterThan(0.75);
});

test('the layer\'s base stays clear of the highest terrain, and the top above its base, whatever the controls say', async ({ page }) => {
  await openApp(page, `${WEATHER}&planet.amplitude=0.5&cloud.layerBase=1.1&cloud.layerTop=1.12`);
  const v = await page.evaluate(() => window.noiseLab!.app.cloud.volume);
  expect(v.shape).toBe('layer');
  if (v.shape !== 'layer') return;
  expect(v.base).toBeCloseTo(1 + 1.05 * 0.5 + 0.02, 6);
  expect(v.top).toBeCloseTo(v.base + 0.03, 6);
  // The noise view unrolls the shell the march uses, not the controls' radii.
  await page.evaluate(() => window.noiseLab!.set('explorer.source', 'cloud'));
  expect(await page.evaluate(() => window.noiseLab!.app.explorer.surfaceRadius)).toBeCloseTo(v.base + 0.015, 6);
  // The controls keep what the user set: lowering the Amplitude brings the shell back down.
  await page.evaluate(() => (window.noiseLab!.set('planet.amplitude', 0.05), window.noiseLab!.set('cloud.layerTop', 1.2)));
  expect(await page.evaluate(() => window.noiseLab!.app.cloud.volume)).toEqual({ shape: 'layer', base: 1.1, top: 1.2 });
  expect(await page.evaluate(() => window.noiseLab!.params.cloud.layerBase)).toBe(1.1);
});

test('the layer\'s rays march steps by their length in the shell: a quarter of the level\'s across its thin middle, all of them along the limb', async ({ page }) => {
  // Planet off and a faint cloud: no ray meets the ground or stops for opacity.
  await openApp(page, `${WEATHER}&planet.enabled=false&cloud.density=0.5&cloud.quality=high`);
  const c = await outline(page, 1);
  const { steps, width, height, data } = await page.evaluate(async () => {
    const { app } = window.noiseLab!;
    const material = app.cloud.mesh.material;
    material.defines.MARCH_STATS = '';
    material.needsUpdate = true;
    await window.noiseLab!.renderAt(2);
    const t = app.readCloudTarget();
    return { steps: app.cloud.uniforms.uSteps.value as number, width: t.width, height: t.height, data: Array.from(t.data) };
  });
  // The march's target is half the canvas (320×200 here), drawn from the bottom.
  const k = width / 320, cx = c.x * k, cy = (200 - c.y) * (height / 200);
  let middle = 0, most = 0, least = Infinity, deepest = 0;
  for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) {
    const marched = data[(y * width + x) * 4]!;
    deepest = Math.max(deepest, marched);
    if (Math.hypot(x + 0.5 - cx, y + 0.5 - cy) > 0.3 * c.radius * k) continue;
    middle++;
    most = Math.max(most, marched);
    least = Math.min(least, marched);
  }
  console.log(`layer steps: ${least} to ${most} of ${steps} across the middle (${middle} rays), ${deepest} somewhere`);
  expect(steps).toBeGreaterThan(32);
  expect(middle).toBeGreaterThan(50);
  // Across the middle, twice 0.1 of shell against the limb's chord of 1.03: the floor, a quarter
  // (16 of 64), and 64 somewhere. Fixed steps march 32 there.
  expect(most).toBeLessThanOrEqual(Math.ceil(steps / 4) + 1);
  // The floor holds on every ray there: none marches fewer (a floor of 4 would leave 13).
  expect(least).toBeGreaterThanOrEqual(Math.floor(steps / 4));
  expect(deepest).toBeGreaterThanOrEqual(steps - 1);
});

test('another seed moves the layer\'s clouds: over 35% of its silhouette changes', async ({ page }) => {
  await openApp(page, `${WEATHER}&planet.enabled=false`);
  const silhouette = async (seed: number) => {
    const on = await frame(page, { 'cloud.seed': seed, 'cloud.enabled': true });
    return differenceMask(on, await frame(page, { 'cloud.enabled': false }), 25);
  };
  const a = await silhouette(0), b = await silhouette(7);
  expect(silhouetteChange(a, b)).toBeGreaterThan(0.35);
  expect(count(b)).toBeGreaterThan(0.5 * count(a));
  expect(silhouetteChange(a, await silhouette(0))).toBe(0);
});

test('the layer\'s shadow: ground under cloud toward the sun is darker with it on, never brighter, and moves with the sun; the ground under a gap is unchanged', async ({ page }) => {
  await openApp(page, WEATHER);
  const shadowed = async (azimuth: number, elevation: number) => {
    const on = await frame(page, { 'light.azimuth': azimuth, 'light.elevation': elevation, 'cloud.enabled': true });
    const cover = await cloudCover(page, on.width, on.height);
    const off = await frame(page, { 'cloud.enabled': false });
    const space = await frame(page, { 'planet.enabled': false });
    await page.evaluate(() => (window.noiseLab!.set('planet.enabled', true), window.noiseLab!.set('cloud.enabled', true)));
    const planet = differenceMask(off, space, 4);
    const darker: number[] = [], unchanged: number[] = [];
    let brighter = 0, clear = 0;
    for (let i = 0; i < planet.length; i++) {
      if (!planet[i] || cover[i]! > 0) continue;
      clear++;
      const d = lumaAt(on, i) - lumaAt(off, i);
      if (d < -4) darker.push(i);
      if (Math.abs(d) <= 3) unchanged.push(i);
      if (d > 1) brighter++;
    }
    return { darker, unchanged, brighter, clear, cover, width: on.width };
  };
  // The default sun, to the right and a little toward the camera: shadows beside the clouds.
  const a = await shadowed(8.5, 19.1);
  expect(a.clear).toBeGreaterThan(1000);
  // Measured 777 of 3130 (25%); a map marching the shell's whole diameter in its 12 steps steps
  // over the thin shell and darkens 13%.
  expect(a.darker.length).toBeGreaterThan(0.18 * a.clear);
  expect(a.brighter).toBe(0);
  // Another sun throws them elsewhere: mostly other pixels.
  const b = await shadowed(60, 30);
  console.log(`layer shadow: ${a.darker.length} of ${a.clear} clear ground pixels darkened, then ${b.darker.length} of ${b.clear}`);
  // Measured 1231 of 3259 (38%); the whole diameter's map, 21%.
  expect(b.darker.length).toBeGreaterThan(0.28 * b.clear);
  expect(b.brighter).toBe(0);
  const first = new Set(a.darker);
  expect(b.darker.filter((i) => !first.has(i)).length).toBeGreaterThan(0.4 * b.darker.length);

  // The sun behind the camera: it sees the ground through the same gaps the camera does, so clear
  // ground well inside a gap (3 px from any cloud, near the disc's centre) is lit as with the layer off.
  const g = await shadowed(90, 5.4);
  const c = await outline(page, 1);
  const unchanged = new Set(g.unchanged);
  const height = g.cover.length / g.width;
  const gaps: number[] = [];
  for (const i of [...g.darker, ...g.unchanged]) {
    const x = i % g.width, y = Math.floor(i / g.width);
    if (Math.hypot(x - c.x, y - c.y) > 0.6 * c.radius) continue;
    let near = false;
    for (let dy = -3; dy <= 3 && !near; dy++) for (let dx = -3; dx <= 3; dx++) if (g.cover[Math.min(height - 1, Math.max(0, y + dy)) * g.width + Math.min(g.width - 1, Math.max(0, x + dx))]! > 0) near = true;
    if (!near) gaps.push(i);
  }
  expect(gaps.length).toBeGreaterThan(50);
  expect(gaps.filter((i) => unchanged.has(i)).length).toBeGreaterThan(0.95 * gaps.length);
});

test('the planet shades the layer: beyond the terminator it is dark, unless the planet is hidden', async ({ page }) => {
  // The sun from +x: the right half of the disc is day, the left night.
  await openApp(page, `${WEATHER}&light.azimuth=0&light.elevation=0`);
  const c = await outline(page, 1);
  const top = (await outline(page, 1.38)).radius;
  const sides = async () => {
    const on = await frame(page);
    const cover = await cloudCover(page, on.width, on.height);
    const day: number[] = [], night: number[] = [];
    for (let i = 0; i < cover.length; i++) {
      if (cover[i]! < 200) continue;
      const dx = (i % on.width) + 0.5 - c.x;
      if (Math.hypot(dx, Math.floor(i / on.width) + 0.5 - c.y) > top) continue;
      if (dx > 0.35 * top) day.push(lumaAt(on, i));
      if (dx < -0.35 * top) night.push(lumaAt(on, i));
    }
    const mean = (xs: number[]) => xs.reduce((a, b) => a + b, 0) / xs.length;
    expect(day.length).toBeGreaterThan(300);
    expect(night.length).toBeGreaterThan(300);
    return { day: mean(day), night: mean(night) };
  };
  const lit = await sides();
  expect(lit.night).toBeLessThan(0.25 * lit.day);
  // Without the planet nothing shadows the layer: its far side from the sun is lit through it.
  await page.evaluate(() => window.noiseLab!.set('planet.enabled', false));
  const alone = await sides();
  console.log(`layer light: night ${lit.night.toFixed(1)} of day ${lit.day.toFixed(1)}; planet hidden, ${alone.night.toFixed(1)} of ${alone.day.toFixed(1)}`);
  expect(alone.night).toBeGreaterThan(2 * lit.night);
  // As bright as the day side (measured 0.99 of it), not a far side barely lit through it.
  expect(alone.night).toBeGreaterThan(0.85 * alone.day);
});

test('looping time brings the layer back: the frame a loop on is the same, half a loop on it has moved', async ({ page }) => {
  // The spin on: the planet and the layer turn whole turns a loop.
  await openApp(page, '?t=1&preset=Weather&animation.loop=8&cloud.quality=low');
  const a = await frame(page, {}, 1);
  expect(diffFraction(a, await frame(page, {}, 9), 2)).toBeLessThan(0.001);
  expect(diffFraction(a, await frame(page, {}, 5), 8)).toBeGreaterThan(0.05);
});

test('temporal reuse follows the layer\'s turn: its history, turned back with the planet and the flow, is nearer the full march than unturned', async ({ page }) => {
  await openApp(page, `?t=2&preset=Weather&cloud.quality=high`);
  const error = async (turned: boolean) => {
    await page.evaluate((turned) => {
      const resolve = (window.noiseLab!.app.cloud as unknown as { resolve: { material: { defines: Record<string, unknown>; needsUpdate: boolean } } }).resolve.material;
      if (turned) delete resolve.defines.HISTORY_UNTURNED;
      else resolve.defines.HISTORY_UNTURNED = '';
      resolve.needsUpdate = true;
      return window.noiseLab!.renderAt(2);
    }, turned);
    // The loop drawing first (converging the picture, paused), so what is read must be the sequence's last frame, not the loop's.
    await runPaused(page);
    // 24 frames 0.1 s apart, the planet spinning and the weather flowing.
    await page.evaluate(() => window.noiseLab!.renderSequence(2, 0.1, 24));
    const last = await shoot(page);
    const still = await frame(page, {}, 4.3);
    const cloud = differenceMask(still, await frame(page, { 'cloud.enabled': false }, 4.3), 2);
    await page.evaluate(() => window.noiseLab!.set('cloud.enabled', true));
    let sum = 0, n = 0;
    for (let i = 0; i < cloud.length; i++) {
      if (!cloud[i]) continue;
      n++;
      for (let k = 0; k < 3; k++) sum += Math.abs(last.data[i * 4 + k]! - still.data[i * 4 + k]!) / 3;
    }
    // The detail left: steps between neighbours within the cloud, against the full march's.
    const steps = (png: PNG) => {
      let g = 0;
      for (let i = 0; i < cloud.length - png.width; i++) if (cloud[i] && cloud[i + 1] && cloud[i + png.width]) g += Math.abs(lumaAt(png, i) - lumaAt(png, i + 1)) + Math.abs(lumaAt(png, i) - lumaAt(png, i + png.width));
      return g;
    };
    return { error: sum / n, detail: steps(last) / steps(still) };
  };
  const { error: turned, detail } = await error(true), { error: unturned } = await error(false);
  console.log(`layer history: ${turned.toFixed(2)} levels off the full march turned, ${unturned.toFixed(2)} unturned; ${detail.toFixed(3)} of its detail`);
  // An unturned, wrongly turned, or spin-only history (no flow) is over 0.8 of it.
  expect(turned).toBeLessThan(0.8 * unturned);
  // Resampled up to 15 times between marches, the history keeps its detail through the Catmull-Rom
  // read: measured 0.548 of the full march's (bilinear reads blur it to 0.505, and 19.70 levels off).
  expect(detail).toBeGreaterThan(0.53);
});

test('Reference draws the layer too, as the full march: the same clouds as High', async ({ page }) => {
  // Reference marches every pixel 128 steps: about 25 s a frame at this size here.
  test.setTimeout(180_000);
  await page.setViewportSize({ width: 480, height: 270 });
  await openApp(page, `${WEATHER}&planet.enabled=false&cloud.quality=reference`);
  const cloudAt = async (quality: string) => {
    const on = await frame(page, { 'cloud.quality': quality, 'cloud.enabled': true });
    return differenceMask(on, await frame(page, { 'cloud.enabled': false }), 25);
  };
  const reference = await cloudAt('reference');
  const high = await cloudAt('high');
  expect(count(reference)).toBeGreaterThan(3000);
  const change = silhouetteChange(reference, high);
  console.log(`layer: High's silhouette ${change.toFixed(3)} from Reference's`);
  // Another seed moves it by over 0.35 (the seed test above); half resolution and fewer steps, by about 0.15.
  expect(change).toBeLessThan(0.22);
});

test('tiling works for the layer: with a Period its baked noise draws the clouds its computed noise does', async ({ page }) => {
  await openApp(page, `?t=${T}&preset=Weather&view.autoRotate=false&cloud.quality=high&cloud.period=8&planet.enabled=false`);
  const cloudWith = async (noiseSource: string) => {
    const on = await frame(page, { 'cloud.noiseSource': noiseSource, 'cloud.enabled': true });
    expect(await page.evaluate(() => window.noiseLab!.app.cloud.baked)).toBe(noiseSource === 'baked');
    return differenceMask(on, await frame(page, { 'cloud.enabled': false }), 25);
  };
  const baked = await cloudWith('baked'), computed = await cloudWith('procedural');
  expect(count(computed)).toBeGreaterThan(3000);
  // The bake's trilinear texels against the computed noise: a few percent of the silhouette
  // (another seed moves over 35% of it).
  const change = silhouetteChange(baked, computed);
  console.log(`layer, Period 8: baked ${change.toFixed(3)} from computed`);
  expect(change).toBeLessThan(0.12);
  // And the Period is there: another Period is another noise.
  await page.evaluate(() => window.noiseLab!.set('cloud.period', 5));
  expect(silhouetteChange(baked, await cloudWith('baked'))).toBeGreaterThan(0.3);
  // The march reads the bake (cloud.baked only reports the controls): the erosion's texture in its
  // place draws other clouds (measured 17% of the frame); a march that computes its noise draws the same.
  const before = await frame(page, { 'cloud.enabled': true });
  await page.evaluate(async (t) => {
    const u = window.noiseLab!.app.cloud.uniforms;
    (window as unknown as { bake: unknown }).bake = u.uBakedNoise.value;
    u.uBakedNoise.value = u.uBakedErosion.value;
    await window.noiseLab!.renderAt(t);
  }, T);
  const swapped = await shoot(page);
  await page.evaluate(() => (window.noiseLab!.app.cloud.uniforms.uBakedNoise.value = (window as unknown as { bake: never }).bake));
  const moved = diffFraction(before, swapped, 8);
  console.log(`layer, Period 5: ${moved.toFixed(3)} of the frame changed with the bake swapped`);
  expect(moved).toBeGreaterThan(0.05);
});
