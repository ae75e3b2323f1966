import { expect, test } from '@playwright/test';
import { diffFraction, openApp, shoot } from './helpers';

test('frames at the same frozen time are identical; another time differs', async ({ page }) => {
  await openApp(page, '?t=3');
  const a = await shoot(page);
  await page.evaluate(() => window.noiseLab!.renderAt(3));
  const b = await shoot(page);
  expect(diffFraction(a, b, 0)).toBe(0);
  await page.evaluate(() => window.noiseLab!.renderAt(9));
  const c = await shoot(page);
  expect(diffFraction(a, c)).toBeGreaterThan(0.01);
});

test('the cloud billows over time on its own (planet hidden, nothing rotates)', async ({ page }) => {
  await openApp(page, '?t=0&planet.enabled=false');
  const a = await shoot(page);
  await page.evaluate(() => window.noiseLab!.renderAt(4));
  expect(diffFraction(a, await shoot(page))).toBeGreaterThan(0.01);
});

test('the picture moves when time is not frozen', async ({ page }) => {
  await openApp(page, '?');
  const a = await shoot(page);
  await page.waitForTimeout(1500);
  const b = await shoot(page);
  expect(diffFraction(a, b)).toBeGreaterThan(0.005);
  // Pause holds it still.
  await page.evaluate(() => window.noiseLab!.set('animation.paused', true));
  await page.waitForTimeout(600);
  const c = await shoot(page);
  await page.waitForTimeout(800);
  expect(diffFraction(c, await shoot(page), 0)).toBe(0);
});
