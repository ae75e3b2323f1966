import { expect, test } from '@playwright/test';
import { fbmD } from '../../src/noise/fbm';
import { openApp } from './helpers';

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
