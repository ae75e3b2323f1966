// The cloud benchmark (`npm run bench`): not a test. Opens the built app in headless Chromium,
// times each Quality level at each size with time frozen, compares each level's picture with
// Reference's by SSIM over the cloud's screen region, prints a table and writes bench/results.json.
//
//   npm run bench                          SwiftShader (software WebGL2), 640x360 and 1280x720
//   npm run bench -- --sizes 640x360 --frames 10
//   npm run bench -- --gpu                 a real GPU's flags instead of SwiftShader's
import { chromium } from '@playwright/test';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import { PNG } from 'pngjs';
import ssimModule from 'ssim.js';
import { preview } from 'vite';

const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const ssim = ssimModule.ssim ?? ssimModule.default ?? ssimModule;
const GPU = process.argv.includes('--gpu');
const SIZES = arg('sizes', '640x360,1280x720').split(',').map((s) => s.split('x').map(Number));
const FRAMES = Math.max(10, Number(arg('frames', 10)));
const WARMUP = 2;
// SSIM is measured against the first level: Reference, unless a quick run asks for others.
const LEVELS = arg('levels', 'reference,high,medium,low,auto').split(',');
const T = 2;

const flags = GPU
  ? ['--enable-gpu', '--ignore-gpu-blocklist', '--use-angle=vulkan', '--enable-features=Vulkan', '--disable-vulkan-surface']
  : ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'];
const executablePath = process.env.CHROMIUM_PATH ?? (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);
const median = (xs) => {
  const s = xs.filter(Number.isFinite).sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : null;
};

/** Median wall and GPU ms of FRAMES frames after WARMUP, for the app's current state. */
async function time(page) {
  const r = await page.evaluate(async (n) => window.noiseLab.app.profile(n), WARMUP + FRAMES);
  return { wall: median(r.wallMs.slice(WARMUP)), gpu: r.gpuMs ? median(r.gpuMs.slice(WARMUP)) : null };
}

/**
 * Put the panel and the analysis overlay away, as H does, so the scene is framed in the whole
 * canvas and every measured picture is the scene alone. Through CSSOM: the page's CSP blocks the
 * inline style Playwright's `style` option injects.
 */
async function clearOverlays(page) {
  await page.evaluate(async () => {
    window.noiseLab.gui.hide();
    document.querySelectorAll('#analysis, #stats').forEach((el) => (el.style.display = 'none'));
    // The framing follows on the next resize observation.
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  });
}

async function picture(page) {
  await page.evaluate((t) => window.noiseLab.renderAt(t), T);
  return PNG.sync.read(await page.locator('#scene').screenshot());
}

/** Pixels where the frame with the cloud differs from the one without it. */
function cloudMask(withCloud, without) {
  const mask = new Uint8Array(withCloud.width * withCloud.height);
  for (let i = 0; i < mask.length; i++) {
    const d = Math.max(...[0, 1, 2].map((c) => Math.abs(withCloud.data[i * 4 + c] - without.data[i * 4 + c])));
    mask[i] = d > 2 ? 1 : 0;
  }
  return mask;
}

/** Mean SSIM over the windows centred in the mask. */
function maskedSsim(a, b, mask) {
  const img = (p) => ({ data: new Uint8ClampedArray(p.data), width: p.width, height: p.height });
  const { ssim_map: map } = ssim(img(a), img(b), { ssim: 'original', downsample: false });
  const offX = (a.width - map.width) / 2, offY = (a.height - map.height) / 2;
  let sum = 0, n = 0;
  for (let y = 0; y < map.height; y++) {
    for (let x = 0; x < map.width; x++) {
      if (!mask[Math.round(y + offY) * a.width + Math.round(x + offX)]) continue;
      sum += map.data[y * map.width + x];
      n++;
    }
  }
  return n ? sum / n : null;
}

