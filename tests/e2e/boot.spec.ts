import { expect, test } from '@playwright/test';
import { hideOverlays, meanLuma, openApp, shoot, watch } from './helpers';

test('boots with no console error, on WebGL2, with every request on the page\'s origin', async ({ page }) => {
  const w = watch(page);
  await openApp(page, '?t=1');
  expect(await page.evaluate(() => window.noiseLab!.app.renderer.getContext() instanceof WebGL2RenderingContext)).toBe(true);
  const favicon = await page.evaluate(async () => {
    const href = document.querySelector<HTMLLinkElement>('link[rel="icon"]')!.href;
    const r = await fetch(href);
    return { ok: r.ok, type: r.headers.get('content-type') ?? '' };
  });
  expect(favicon.ok).toBe(true);
  expect(favicon.type).toContain('svg');
  expect(meanLuma(await shoot(page))).toBeGreaterThan(10);
  expect(w.errors).toEqual([]);
  expect(w.foreignRequests).toEqual([]);
});

test('a frozen frame matches its baseline', async ({ page }) => {
  await openApp(page, '?t=2');
  await hideOverlays(page);
  await expect(page.locator('#scene')).toHaveScreenshot('default-t2.png');
});

test('each palette matches its baseline', async ({ page }) => {
  for (const palette of ['cosine', 'gas giant', 'lunar']) {
    await openApp(page, `?t=2&cloud.enabled=false&planet.palette=${encodeURIComponent(palette)}`);
    await hideOverlays(page);
    await expect(page.locator('#scene')).toHaveScreenshot(`palette-${palette.replace(' ', '-')}.png`);
  }
});

test('bad URL parameters warn, and the page still renders', async ({ page }) => {
  const w = watch(page);
  const warnings: string[] = [];
  page.on('console', (m) => m.type() === 'warning' && warnings.push(m.text()));
  const huge = '9'.repeat(5000);
  await openApp(page, `?t=1&planet.octaves=NaN&planet.persistence=7&cloud.frequency=${huge}&cloud.density=-1e999&planet.palette=<script>&nope=1&view.wireframe=maybe`);
  const p = await page.evaluate(() => window.noiseLab!.params);
  expect(p.planet.octaves).toBe(6); // ignored
  expect(p.planet.persistence).toBe(1); // clamped
  expect(p.planet.palette).toBe('terrain');
  expect(warnings.filter((t) => t.includes('[noise-lab]')).length).toBe(7);
  expect(meanLuma(await shoot(page))).toBeGreaterThan(10);
  expect(w.errors).toEqual([]);
});
