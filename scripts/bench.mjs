// The cloud benchmark (`npm run bench`): not a test. Opens the built app in headless Chromium and,
// at each size, measures each Quality level two ways against Reference, by SSIM over the cloud's
// screen region:
//   still:    time frozen at T, every pixel marched (the converged picture), median frame time;
//   animated: 24 renderSequence frames from T, dt apart, orbiting 0.5° a frame, as the animation
//             loop draws them (temporal reuse included): the median of the last 12 frame times,
//             and the last frame against Reference drawn still at that frame's time and camera.
// High is measured with baked and with procedural noise; Auto runs live first and the level it
// holds is measured. Low, Medium and High also run the animated sequence with the planet off at
// each of MOTION_DTS (motion); High also orbits with time paused, then stops (paused). The look
// (planet off, High, still at T): how far the silhouette moves with seed, basis and octaves, the
// edge, the light from three suns, powder, and each preset's clipping (cloud-metrics.mjs). And each
// basis's cost per sample, all in one page (src/sampler.ts time()). The cloud layer (Weather): High
// and Low still and animated against its own Reference, and at 640x360 what its SSIM targets
// would take (LAYER_CEILINGS).
// Prints tables, writes bench/results.json and each picture to bench/, and rewrites README.md's
// tables between its <!-- bench:NAME --> and <!-- /bench:NAME --> markers.
//
//   npm run bench                          SwiftShader (software WebGL2), 640x360 and 1280x720
//   npm run bench -- --sizes 640x360 --frames 10
//   npm run bench -- --gpu                 a real GPU's flags instead of SwiftShader's
//   npm run bench -- --bases-only          the basis costs alone
//   npm run bench -- --layer-only          the cloud layer's runs alone
//   npm run bench -- --load-only           the first load alone: chunk sizes, the first frame
//   npm run bench -- --no-readme           leave README.md as it is
//   node scripts/bench.mjs --readme-from bench/results.json   only rewrite README.md's tables
//   node scripts/bench.mjs --sizes 320x180 --frames 3 --runs high,low --no-bases --out /tmp/b.json --pictures /tmp/b --no-readme
import { chromium } from '@playwright/test';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import { PNG } from 'pngjs';
import ssimModule from 'ssim.js';
import { preview } from 'vite';
import { executablePath, flags } from './bench/browser.mjs';
import { loadTable, measureLoad, writeLoad } from './bench/load.mjs';
import { clippedShare, count, differingPixels, edgeWidth, flipRows, lightRatios, meanAbsDifference, opacityMask, rimOverCore, silhouetteChange } from './cloud-metrics.mjs';

const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const ssim = ssimModule.ssim ?? ssimModule.default ?? ssimModule;
const SIZES = arg('sizes', '640x360,1280x720').split(',').map((s) => s.split('x').map(Number));
const FRAMES = Math.max(3, Number(arg('frames', 10)));
const WARMUP = 2;
// Reference takes 30 s to 2 min a frame on software: one, after the picture it has just drawn
// (which warms it up), and it varies least.
const REFERENCE_FRAMES = 1;
const T = 2;
// The animated run: 24 frames 0.1 s apart (the 100 ms budget's frame interval), 0.5° a frame.
const SEQUENCE = { frames: 24, dt: 0.1, orbit: 0.5, measured: 12 };
const BASES_ONLY = process.argv.includes('--bases-only');
// `--layer-only`: the cloud layer's runs alone.
const LAYER_ONLY = process.argv.includes('--layer-only');
const NO_BASES = process.argv.includes('--no-bases');
// `--load-only`: the first load alone (scripts/bench/load.mjs): chunk sizes and the first frame.
const LOAD_ONLY = process.argv.includes('--load-only');
const NO_README = process.argv.includes('--no-readme');
const README_FROM = arg('readme-from', null);
const PICTURES = arg('pictures', 'bench');
const BASES = ['perlin', 'value', 'simplex', 'worley', 'gabor'];
const RUNS = [
  { quality: 'high', noise: 'baked' },
  { quality: 'high', noise: 'procedural' },
  { quality: 'medium', noise: 'baked' },
  { quality: 'low', noise: 'baked' },
  { quality: 'auto', noise: 'baked' },
];
const runName = ({ quality, noise }) => `${quality}${noise === 'procedural' ? '-procedural' : ''}`;
// `--runs high,low`: only these (by runName), for a short run.
const ONLY = arg('runs', null)?.split(',');
const RUN_LIST = RUNS.filter((r) => !ONLY || ONLY.includes(runName(r)));

