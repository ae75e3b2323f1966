import { expect, test } from '@playwright/test';
import type { PNG } from 'pngjs';
import { fbmD } from '../../src/noise/fbm';
import { openApp, shoot } from './helpers';

test('at Detail 128 every vertex gets the full fBm and its analytic gradient', async ({ page }) => {
  await openApp(page, '?t=1&cloud.enabled=false&planet.detail=128&planet.octaves=8');
  const got = await page.evaluate(() => {
    const { app } = window.noiseLab!;
    const geometry = app.planet.mesh.geometry;
    const position = geometry.getAttribute('position');
    const count = position.count;
    const picks = Array.from({ length: 64 }, (_, k) => Math.floor((k * count) / 64) + (k % 7));
    const baked = app.planet.readHeights(app.renderer, picks);
    return { count, triangles: geometry.index!.count / 3, baked, positions: picks.map((i) => [position.getX(i), position.getY(i), position.getZ(i)]) };
  });
  expect(got.triangles).toBe(20 * 129 * 129);
  expect(got.baked).not.toBeNull();
  const s = { octaves: 8, persistence: 0.5, lacunarity: 2, frequency: 1.4 };
  let worst = 0;
  got.positions.forEach(([x, y, z], k) => {
    const r = Math.hypot(x!, y!, z!);
    const ref = fbmD(x! / r, y! / r, z! / r, s);
    got.baked![k]!.forEach((v, a) => (worst = Math.max(worst, Math.abs(v - ref[a]!) / (a === 0 ? 1 : 10))));
  });
  // Height to 1e-4, and the gradient (which runs to tens) to 1e-3.
  expect(worst).toBeLessThan(1e-4);
});

test('the planet hides the cloud behind it, and the cloud veils the planet in front of it', async ({ page }) => {
  const frame = async (query: string) => {
    await openApp(page, `?t=2&cloud.quality=high&${query}`);
    return shoot(page);
  };
  const both = await frame('');
  const planet = await frame('cloud.enabled=false');
  const cloud = await frame('planet.enabled=false');
  const empty = await frame('cloud.enabled=false&planet.enabled=false');
  const differs = (a: PNG, b: PNG, i: number, tol: number) => [0, 1, 2].some((c) => Math.abs(a.data[i * 4 + c]! - b.data[i * 4 + c]!) > tol);
  let overlap = 0, hidden = 0, veiled = 0;
  for (let i = 0; i < both.width * both.height; i++) {
    if (!differs(cloud, empty, i, 8) || !differs(planet, empty, i, 8)) continue;
    overlap++;
    if (!differs(both, planet, i, 2)) hidden++;
    else if (differs(both, planet, i, 12)) veiled++;
  }
  // Where cloud and planet share pixels, some show only the planet (the cloud is behind it) and
  // some show the planet through the cloud (the cloud is in front).
  expect(overlap).toBeGreaterThan(1000);
  expect(hidden / overlap).toBeGreaterThan(0.1);
  expect(veiled / overlap).toBeGreaterThan(0.1);
});
