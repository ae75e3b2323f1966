// The cloud benchmark (`npm run bench`): not a test. Opens the built app in headless Chromium and,
// at each size, measures each Quality level two ways against Reference, by SSIM over the cloud's
// screen region:
//   still:    time frozen at T, every pixel marched (the converged picture), median frame time;
//   animated: 24 renderSequence frames from T, dt apart, orbiting 0.5° a frame, as the animation
//             loop draws them (temporal reuse included): the median of the last 12 frame times,
//             and the last frame against Reference drawn still at that frame's time and camera.
// High is measured with baked and with procedural noise; Auto runs live first and the level it
// holds is measured. And each basis's cost per sample, all in one page (src/sampler.ts time()).
// Prints tables and writes bench/results.json and each picture to bench/.
//
//   npm run bench                          SwiftShader (software WebGL2), 640x360 and 1280x720
//   npm run bench -- --sizes 640x360 --frames 10
//   npm run bench -- --gpu                 a real GPU's flags instead of SwiftShader's
//   npm run bench -- --bases-only          the basis costs alone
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
const FRAMES = Math.max(3, Number(arg('frames', 10)));
const WARMUP = 2;
// Reference takes seconds a frame on software: fewer of them, and it varies least.
const REFERENCE_FRAMES = 3;
const T = 2;
// The animated run: 24 frames 0.1 s apart (the 100 ms budget's frame interval), 0.5° a frame.
const SEQUENCE = { frames: 24, dt: 0.1, orbit: 0.5, measured: 12 };
const BASES_ONLY = process.argv.includes('--bases-only');
const BASES = ['perlin', 'value', 'simplex', 'worley', 'gabor'];
const RUNS = [
  { quality: 'high', noise: 'baked' },
  { quality: 'high', noise: 'procedural' },
  { quality: 'medium', noise: 'baked' },
  { quality: 'low', noise: 'baked' },
  { quality: 'auto', noise: 'baked' },
];

const flags = GPU
  ? ['--enable-gpu', '--ignore-gpu-blocklist', '--use-angle=vulkan', '--enable-features=Vulkan', '--disable-vulkan-surface']
  : ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'];
const executablePath = process.env.CHROMIUM_PATH ?? (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);
const median = (xs) => {
  const s = xs.filter(Number.isFinite).sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : null;
};