// The cloud layer: the Weather preset, measured at these levels against its own Reference.
const LAYER_QUERY = 'preset=Weather';
const LAYER_LEVELS = ['high', 'low'];
// What the layer's SSIM targets would take, at the sizes they are set for: runs beside the levels,
// each measured as they are (still, and animated where `animated`). `scale` resizes the cloud
// target after opening (the app's levels are all at half resolution but Reference).
const LAYER_CEILINGS = [
  { key: 'high-computed', name: 'High, computed noise', query: 'cloud.quality=high&cloud.noiseSource=procedural', animated: true },
  { key: 'high-no-reuse', name: 'High, every pixel marched every frame (no temporal reuse)', query: 'cloud.quality=high&cloud.temporal=false', animated: true, still: false },
  { key: 'reference-half', name: 'Reference at half resolution', query: 'cloud.quality=reference', scale: 0.5 },
  { key: 'high-full-computed', name: 'High at full resolution, computed noise', query: 'cloud.quality=high&cloud.noiseSource=procedural', scale: 1 },
];
// Motion, planet off: the animated run at each frame interval, for these baked levels. Each
// interval costs one Reference frame a size (about 45 s at 1280x720 on 2 cores).
const MOTION_LEVELS = ['low', 'medium', 'high'];
const MOTION_DTS = [0.1, 0.2];
// Paused: time frozen while the camera orbits, then 16 frames with it stopped (a full 4×4 cycle).
const PAUSED = { frames: 24, orbit: 0.5, measured: 12, stopped: 16 };
// The look: still frames at T, planet off, High. A pixel is cloud where it differs by more than
// OPACITY_LEVEL (0–255) from the frame without it.
const LOOK_QUERY = `t=${T}&planet.enabled=false&cloud.quality=high`;
const OPACITY_LEVEL = 25;
const SILHOUETTES = [
  { key: 'seed', a: {}, b: { 'cloud.seed': 7 } },
  { key: 'basis', a: { 'cloud.basis': 'perlin' }, b: { 'cloud.basis': 'worley' } },
  { key: 'octaves', a: { 'cloud.octaves': 2 }, b: { 'cloud.octaves': 6 } },
];
// Behind: within 15° of the view from the start camera to the box centre (the angle is printed).
const SUNS = [
  { key: 'side', azimuth: 0, elevation: 5 },
  { key: 'high', azimuth: 0, elevation: 80 },
  { key: 'behind', azimuth: 285, elevation: -3, within: 15 },
];
// src/app.ts's CLOUD_BOX, where the page does not say.
const CLOUD_CENTRE = [0.85, -0.15, 0.55];

const sizeName = (size) => size.replace('x', '×');
// Issue 16's targets; `at`: at those sizes only.
const ISSUE_SIZES = ['640x360', '1280x720'];
const goal = (op, value, { at = null, text = `${op} ${value}` } = {}) => ({ op, value, at, text: at ? `${text} at ${at.map(sizeName).join(' and ')}` : text });
const MET = { '≥': (v, t) => v >= t, '≤': (v, t) => v <= t, '<': (v, t) => v < t, '=': (v, t) => v === t };
// Issue 19's targets for the layer, at 640×360.
const LAYER_TARGETS = {
  stillSsim: goal('≥', 0.97, { at: ['640x360'] }),
  animatedSsim: goal('≥', 0.95, { at: ['640x360'] }),
  animatedMs: goal('≤', 100, { at: ['640x360'], text: '≤ 100 ms' }),
};
const MOTION_TARGETS = {
  0.1: { low: goal('≥', 0.97, { at: ISSUE_SIZES }), medium: goal('≥', 0.975, { at: ISSUE_SIZES }), high: goal('≥', 0.98, { at: ISSUE_SIZES }) },
  0.2: { low: goal('≥', 0.96, { at: ['640x360'] }), medium: goal('≥', 0.96, { at: ['640x360'] }), high: goal('≥', 0.96, { at: ['640x360'] }) },
};

const median = (xs) => {
  const s = xs.filter(Number.isFinite).sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : null;
};
const seconds = (since) => Math.round((Date.now() - since) / 1000);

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
const save = (name, picture) => writeFileSync(`${PICTURES}/${name}.png`, PNG.sync.write(picture));

async function still(page, t = T) {
  await page.evaluate((t) => window.noiseLab.renderAt(t), t);
  return shot(page);
}

