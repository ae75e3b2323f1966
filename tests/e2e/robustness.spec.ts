import { expect, test } from '@playwright/test';
import { diffFraction, frameCount, meanLuma, nextFrame, openApp, shoot, watch } from './helpers';

test('without WebGL2 the page says so in words', async ({ page }) => {
  const w = watch(page);
  await page.addInitScript(() => {
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      return type === 'webgl2' ? null : (original as (...a: unknown[]) => unknown).call(this, type, ...rest);
    } as typeof original;
  });
  await page.goto('?t=1');
  await expect(page.getByRole('alert')).toContainText('WebGL2');
  await expect(page.getByRole('alert')).toBeVisible();
  expect(w.errors).toEqual([]);
});

test('the scene survives a context loss and comes back the same', async ({ page }) => {
  await openApp(page, '?t=1');
  const before = await shoot(page);
  await page.evaluate(() => {
    const ext = window.noiseLab!.app.renderer.getContext().getExtension('WEBGL_lose_context')!;
    (window as unknown as { lose: WEBGL_lose_context }).lose = ext;
    ext.loseContext();
  });
  await page.waitForFunction(() => window.noiseLab!.app.renderer.getContext().isContextLost());
  const frame = await frameCount(page);
  await page.evaluate(() => (window as unknown as { lose: WEBGL_lose_context }).lose.restoreContext());
  await nextFrame(page, frame);
  const after = await shoot(page);
  expect(meanLuma(after)).toBeGreaterThan(10);
  expect(diffFraction(before, after)).toBeLessThan(0.01);
});

test('resizing follows the window', async ({ page }) => {
  await openApp(page, '?t=1');
  await page.setViewportSize({ width: 240, height: 150 });
  await page.waitForFunction(() => document.querySelector<HTMLCanvasElement>('#scene')!.width === 240);
  expect(await page.evaluate(() => document.querySelector<HTMLCanvasElement>('#scene')!.height)).toBe(150);
  expect(meanLuma(await shoot(page))).toBeGreaterThan(10);
});

test('the pixel ratio is clamped to 2', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 160, height: 100 }, deviceScaleFactor: 3 });
  const page = await context.newPage();
  await openApp(page, '?t=1&cloud.enabled=false');
  expect(await page.evaluate(() => [window.noiseLab!.app.renderer.getPixelRatio(), document.querySelector<HTMLCanvasElement>('#scene')!.width])).toEqual([2, 320]);
  await context.close();
});
