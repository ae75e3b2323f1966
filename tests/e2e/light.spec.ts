import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { diffFraction, openApp, shoot, toScreen } from './helpers';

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
  const dir = await page.evaluate(() => window.noiseLab!.app.planet.mesh.material.uniforms.uSunDirection!.value.toArray());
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