const server = await preview({ preview: { port: 0, host: '127.0.0.1' } });
const base = server.resolvedUrls.local[0];
const browser = await chromium.launch({ executablePath, args: [...flags, '--disable-background-networking'] });
const results = { date: new Date().toISOString(), machine: `${os.cpus().length} × ${os.cpus()[0]?.model ?? 'CPU'}, ${Math.round(os.totalmem() / 2 ** 30)} GiB`, browser: browser.version(), flags, frames: FRAMES, warmup: WARMUP, runs: [] };
try {
  for (const [width, height] of SIZES) {
    const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
    page.setDefaultTimeout(600_000);
    page.on('console', (m) => m.type() === 'error' && console.error(`  console: ${m.text()}`));
    let reference = null, mask = null;
    for (const quality of LEVELS) {
      const t0 = Date.now();
      if (quality === 'auto') {
        // Auto adapts only while time runs: let it settle live, then freeze; it holds its level.
        await page.goto(`${base}?cloud.quality=auto`, { waitUntil: 'domcontentloaded', timeout: 600_000 });
        await page.waitForFunction(() => Number(document.querySelector('#scene')?.dataset.frame) > 0, null, { timeout: 600_000 });
        await page.waitForTimeout(8000);
        await page.evaluate((t) => window.noiseLab.renderAt(t), T);
      } else {
        await page.goto(`${base}?t=${T}&cloud.quality=${quality}`, { waitUntil: 'domcontentloaded', timeout: 600_000 });
        await page.waitForFunction(() => Number(document.querySelector('#scene')?.dataset.frame) > 0, null, { timeout: 600_000 });
      }
      await clearOverlays(page);
      const level = await page.evaluate(() => window.noiseLab.app.level);
      const renderer = await page.evaluate(() => window.noiseLab.app.rendererName());
      const frame = await time(page);
      const shot = await picture(page);
      await page.evaluate(() => window.noiseLab.set('planet.enabled', false));
      const cloud = await time(page);
      await page.evaluate(() => (window.noiseLab.set('planet.enabled', true), window.noiseLab.set('cloud.enabled', false)));
      const planet = await time(page);
      if (quality === LEVELS[0]) {
        mask = cloudMask(shot, await picture(page));
        reference = shot;
        mkdirSync('bench', { recursive: true });
      }
      writeFileSync(`bench/${width}x${height}-${quality}.png`, PNG.sync.write(shot));
      const similarity = reference ? maskedSsim(shot, reference, mask) : null;
      const run = { size: `${width}x${height}`, quality, level, renderer, frameMs: frame.wall, cloudMs: cloud.wall, planetMs: planet.wall, gpu: { frameMs: frame.gpu, cloudMs: cloud.gpu, planetMs: planet.gpu }, ssim: similarity, cloudPixels: mask ? mask.reduce((a, b) => a + b, 0) : null };
      results.runs.push(run);
      console.log(`${run.size} ${quality.padEnd(9)} (${level}) frame ${run.frameMs.toFixed(1)} ms, cloud ${run.cloudMs.toFixed(1)} ms, planet ${run.planetMs.toFixed(1)} ms, SSIM ${similarity?.toFixed(4)}  [${((Date.now() - t0) / 1000).toFixed(0)} s]`);
    }
    await page.close();
  }
} finally {
  await browser.close();
  await server.close();
}

for (const size of new Set(results.runs.map((r) => r.size))) {
  const ref = results.runs.find((r) => r.size === size && r.quality === LEVELS[0]);
  for (const r of results.runs.filter((x) => x.size === size)) r.cloudSpeedup = ref ? ref.cloudMs / r.cloudMs : null;
}
results.renderer = results.runs[0]?.renderer;
mkdirSync('bench', { recursive: true });
const out = arg('out', 'bench/results.json');
writeFileSync(out, JSON.stringify(results, null, 2) + '\n');

const pad = (s, n) => String(s).padStart(n);
console.log(`\nRenderer: ${results.renderer}\nMachine: ${results.machine}; Chromium ${results.browser}; median of ${FRAMES} frames after ${WARMUP} warm-up\n`);
console.log('size      quality    level      frame ms  cloud ms  planet ms  cloud speed-up  SSIM (cloud region)');
for (const r of results.runs) {
  console.log(`${r.size.padEnd(9)} ${r.quality.padEnd(10)} ${r.level.padEnd(9)} ${pad(r.frameMs.toFixed(1), 9)} ${pad(r.cloudMs.toFixed(1), 9)} ${pad(r.planetMs.toFixed(1), 10)} ${pad(r.cloudSpeedup ? r.cloudSpeedup.toFixed(1) + '×' : '', 15)} ${pad(r.ssim === null ? '' : r.ssim.toFixed(4), 10)}`);
}
console.log(`\nwrote ${out}`);
