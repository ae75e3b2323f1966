import { writeFileSync } from 'node:fs';
import { test } from '@playwright/test';
import { openApp } from './helpers';
test('tmp', async ({ page }) => {
  test.setTimeout(120_000);
  await page.setViewportSize({ width: 640, height: 360 });
  page.on('console', (m) => console.log(m.text()));
  await openApp(page, '?t=2&cloud.enabled=false&planet.detail=160');
  const b64 = await page.evaluate(async () => {
    const blob = await window.noiseLab!.exportPlanet({ detail: 160, colour: 'texture', size: 2048 });
    const url = await new Promise<string>((r) => { const f = new FileReader(); f.onload = () => r(f.result as string); f.readAsDataURL(blob); });
    return url.slice(url.indexOf(',') + 1);
  });
  writeFileSync('test-results/tmp.glb', Buffer.from(b64, 'base64'));
});