/** Set parameters by path; resolves to their values before, to put them back with. */
async function assign(page, values) {
  return page.evaluate((values) => {
    const before = {};
    for (const [path, value] of Object.entries(values)) {
      const [group, key] = path.split('.');
      before[path] = window.noiseLab.params[group][key];
      if (!window.noiseLab.set(path, value)) throw new Error(`bench: could not set ${path} to ${value}`);
    }
    return before;
  }, values);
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

/** The animated run: from the converged still at T and the start view, `frames` frames dt apart; their wall times. */
async function animate(page, dt, frames, orbit) {
  return page.evaluate(async ({ t, dt, frames, orbit }) => {
    window.noiseLab.app.view.reset();
    await window.noiseLab.renderAt(t);
    return window.noiseLab.app.renderSequence(t, dt, frames, { orbit });
  }, { t: T, dt, frames, orbit });
}

/**
 * The cloud layer (the Weather preset) at one size: Reference still at T and where the animated
 * run ends, then each of LAYER_LEVELS still and animated against it, as the box's levels are, and
 * where the targets are set, LAYER_CEILINGS.
 */
async function measureLayer(page, base, size) {
  await open(page, base, `${LAYER_QUERY}&t=${T}&cloud.quality=reference`);
  const ref = await referencePicture(page, T);
  const refFrame = await time(page, REFERENCE_FRAMES, 0);
  await toSequenceEnd(page);
  const refEnd = await referencePicture(page, T + SEQUENCE.dt * (SEQUENCE.frames - 1));
  save(`${size}-layer-reference`, ref.picture);
  save(`${size}-layer-reference-animated`, refEnd.picture);
  console.log(`${size} layer reference: frame ${refFrame.wall.toFixed(0)} ms; the layer covers ${ref.pixels} pixels`);
  // One run: opened with `query` (the cloud target resized by `scale`), its still frame and its
  // animated run against Reference, each where asked; pictures saved as `name`.
  const measureRun = async (name, query, { scale = 0, still: stillToo = true, animated = true, frames = FRAMES, warmup = WARMUP } = {}) => {
    await open(page, base, `${LAYER_QUERY}&t=${T}&${query}`);
    if (scale) {
      await page.evaluate((scale) => {
        const canvas = document.querySelector('#scene');
        window.noiseLab.app.cloud.setSize(Math.round(canvas.width * scale), Math.round(canvas.height * scale));
      }, scale);
    }
    const run = {};
    if (stillToo) {
      const frame = await time(page, frames, warmup);
      const picture = await still(page);
      save(`${size}-layer-${name}`, picture);
      run.still = { frameMs: frame.wall, gpuMs: frame.gpu, ssim: maskedSsim(picture, ref.picture, ref.mask) };
    }
    if (animated) {
      const sequenceMs = await animate(page, SEQUENCE.dt, SEQUENCE.frames, SEQUENCE.orbit);
      const last = await shot(page);
      save(`${size}-layer-${name}-animated`, last);
      run.animated = { frameMs: median(sequenceMs.slice(-SEQUENCE.measured)), wallMs: sequenceMs, ssim: maskedSsim(last, refEnd.picture, refEnd.mask) };
    }
    console.log(`${size} layer, ${name}:${run.still ? ` still ${run.still.frameMs.toFixed(0)} ms SSIM ${run.still.ssim.toFixed(4)}` : ''}${run.animated ? ` animated ${run.animated.frameMs.toFixed(1)} ms SSIM ${run.animated.ssim.toFixed(4)}` : ''}`);
    return run;
  };
  const runs = [];
  for (const quality of LAYER_LEVELS) runs.push({ quality, ...(await measureRun(quality, `cloud.quality=${quality}`)) });
  const ceilings = [];
  for (const c of LAYER_TARGETS.stillSsim.at.includes(size) ? LAYER_CEILINGS : []) {
    // These take seconds a frame here: a few frames.
    ceilings.push({ key: c.key, name: c.name, ...(await measureRun(c.key, c.query, { scale: c.scale, still: c.still !== false, animated: c.animated ?? false, frames: 3, warmup: 1 })) });
  }
  return { size, query: LAYER_QUERY, reference: { frameMs: refFrame.wall, cloudPixels: ref.pixels, animatedCloudPixels: refEnd.pixels }, runs, ceilings };
}
async function open(page, base, query) {
  await page.goto(`${base}?${query}`, { waitUntil: 'domcontentloaded', timeout: 600_000 });
  await page.waitForFunction(() => Number(document.querySelector('#scene')?.dataset.frame) > 0, null, { timeout: 600_000 });
  await clearOverlays(page);
}

/** The still at T with the cloud and without it, and the cloud's opacity mask. */
async function cloudFrames(page) {
  const withCloud = await still(page);
  await page.evaluate(() => window.noiseLab.set('cloud.enabled', false));
  const without = await still(page);
  await page.evaluate(() => window.noiseLab.set('cloud.enabled', true));
  return { withCloud, without, mask: opacityMask(withCloud, without, OPACITY_LEVEL) };
}

/** The cloud pass's own target after a still at T, top row first. */
async function cloudTarget(page) {
  return flipRows(await page.evaluate(async (t) => {
    await window.noiseLab.renderAt(t);
    const { width, height, data } = window.noiseLab.app.readCloudTarget();
    return { width, height, data: Array.from(data) };
  }, T));
}

/** The unit vector toward the sun, as src/light.ts sunDirection gives it. */
function sunDirection(azimuthDeg, elevationDeg) {
  const az = (azimuthDeg * Math.PI) / 180, el = (elevationDeg * Math.PI) / 180;
  return [Math.cos(el) * Math.cos(az), Math.sin(el), Math.cos(el) * Math.sin(az)];
}

/** Degrees between the sun and the view from the camera to the cloud box's centre. */
async function sunFromView(page, sun) {
  const { camera, centre } = await page.evaluate(() => ({
    camera: window.noiseLab.app.view.camera.position.toArray(),
    centre: window.noiseLab.app.cloud.uniforms?.uCenter?.value?.toArray() ?? null,
  }));
  const view = (centre ?? CLOUD_CENTRE).map((c, i) => c - camera[i]);
  const s = sunDirection(sun.azimuth, sun.elevation);
  const cos = view.reduce((a, v, i) => a + v * s[i], 0) / Math.hypot(...view);
  return (Math.acos(Math.min(1, Math.max(-1, cos))) * 180) / Math.PI;
}

/** The look at one size: silhouettes, edge, light, powder (planet off), then each preset's clipping. */
async function measureLook(page, base, size) {
  await open(page, base, LOOK_QUERY);
  const defaults = await page.evaluate(() => JSON.parse(JSON.stringify(window.noiseLab.params)));
  const valueOf = (path) => defaults[path.split('.')[0]][path.split('.')[1]];
  // A setting the defaults already have is the defaults' frames: drawn once.
  const drawn = new Map();
  const framesWith = async (values) => {
    const key = JSON.stringify(Object.entries(values).filter(([p, v]) => valueOf(p) !== v));
    if (!drawn.has(key)) {
      const before = await assign(page, values);
      drawn.set(key, await cloudFrames(page));
      await assign(page, before);
    }
    return drawn.get(key);
  };

  const plain = await framesWith({});
  const silhouette = {};
  for (const { key, a, b } of SILHOUETTES) silhouette[key] = silhouetteChange((await framesWith(a)).mask, (await framesWith(b)).mask);
  const edge = edgeWidth(plain.withCloud, plain.without, plain.mask);

  const light = {};
  for (const sun of SUNS) {
    const before = await assign(page, { 'light.azimuth': sun.azimuth, 'light.elevation': sun.elevation });
    const target = await cloudTarget(page);
    light[sun.key] = { azimuth: sun.azimuth, elevation: sun.elevation, angleDeg: await sunFromView(page, sun), ...lightRatios(target), rimOverCore: rimOverCore(target) };
    if (light[sun.key].angleDeg > sun.within) console.warn(`  the ${sun.key} sun is ${light[sun.key].angleDeg.toFixed(1)}° from the view, not within ${sun.within}°`);
    await assign(page, before);
  }

  const powder = {};
  for (const p of [0, 1]) {
    const before = await assign(page, { 'cloud.powder': p });
    powder[p] = await still(page);
    await assign(page, before);
  }

  const presets = await page.evaluate(() => [...window.noiseLab.gui.controllers.find((c) => c.property === 'preset').$select.options].map((o) => o.textContent));
  const clipping = [];
  for (const preset of presets) {
    await open(page, base, `preset=${encodeURIComponent(preset)}&t=${T}&cloud.quality=high`);
    if (!(await page.evaluate(() => window.noiseLab.params.cloud.enabled))) {
      clipping.push({ preset, cloud: false });
      continue;
    }
    const f = await cloudFrames(page);
    clipping.push({ preset, cloud: true, pixels: count(f.mask), share: clippedShare(f.withCloud, f.mask) });
  }

  return {
    size, opacityLevel: OPACITY_LEVEL, cloudPixels: count(plain.mask), silhouette, edgePx: edge.px, edgeInterior: edge.interior, light,
    powder: { meanDifference: meanAbsDifference(powder[0], powder[1], plain.mask) }, clipping,
  };
}

async function measure() {
  const started = Date.now();
  const server = await preview({ preview: { port: 0, host: '127.0.0.1' } });
  const base = server.resolvedUrls.local[0];
  const browser = await chromium.launch({ executablePath, args: [...flags, '--disable-background-networking'] });
  const results = {
    date: new Date().toISOString(), machine: `${os.cpus().length} × ${os.cpus()[0]?.model ?? 'CPU'}, ${Math.round(os.totalmem() / 2 ** 30)} GiB`, browser: browser.version(), flags,
    frames: FRAMES, warmup: WARMUP, referenceFrames: REFERENCE_FRAMES, t: T, sequence: SEQUENCE, sizes: SIZES.map(([w, h]) => `${w}x${h}`),
    motionDts: MOTION_DTS, pausedSequence: PAUSED, reference: [], runs: [], motion: [], paused: [], look: [], layer: [], seconds: { sizes: {} },
  };
  try {
    mkdirSync(PICTURES, { recursive: true });
    for (const [width, height] of SIZES) {
      const size = `${width}x${height}`;
      const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
      page.setDefaultTimeout(1_800_000);
      page.on('console', (m) => m.type() === 'error' && console.error(`  console: ${m.text()}`));
      const t0 = Date.now();
      if (!results.bases && !NO_BASES && !LAYER_ONLY) {
        await open(page, base, `t=${T}&cloud.enabled=false&planet.enabled=false`);
        results.renderer ??= await page.evaluate(() => window.noiseLab.app.rendererName());
        results.bases = await basisCosts(page);
        const perlin = results.bases[0].nsPerSample;
        for (const b of results.bases) console.log(`basis ${b.basis.padEnd(8)} ${b.nsPerSample.toFixed(1)} ns a sample, ${(b.nsPerSample / perlin).toFixed(2)} × Perlin`);
        if (BASES_ONLY) break;
      }
      if (LAYER_ONLY && !results.renderer) {
        await open(page, base, `t=${T}&cloud.enabled=false&planet.enabled=false`);
        results.renderer = await page.evaluate(() => window.noiseLab.app.rendererName());
      }
      const phases = (results.seconds.sizes[size] = { bases: seconds(t0) });
      const tLayer = Date.now();
      results.layer.push(await measureLayer(page, base, size));
      phases.layer = seconds(tLayer);
      if (LAYER_ONLY) {
        await page.close();
        continue;
      }

      // Reference: the still and the animated run's last frame, and its own cost.
      const t1 = Date.now();
      await open(page, base, `t=${T}&cloud.quality=reference`);
      results.renderer ??= await page.evaluate(() => window.noiseLab.app.rendererName());
      const ref = await referencePicture(page, T);
      const refFrame = await time(page, REFERENCE_FRAMES, 0);
      await page.evaluate(() => window.noiseLab.set('planet.enabled', false));
      const refCloud = await time(page, REFERENCE_FRAMES, 0);
      await page.evaluate(() => (window.noiseLab.set('planet.enabled', true), window.noiseLab.set('cloud.enabled', false)));
      const refPlanet = await time(page, REFERENCE_FRAMES, 0);
      await page.evaluate(() => window.noiseLab.set('cloud.enabled', true));
      const tEnd = T + SEQUENCE.dt * (SEQUENCE.frames - 1);
      await toSequenceEnd(page);
      const refEnd = await referencePicture(page, tEnd);
      save(`${size}-reference`, ref.picture);
      save(`${size}-reference-animated`, refEnd.picture);
      // The motion runs end at the same camera, planet off, at each interval's last time.
      await page.evaluate(() => window.noiseLab.set('planet.enabled', false));
      const refMotion = new Map();
      for (const dt of MOTION_DTS) {
        const r = await referencePicture(page, T + dt * (SEQUENCE.frames - 1));
        refMotion.set(dt, r);
        save(`${size}-reference-motion-${dt}s`, r.picture);
      }
      await page.evaluate(() => window.noiseLab.set('planet.enabled', true));
      results.reference.push({
        size, frameMs: refFrame.wall, cloudMs: refCloud.wall, planetMs: refPlanet.wall, gpu: { frameMs: refFrame.gpu, cloudMs: refCloud.gpu, planetMs: refPlanet.gpu },
        cloudPixels: ref.pixels, animatedCloudPixels: refEnd.pixels, motionCloudPixels: Object.fromEntries([...refMotion].map(([dt, r]) => [dt, r.pixels])),
      });
      phases.reference = seconds(t1);
      console.log(`${size} reference: frame ${refFrame.wall.toFixed(0)} ms, planet off ${refCloud.wall.toFixed(0)} ms, planet ${refPlanet.wall.toFixed(1)} ms  [${phases.reference} s]`);

      const t2 = Date.now();
      for (const { quality, noise } of RUN_LIST) {
        const t3 = Date.now();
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

        const sequence = (dt, frames, orbit) => animate(page, dt, frames, orbit);
        const sequenceMs = await sequence(SEQUENCE.dt, SEQUENCE.frames, SEQUENCE.orbit);
        const last = await shot(page);

        const name = `${size}-${runName({ quality, noise })}`;
        save(name, picture);
        save(`${name}-animated`, last);
        const run = {
          size, quality, noise: baked ? 'baked' : 'procedural', level, levelsSeen,
          still: { frameMs: frame.wall, cloudMs: cloud.wall, planetMs: planet.wall, gpu: { frameMs: frame.gpu, cloudMs: cloud.gpu, planetMs: planet.gpu }, ssim: maskedSsim(picture, ref.picture, ref.mask) },
          animated: { frameMs: median(sequenceMs.slice(-SEQUENCE.measured)), wallMs: sequenceMs, ssim: maskedSsim(last, refEnd.picture, refEnd.mask) },
          bake: baked ? bake : null,
        };
        results.runs.push(run);
        console.log(`${size} ${quality.padEnd(6)} ${run.noise.padEnd(10)} (${level}) still ${run.still.frameMs.toFixed(0)} ms SSIM ${run.still.ssim.toFixed(4)}; animated ${run.animated.frameMs.toFixed(1)} ms SSIM ${run.animated.ssim.toFixed(4)}${bake && baked ? `; bake ${bake.ms.toFixed(0)} ms` : ''}`);
        if (noise !== 'baked' || !MOTION_LEVELS.includes(quality)) {
          console.log(`  [${seconds(t3)} s]`);
          continue;
        }

        if (quality === 'high') {
          // Time paused, the camera orbiting, against the animated run just measured (planet on
          // for both); then the camera stopped for a full cycle: the history must be exact.
          const orbitMs = await sequence(0, PAUSED.frames, PAUSED.orbit);
          const stoppedMs = await page.evaluate(({ t, n }) => window.noiseLab.app.renderSequence(t, 0, n), { t: T, n: PAUSED.stopped });
          const stopped = await shot(page);
          const converged = await still(page);
          const orbitMedian = median(orbitMs.slice(-PAUSED.measured));
          const paused = {
            size, quality, orbit: { frameMs: orbitMedian, wallMs: orbitMs }, animatedMs: run.animated.frameMs, ratio: orbitMedian / run.animated.frameMs,
            stopped: { frames: PAUSED.stopped, wallMs: stoppedMs, differingPixels: differingPixels(stopped, converged) },
          };
          results.paused.push(paused);
          console.log(`${size} paused orbit ${orbitMedian.toFixed(1)} ms, ${paused.ratio.toFixed(2)} × animated; stopped ${PAUSED.stopped} frames: ${paused.stopped.differingPixels} pixels differ from renderAt`);
        }

        // Motion: the animated run with the planet off at each interval, against Reference there.
        await page.evaluate(() => window.noiseLab.set('planet.enabled', false));
        for (const dt of MOTION_DTS) {
          const wallMs = await sequence(dt, SEQUENCE.frames, SEQUENCE.orbit);
          const end = await shot(page);
          const r = refMotion.get(dt);
          save(`${name}-motion-${dt}s`, end);
          const motion = { size, quality, level, dt, frameMs: median(wallMs.slice(-SEQUENCE.measured)), wallMs, ssim: maskedSsim(end, r.picture, r.mask) };
          results.motion.push(motion);
          console.log(`${size} ${quality.padEnd(6)} motion at ${dt} s a frame, planet off: ${motion.frameMs.toFixed(1)} ms, SSIM ${motion.ssim.toFixed(4)}`);
        }
        await page.evaluate(() => (window.noiseLab.set('planet.enabled', true), window.noiseLab.app.view.reset()));
        console.log(`  [${seconds(t3)} s]`);
      }
      phases.levels = seconds(t2);

      const t4 = Date.now();
      const look = await measureLook(page, base, size);
      results.look.push(look);
      phases.look = seconds(t4);
      const behind = look.light.behind;
      console.log(`${size} look: silhouette ${Object.entries(look.silhouette).map(([k, v]) => `${k} ${v.toFixed(3)}`).join(', ')}; edge ${look.edgePx} px; side ${look.light.side.litOverShaded.toFixed(2)}, high ${look.light.high.topOverBase.toFixed(2)}, behind ${behind.rimOverCore.ratio.toFixed(2)} (the sun ${behind.angleDeg.toFixed(1)}° from the view); powder ${look.powder.meanDifference.toFixed(2)}/255  [${phases.look} s]`);
      for (const c of look.clipping) console.log(`  ${c.preset.padEnd(12)} ${c.cloud ? `${(c.share * 100).toFixed(3)}% of ${c.pixels} cloud pixels clipped` : 'no cloud'}`);
      await page.close();
    }
  } finally {
    await browser.close();
    await server.close();
  }
  results.seconds.total = seconds(started);
  return results;
}

// Tables: the README's, and the console's.
const cap = (s) => s[0].toUpperCase() + s.slice(1);
const fixed = (digits, unit = '') => (v) => `${v.toFixed(digits)}${unit}`;
const sizesOf = (results) => results.sizes ?? [...new Set(results.reference.map((r) => r.size))];

function levelsTables(results) {
  const mib = (bytes) => `${(bytes / 2 ** 20).toFixed(1)} MiB`;
  return results.reference.map((ref) => {
    const rows = results.runs.filter((r) => r.size === ref.size).map((r) => {
      // Auto's levels in the order it went through them.
      const level = r.levelsSeen?.length ? r.levelsSeen.filter((l, i, all) => i === 0 || all[i - 1] !== l).join(' → ') : r.level;
      const bake = r.bake ? `${r.bake.ms.toFixed(0)} ms, ${mib(r.bake.bytes)}` : '';
      return `| ${cap(r.quality)} | ${r.noise} | ${level} | ${r.still.frameMs.toFixed(0)} ms | ${r.still.ssim.toFixed(3)} | ${r.animated.frameMs.toFixed(1)} ms | ${r.animated.ssim.toFixed(3)} | ${bake} |`;
    });
    return [
      `**${sizeName(ref.size)}**: Reference takes ${ref.frameMs.toFixed(0)} ms a frame (a frame with the planet off: ${ref.cloudMs.toFixed(0)} ms); the cloud covers ${ref.cloudPixels.toLocaleString('en-US')} pixels at t = ${results.t} and ${ref.animatedCloudPixels.toLocaleString('en-US')} where the animated run ends.`,
      '',
      '| Quality | Noise | Level | Still: whole frame | Still: SSIM | Animated: whole frame | Animated: SSIM of the last frame | Bake |',
      '| --- | --- | --- | ---: | ---: | ---: | ---: | ---: |',
      ...rows,
    ].join('\n');
  }).join('\n\n');
}

function layerRows(results) {
  const run = (s, q) => results.layer.find((l) => l.size === s)?.runs.find((r) => r.quality === q);
  return LAYER_LEVELS.flatMap((q) => [
    { measure: `${cap(q)}, still: whole frame`, value: (s) => run(s, q)?.still.frameMs, target: null, format: fixed(0, ' ms') },
    { measure: `${cap(q)}, still: SSIM`, value: (s) => run(s, q)?.still.ssim, target: q === 'high' ? LAYER_TARGETS.stillSsim : null, format: fixed(3) },
    { measure: `${cap(q)}, animated (0.1 s a frame): whole frame`, value: (s) => run(s, q)?.animated.frameMs, target: q === 'high' ? LAYER_TARGETS.animatedMs : null, format: fixed(1, ' ms') },
    { measure: `${cap(q)}, animated: SSIM of the last frame`, value: (s) => run(s, q)?.animated.ssim, target: q === 'high' ? LAYER_TARGETS.animatedSsim : null, format: fixed(3) },
  ]).concat([
    { measure: 'Reference: whole frame', value: (s) => results.layer.find((l) => l.size === s)?.reference.frameMs, target: null, format: fixed(0, ' ms') },
    { measure: 'Layer pixels at t = 2 (Reference)', value: (s) => results.layer.find((l) => l.size === s)?.reference.cloudPixels, target: null, format: (v) => v.toLocaleString('en-US') },
  ]);
}
/** The layer's ceilings, a table for each size they were measured at. */
function ceilingsTable(results) {
  const ms = (v, digits) => (Number.isFinite(v) ? `${v.toFixed(digits)} ms` : '');
  const ssimOf = (v) => (Number.isFinite(v) ? v.toFixed(3) : '');
  return results.layer.filter((l) => l.ceilings?.length).map((l) => [
    `| At ${sizeName(l.size)} | Still: whole frame | Still: SSIM | Animated: whole frame | Animated: SSIM of the last frame |`,
    '| --- | ---: | ---: | ---: | ---: |',
    ...l.ceilings.map((c) => `| ${c.name} | ${ms(c.still?.frameMs, 0)} | ${ssimOf(c.still?.ssim)} | ${ms(c.animated?.frameMs, 1)} | ${ssimOf(c.animated?.ssim)} |`),
  ].join('\n')).join('\n\n');
}

function basesTable(results) {
  const perlin = results.bases[0].nsPerSample;
  return [
    '| Basis | Cost a sample | Against Perlin | Spread over 7 rounds |',
    '| --- | ---: | ---: | ---: |',
    ...results.bases.map((b) => `| ${b.basis} | ${b.nsPerSample.toFixed(0)} ns | ${(b.nsPerSample / perlin).toFixed(2)} × | ${b.spread[0].toFixed(0)}–${b.spread[1].toFixed(0)} ns |`),
  ].join('\n');
}

/** Rows of a target table: a measure, its value at a size (a number, a word, or nothing), its target. */
function lookRows(results) {
  const at = (size) => results.look.find((l) => l.size === size);
  const first = results.look[0];
  const sun = (key) => first.light[key];
  const deg = (v) => `${v < 0 ? '−' : ''}${Math.abs(v)}°`;
  const place = (key) => `azimuth ${deg(sun(key).azimuth)}, elevation ${deg(sun(key).elevation)}`;
  return [
    { measure: 'Silhouette change (1 − IoU), the defaults against seed 7', value: (s) => at(s)?.silhouette.seed, target: goal('≥', 0.35), format: fixed(3) },
    { measure: 'Silhouette change, Perlin against Worley', value: (s) => at(s)?.silhouette.basis, target: goal('≥', 0.35), format: fixed(3) },
    { measure: 'Silhouette change, 2 octaves against 6', value: (s) => at(s)?.silhouette.octaves, target: goal('≥', 0.1, { text: '≥ 0.10' }), format: fixed(3) },
    { measure: 'Edge: pixels in from the silhouette to 80% of the inside\'s light', value: (s) => at(s)?.edgePx, target: goal('≤', 5, { at: ['640x360'], text: '≤ 5 px' }), format: (v) => `${v} px` },
    { measure: `Sun to the side (${place('side')}): lit third over shaded third`, value: (s) => at(s)?.light.side.litOverShaded, target: goal('≥', 2), format: fixed(2) },
    { measure: `Sun high (${place('high')}): top third over base third`, value: (s) => at(s)?.light.high.topOverBase, target: goal('≥', 1.5), format: fixed(2) },
    { measure: `Sun behind (${place('behind')}, ${sun('behind').angleDeg.toFixed(1)}° from the view): rim over core`, value: (s) => at(s)?.light.behind.rimOverCore.ratio, target: goal('≥', 1.25), format: fixed(2) },
    { measure: 'Powder 0 against 1: mean difference over the cloud', value: (s) => at(s)?.powder.meanDifference, target: null, format: fixed(1, ' /255') },
    ...first.clipping.map(({ preset }) => ({
      measure: `${preset}, planet on: cloud pixels clipped`,
      value: (s) => {
        const c = at(s)?.clipping.find((x) => x.preset === preset);
        return c && !c.cloud ? 'no cloud' : c?.share;
      },
      target: goal('<', 0.005, { text: '< 0.5%' }),
      format: (v) => `${(v * 100).toFixed(2)}%`,
    })),
  ];
}

function motionRows(results) {
  const paused = (size) => results.paused.find((p) => p.size === size);
  const dts = [...new Set(results.motion.map((m) => m.dt))];
  const levels = MOTION_LEVELS.filter((q) => results.motion.some((m) => m.quality === q));
  return [
    ...dts.flatMap((dt) => levels.map((q) => ({
      measure: `${cap(q)}, ${dt} s a frame, planet off: SSIM of the last frame`,
      value: (s) => results.motion.find((m) => m.size === s && m.quality === q && m.dt === dt)?.ssim,
      target: MOTION_TARGETS[dt]?.[q] ?? null,
      format: fixed(4),
    }))),
    { measure: 'High, 0.1 s a frame, planet on: whole frame', value: (s) => results.runs.find((r) => r.size === s && r.quality === 'high' && r.noise === 'baked')?.animated.frameMs, target: goal('≤', 65, { at: ['640x360'], text: '≤ 65 ms' }), format: fixed(1, ' ms') },
    { measure: 'High, time paused, orbiting: frame time over the animated one\'s', value: (s) => paused(s)?.ratio, target: goal('≤', 1.2), format: fixed(2, ' ×') },
    { measure: `High, then ${PAUSED.stopped} frames with the camera stopped: pixels that differ from renderAt`, value: (s) => paused(s)?.stopped.differingPixels, target: goal('=', 0, { text: '0' }), format: String },
  ];
}

/**
 * The value at a size, and whether it meets the row's target there (null: no target there, or not
 * measured). A measure that gave no number (NaN, null in the JSON: nothing to measure) misses it.
 */
function judge(row, size) {
  const value = row.value(size);
  const applies = row.target && (!row.target.at || row.target.at.includes(size)) && (typeof value === 'number' || value === null);
  return { value, met: applies ? Number.isFinite(value) && MET[row.target.op](value, row.target.value) : null };
}

function targetTable(rows, sizes) {
  const cell = (row, size) => {
    const { value, met } = judge(row, size);
    if (typeof value === 'string') return value;
    const mark = met === null ? '' : met ? ' ✓' : ' ✗';
    return Number.isFinite(value) ? `${row.format(value)}${mark}` : `—${mark}`;
  };
  return [
    `| Measure | Target | ${sizes.map(sizeName).join(' | ')} |`,
    `| --- | --- |${' ---: |'.repeat(sizes.length)}`,
    ...rows.map((row) => `| ${row.measure} | ${row.target?.text ?? ''} | ${sizes.map((s) => cell(row, s)).join(' | ')} |`),
  ].join('\n');
}

/** Each README block this run has data for, by marker name. */
function blocks(results) {
  const sizes = sizesOf(results);
  return {
    levels: results.runs?.length ? levelsTables(results) : null,
    bases: results.bases ? basesTable(results) : null,
    look: results.look?.length ? targetTable(lookRows(results), sizes) : null,
    motion: results.motion?.length || results.paused?.length ? targetTable(motionRows(results), sizes) : null,
    layer: results.layer?.length ? targetTable(layerRows(results), sizes) : null,
    'layer-ceilings': results.layer?.some((l) => l.ceilings?.length) ? ceilingsTable(results) : null,
    load: results.load ? loadTable(results.load) : null,
  };
}

/** Every target measured, and whether it is met. */
function checks(results) {
  const groups = { look: results.look?.length ? lookRows(results) : [], motion: results.motion?.length || results.paused?.length ? motionRows(results) : [], layer: results.layer?.length ? layerRows(results) : [] };
  return Object.entries(groups).flatMap(([group, rows]) => rows.flatMap((row) => sizesOf(results).map((size) => ({ group, size, measure: row.measure, target: row.target?.text, ...judge(row, size) })).filter((c) => c.met !== null)));
}

/** Replace what lies between each <!-- bench:NAME --> and <!-- /bench:NAME --> in the README. */
function rewriteReadme(results, path = 'README.md') {
  let text = readFileSync(path, 'utf8');
  const written = [];
  for (const [name, body] of Object.entries(blocks(results))) {
    if (body === null) continue;
    // Markers on lines of their own, so prose can name them.
    const block = new RegExp(`^(<!-- bench:${name} -->\\n)[^]*?^(<!-- /bench:${name} -->)$`, 'm');
    if (!block.test(text)) {
      console.warn(`${path} has no <!-- bench:${name} --> … <!-- /bench:${name} --> lines: its table is not written`);
      continue;
    }
    text = text.replace(block, (_, open, close) => `${open}\n${body}\n\n${close}`);
    written.push(name);
  }
  writeFileSync(path, text);
  console.log(`rewrote ${path}: ${written.join(', ') || 'nothing'}`);
}

if (LOAD_ONLY) {
  const load = await measureLoad();
  console.log(loadTable(load));
  writeLoad(load, { out: arg('out', 'bench/results.json'), readme: NO_README ? null : 'README.md' });
  process.exit(0);
}
let results = README_FROM ? JSON.parse(readFileSync(README_FROM, 'utf8')) : await measure();
// A full run measures the first load too (after the rest, on the same build).
if (!README_FROM && !LAYER_ONLY && !BASES_ONLY) results.load = { date: new Date().toISOString(), ...(await measureLoad()) };
let written = null;
if (!README_FROM) {
  results.checks = checks(results);
  const out = arg('out', 'bench/results.json');
  const took = results.seconds;
  written = out;
  // A layer-only run replaces the layer's figures at its sizes in an earlier full run's file and
  // keeps the rest; a run under other flags or another browser goes beside it instead.
  if (LAYER_ONLY && existsSync(out)) {
    const full = JSON.parse(readFileSync(out, 'utf8'));
    const same = JSON.stringify(full.flags) === JSON.stringify(results.flags) && full.browser === results.browser && full.renderer === results.renderer;
    if (full.runs?.length && same) {
      const sizes = results.layer.map((l) => l.size);
      full.layer = (full.layer ?? []).filter((l) => !sizes.includes(l.size)).concat(results.layer);
      const ours = (c) => c.group === 'layer' && sizes.includes(c.size);
      full.checks = (full.checks ?? []).filter((c) => !ours(c)).concat(results.checks.filter(ours));
      full.layerRun = { date: results.date, sizes, note: 'these sizes of results.layer are from this later --layer-only run', seconds: results.seconds };
      results = full;
    } else if (full.runs?.length) {
      written = out.replace(/(\.json)?$/, '.layer-only.json');
      console.warn(`${out} was measured under other flags, browser or renderer: this run goes to ${written}`);
    }
  }
  writeFileSync(written, JSON.stringify(results, null, 2) + '\n');

  const pad = (s, n) => String(s).padStart(n);
  console.log(`\nRenderer: ${results.renderer}\nMachine: ${results.machine}; Chromium ${results.browser}`);
  console.log('\nsize      quality  noise       level    still ms  SSIM    animated ms  SSIM    bake ms');
  for (const r of LAYER_ONLY ? [] : results.runs) {
    console.log(`${r.size.padEnd(9)} ${r.quality.padEnd(8)} ${r.noise.padEnd(11)} ${r.level.padEnd(8)} ${pad(r.still.frameMs.toFixed(0), 8)}  ${r.still.ssim.toFixed(4)} ${pad(r.animated.frameMs.toFixed(1), 11)}  ${r.animated.ssim.toFixed(4)} ${pad(r.bake ? r.bake.ms.toFixed(0) : '', 8)}`);
  }
  const { look, motion, layer, 'layer-ceilings': ceilings } = blocks(results);
  if (layer) console.log(`\nLayer\n${layer}`);
  if (ceilings) console.log(`\nWhat the layer's targets would take\n${ceilings}`);
  if (look) console.log(`\nLook\n${look}`);
  if (motion) console.log(`\nMotion\n${motion}`);
  const missed = results.checks.filter((c) => !c.met);
  console.log(`\n${results.checks.length - missed.length} of ${results.checks.length} targets met${missed.length ? `; missed: ${missed.map((c) => `${c.measure} at ${c.size}`).join('; ')}` : ''}`);
  const phase = Object.entries(took.sizes).map(([size, p]) => `${size}: ${Object.entries(p).map(([k, s]) => `${k} ${s} s`).join(', ')}`);
  console.log(`\nwrote ${written}; the run took ${(took.total / 60).toFixed(1)} min (${phase.join('; ')})`);
}
// A layer-only run that went beside the full run's file leaves the README to that file's figures.
if (!NO_README && !(LAYER_ONLY && written !== arg('out', 'bench/results.json'))) rewriteReadme(results);
