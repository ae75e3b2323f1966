// Render the built app headless and save a PNG: `npm run screenshot -- "?t=2" docs/screenshot.png 800 450`.
// Serves dist/ with vite preview itself, so run `npm run build` first (the npm script does).
import { chromium } from '@playwright/test';
import { preview } from 'vite';
import { executablePath, flags } from './bench/browser.mjs';

const [query = '?t=2', out = 'docs/screenshot.png', width = '800', height = '450'] = process.argv.slice(2);
const server = await preview({ preview: { port: 0, host: '127.0.0.1' } });
const base = server.resolvedUrls.local[0];
const browser = await chromium.launch({ executablePath, args: [...flags, '--disable-background-networking'] });
try {
  const page = await browser.newPage({ viewport: { width: Number(width), height: Number(height) } });
  page.on('console', (m) => m.type() === 'error' && console.error(m.text()));
  await page.goto(base + query);
  await page.waitForFunction(() => Number(document.querySelector('#scene')?.dataset.frame) > 0, null, {
    timeout: 60_000,
  });
  await page.waitForFunction(
    () => !document.querySelector('#analysis') || document.querySelector('#analysis').dataset.shown,
    null,
    { timeout: 30_000 },
  );
  // The panel put away as H does, and the analysis overlay, so the scene is framed without them (SHOW_GUI=1 keeps both).
  if (!process.env.SHOW_GUI) {
    await page.evaluate(async () => {
      window.noiseLab.gui.hide();
      // The analysis overlay too: a picture of the scene is the scene alone.
      document.querySelectorAll('#analysis').forEach((el) => (el.style.visibility = 'hidden'));
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      await window.noiseLab.renderAt(window.noiseLab.app.frozenTime ?? 0);
    });
  }
  await page.screenshot({ path: out });
  console.log(`wrote ${out}`);
} finally {
  await browser.close();
  await server.close();
}