/** Median wall and GPU ms of `frames` still frames after `warmup`, for the app's current state. */
async function time(page, frames = FRAMES, warmup = WARMUP) {
  const r = await page.evaluate(async (n) => window.noiseLab.app.profile(n), warmup + frames);
  return { wall: median(r.wallMs.slice(warmup)), gpu: r.gpuMs ? median(r.gpuMs.slice(warmup)) : null };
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

const shot = async (page) => PNG.sync.read(await page.locator('#scene').screenshot());

async function still(page, t = T) {
  await page.evaluate((t) => window.noiseLab.renderAt(t), t);
  return shot(page);
}

/** The camera where the animated run ends: the start view turned by all its orbits. */
async function toSequenceEnd(page) {
  await page.evaluate((turn) => (window.noiseLab.app.view.reset(), window.noiseLab.app.view.orbit(turn)), SEQUENCE.orbit * (SEQUENCE.frames - 1));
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

/** Reference's picture at time t from the current camera, and its cloud region. */
async function referencePicture(page, t) {
  const picture = await still(page, t);
  await page.evaluate(() => window.noiseLab.set('cloud.enabled', false));
  const mask = cloudMask(picture, await still(page, t));
  await page.evaluate(() => window.noiseLab.set('cloud.enabled', true));
  return { picture, mask, pixels: mask.reduce((a, b) => a + b, 0) };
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

/**
 * Each basis's GPU cost per sample, in ns: one octave of it through the sampler's shader, timed at
 * 1 and 5 evaluations a point; the slope leaves out the fixed costs. Seven rounds over all the
 * bases in turn, so a disturbance spreads over all of them, and the median of each. It waits for
 * the analysis worker's first job, which would share the CPU.
 */
async function basisCosts(page) {
  await page.waitForFunction(() => document.querySelector('#analysis')?.dataset.shown !== undefined, null, { timeout: 120_000 });
  return page.evaluate((bases) => {
    const sampler = window.noiseLab.app.sampler;
    const count = 1 << 15, lo = 1, hi = 5;
    const seen = Object.fromEntries(bases.map((b) => [b, []]));
    for (const basis of bases) sampler.time('fbm', { basis, octaves: 1 }, count, hi);
    for (let round = 0; round < 7; round++) {
      for (const basis of bases) {
        const a = sampler.time('fbm', { basis, octaves: 1 }, count, lo);
        const b = sampler.time('fbm', { basis, octaves: 1 }, count, hi);
        seen[basis].push(((b - a) / ((hi - lo) * count)) * 1e6);
      }
    }
    return bases.map((basis) => ({ basis, nsPerSample: seen[basis].sort((x, y) => x - y)[3], spread: [seen[basis][0], seen[basis][6]] }));
  }, BASES);
}

async function open(page, base, query) {
  await page.goto(`${base}?${query}`, { waitUntil: 'domcontentloaded', timeout: 600_000 });
  await page.waitForFunction(() => Number(document.querySelector('#scene')?.dataset.frame) > 0, null, { timeout: 600_000 });
  await clearOverlays(page);
}

const server = await preview({ preview: { port: 0, host: '127.0.0.1' } });
const base = server.resolvedUrls.local[0];
const browser = await chromium.launch({ executablePath, args: [...flags, '--disable-background-networking'] });
const results = { date: new Date().toISOString(), machine: `${os.cpus().length} × ${os.cpus()[0]?.model ?? 'CPU'}, ${Math.round(os.totalmem() / 2 ** 30)} GiB`, browser: browser.version(), flags, frames: FRAMES, warmup: WARMUP, referenceFrames: REFERENCE_FRAMES, t: T, sequence: SEQUENCE, reference: [], runs: [] };
try {
  mkdirSync('bench', { recursive: true });
  for (const [width, height] of SIZES) {
    const size = `${width}x${height}`;
    const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
    page.setDefaultTimeout(1_800_000);
    page.on('console', (m) => m.type() === 'error' && console.error(`  console: ${m.text()}`));
    const t0 = Date.now();
    if (!results.bases) {
      await open(page, base, `t=${T}&cloud.enabled=false&planet.enabled=false`);
      results.renderer ??= await page.evaluate(() => window.noiseLab.app.rendererName());
      results.bases = await basisCosts(page);
      const perlin = results.bases[0].nsPerSample;
      for (const b of results.bases) console.log(`basis ${b.basis.padEnd(8)} ${b.nsPerSample.toFixed(1)} ns a sample, ${(b.nsPerSample / perlin).toFixed(2)} × Perlin`);
      if (BASES_ONLY) break;
    }

    // Reference: the still and the animated run's last frame, and its own cost.
    await open(page, base, `t=${T}&cloud.quality=reference`);
    results.renderer ??= await page.evaluate(() => window.noiseLab.app.rendererName());
    const ref = await referencePicture(page, T);
    const refFrame = await time(page, REFERENCE_FRAMES, 1);
    await page.evaluate(() => window.noiseLab.set('planet.enabled', false));
    const refCloud = await time(page, REFERENCE_FRAMES, 1);
    await page.evaluate(() => (window.noiseLab.set('planet.enabled', true), window.noiseLab.set('cloud.enabled', false)));
    const refPlanet = await time(page, REFERENCE_FRAMES, 1);
    await page.evaluate(() => window.noiseLab.set('cloud.enabled', true));
    const tEnd = T + SEQUENCE.dt * (SEQUENCE.frames - 1);
    await toSequenceEnd(page);
    const refEnd = await referencePicture(page, tEnd);
    writeFileSync(`bench/${size}-reference.png`, PNG.sync.write(ref.picture));
    writeFileSync(`bench/${size}-reference-animated.png`, PNG.sync.write(refEnd.picture));
    results.reference.push({ size, frameMs: refFrame.wall, cloudMs: refCloud.wall, planetMs: refPlanet.wall, gpu: { frameMs: refFrame.gpu, cloudMs: refCloud.gpu, planetMs: refPlanet.gpu }, cloudPixels: ref.pixels, animatedCloudPixels: refEnd.pixels });
    console.log(`${size} reference: frame ${refFrame.wall.toFixed(0)} ms, cloud ${refCloud.wall.toFixed(0)} ms, planet ${refPlanet.wall.toFixed(1)} ms  [${((Date.now() - t0) / 1000).toFixed(0)} s]`);

    for (const { quality, noise } of RUNS) {
      const t1 = Date.now();
      let levelsSeen = null;
      if (quality === 'auto') {
        // Auto adapts only while time runs: watch it live for 12 s, then freeze; it holds its level.
        await open(page, base, `cloud.quality=auto&cloud.noiseSource=${noise}`);
        levelsSeen = await page.evaluate(async () => {
          const seen = [];
          for (let i = 0; i < 24; i++) {
            seen.push(window.noiseLab.app.level);
            await new Promise((r) => setTimeout(r, 500));
          }
          return seen;
        });
        await page.evaluate((t) => (window.noiseLab.app.view.reset(), window.noiseLab.renderAt(t)), T);
      } else {
        await open(page, base, `t=${T}&cloud.quality=${quality}&cloud.noiseSource=${noise}`);
      }
      const { level, bake, baked } = await page.evaluate(() => ({ level: window.noiseLab.app.level, bake: window.noiseLab.app.cloud.lastBake, baked: window.noiseLab.app.cloud.baked }));

      const frame = await time(page);
      const picture = await still(page);
      await page.evaluate(() => window.noiseLab.set('planet.enabled', false));
      const cloud = await time(page);
      await page.evaluate(() => (window.noiseLab.set('planet.enabled', true), window.noiseLab.set('cloud.enabled', false)));
      const planet = await time(page);
      await page.evaluate(() => window.noiseLab.set('cloud.enabled', true));

      // Animated, from the converged still at T and the start view.
      const sequenceMs = await page.evaluate(async ({ t, s }) => {
        window.noiseLab.app.view.reset();
        await window.noiseLab.renderAt(t);
        return window.noiseLab.app.renderSequence(t, s.dt, s.frames, { orbit: s.orbit });
      }, { t: T, s: SEQUENCE });
      const last = await shot(page);

      const name = `${size}-${quality}${noise === 'procedural' ? '-procedural' : ''}`;
      writeFileSync(`bench/${name}.png`, PNG.sync.write(picture));
      writeFileSync(`bench/${name}-animated.png`, PNG.sync.write(last));
      const run = {
        size, quality, noise: baked ? 'baked' : 'procedural', level, levelsSeen,
        still: { frameMs: frame.wall, cloudMs: cloud.wall, planetMs: planet.wall, gpu: { frameMs: frame.gpu, cloudMs: cloud.gpu, planetMs: planet.gpu }, ssim: maskedSsim(picture, ref.picture, ref.mask) },
        animated: { frameMs: median(sequenceMs.slice(-SEQUENCE.measured)), wallMs: sequenceMs, ssim: maskedSsim(last, refEnd.picture, refEnd.mask) },
        bake: baked ? bake : null,
      };
      results.runs.push(run);
      console.log(`${size} ${quality.padEnd(6)} ${run.noise.padEnd(10)} (${level}) still ${run.still.frameMs.toFixed(0)} ms SSIM ${run.still.ssim.toFixed(4)}; animated ${run.animated.frameMs.toFixed(1)} ms SSIM ${run.animated.ssim.toFixed(4)}${bake && baked ? `; bake ${bake.ms.toFixed(0)} ms` : ''}  [${((Date.now() - t1) / 1000).toFixed(0)} s]`);
    }
    await page.close();
  }
} finally {
  await browser.close();
  await server.close();
}

const out = arg('out', 'bench/results.json');
writeFileSync(out, JSON.stringify(results, null, 2) + '\n');

const pad = (s, n) => String(s).padStart(n);
console.log(`\nRenderer: ${results.renderer}\nMachine: ${results.machine}; Chromium ${results.browser}`);
console.log('\nsize      quality  noise       level    still ms  SSIM    animated ms  SSIM    bake ms');
for (const r of results.runs) {
  console.log(`${r.size.padEnd(9)} ${r.quality.padEnd(8)} ${r.noise.padEnd(11)} ${r.level.padEnd(8)} ${pad(r.still.frameMs.toFixed(0), 8)}  ${r.still.ssim.toFixed(4)} ${pad(r.animated.frameMs.toFixed(1), 11)}  ${r.animated.ssim.toFixed(4)} ${pad(r.bake ? r.bake.ms.toFixed(0) : '', 8)}`);
}
console.log(`\nwrote ${out}`);
