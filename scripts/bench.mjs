// The cloud benchmark (`npm run bench`): not a test. Opens the built app in headless Chromium and,
// at each size, measures each Quality level two ways against Reference, by SSIM over the cloud's
// screen region:
//   still:    time frozen at T, every pixel marched (the converged picture), median frame time;
//   animated: 24 renderSequence frames from T, dt apart, orbiting 0.5° a frame, as the animation
//             loop draws them (temporal reuse included): the median of the last 12 frame times,
//             and the last frame against Reference drawn still at that frame's time and camera.
// High is measured with baked and with procedural noise; Auto runs live first and the level it
// holds is measured. High also orbits with time paused, then stops (paused).
// The rest is in scripts/bench/:
//   motion.mjs   the moving cloud: each level's last frame at 1/60, 1/30 and 0.1 s a frame
//                against its own still and Reference's, and the mosaic figure;
//   costs.mjs    with --against DIR, High's frames against another build's;
//   bases.mjs    each basis's cost per sample, all in one page (src/gpu/sampler.ts time());
//   layer.mjs    the cloud layer (Weather): High and Low still and animated against its own
//                Reference, and at 640x360 what its SSIM targets would take (LAYER_CEILINGS);
//   look.mjs     the look (planet off, High, still at T): silhouettes, edge, light from three suns,
//                powder, and each preset's clipping;
//   load.mjs     the first load: every chunk's size, and the first frame;
//   config.mjs   the command line; page.mjs what every run does with the page; targets.mjs the
//                target tables; readme.mjs bench/README.md's tables; browser.mjs the browser's flags.
// Prints tables, writes bench/results.json and each picture to bench/, and rewrites bench/README.md's
// tables between its <!-- bench:NAME --> and <!-- /bench:NAME --> markers.
//
//   npm run bench                          SwiftShader (software WebGL2), 640x360 and 1280x720
//   npm run bench -- --sizes 640x360 --frames 10
//   npm run bench -- --gpu                 a real GPU's flags instead of SwiftShader's
//   npm run bench -- --bases-only          the basis costs alone
//   npm run bench -- --layer-only          the cloud layer's runs alone
//   npm run bench -- --load-only           the first load alone: chunk sizes, the first frame
//   npm run bench -- --motion-only         the moving cloud and the paused run alone
//   npm run bench -- --against /tmp/main-dist   also High's frame costs against that build
//   npm run bench -- --no-readme           leave bench/README.md as it is
//   node scripts/bench.mjs --readme-from bench/results.json   only rewrite bench/README.md's tables
//   node scripts/bench.mjs --sizes 320x180 --frames 3 --runs high,low --no-bases --out /tmp/b.json --pictures /tmp/b --no-readme
import { chromium } from '@playwright/test';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import { preview } from 'vite';
import { basesTable, basisCosts } from './bench/bases.mjs';
import { executablePath, flags } from './bench/browser.mjs';
import {
  AGAINST,
  BASES_ONLY,
  FRAMES,
  LAYER_ONLY,
  LOAD_ONLY,
  MOTION_ONLY,
  NO_BASES,
  NO_README,
  PICTURES,
  README_FROM,
  REFERENCE_FRAMES,
  SEQUENCE,
  SIZES,
  T,
  WARMUP,
  arg,
  median,
  seconds,
} from './bench/config.mjs';
import { compareCosts, costRows } from './bench/costs.mjs';
import { ceilingsTable, layerMotionTable, layerRows, measureLayer } from './bench/layer.mjs';
import { loadTable, measureLoad, writeLoad } from './bench/load.mjs';
import { lookRows, measureLook } from './bench/look.mjs';
import { MOTION, gridPeriods, measureMotion, motionRows, motionTable, runKey, worstGrid } from './bench/motion.mjs';
import { animate, cloudScale, open, referencePicture, save, shot, still, time, toSequenceEnd } from './bench/page.mjs';
import { TABLES_PAGE, rewriteReadme } from './bench/readme.mjs';
import { cap, fixed, goal, judge, sizeName, targetTable } from './bench/targets.mjs';
import { differingPixels, maskedSsim } from './cloud-metrics.mjs';

// Each level at a reuse cycle of 16 (cycle: 4, one pixel in 4 a frame, where it says so), and Auto.
const RUNS = [
  { quality: 'high', noise: 'baked' },
  { quality: 'high', noise: 'procedural' },
  { quality: 'medium', noise: 'baked' },
  { quality: 'low', noise: 'baked' },
  { quality: 'high', noise: 'baked', cycle: 4 },
  { quality: 'medium', noise: 'baked', cycle: 4 },
  { quality: 'low', noise: 'baked', cycle: 4 },
  { quality: 'auto', noise: 'baked' },
];
const runName = ({ quality, noise, cycle = 16 }) =>
  `${runKey(quality, cycle)}${noise === 'procedural' ? '-procedural' : ''}`;
// `--runs high,low`: only these (by runName), for a short run.
const ONLY = arg('runs', null)?.split(',');
const RUN_LIST = RUNS.filter((r) => !ONLY || ONLY.includes(runName(r)));

// Paused: time frozen while the camera orbits, then 16 frames with it stopped (a full 4×4 cycle).
const PAUSED = { frames: 24, orbit: 0.5, measured: 12, stopped: 16 };

/**
 * High animated (planet on, as the levels' run), then with time paused orbiting against it, then
 * the camera stopped for a full cycle: the history must be exact.
 */
async function measurePaused(page, base, size) {
  await open(page, base, `t=${T}&cloud.quality=high`);
  const sequence = (dt, frames, orbit) => animate(page, dt, frames, orbit);
  const animatedMs = median((await sequence(SEQUENCE.dt, SEQUENCE.frames, SEQUENCE.orbit)).slice(-SEQUENCE.measured));
  const orbitMs = await sequence(0, PAUSED.frames, PAUSED.orbit);
  const stoppedMs = await page.evaluate(({ t, n }) => window.noiseLab.app.renderSequence(t, 0, n), {
    t: T,
    n: PAUSED.stopped,
  });
  const stopped = await shot(page);
  const converged = await still(page);
  const orbitMedian = median(orbitMs.slice(-PAUSED.measured));
  const paused = {
    size,
    quality: 'high',
    orbit: { frameMs: orbitMedian, wallMs: orbitMs },
    animatedMs,
    ratio: orbitMedian / animatedMs,
    stopped: { frames: PAUSED.stopped, wallMs: stoppedMs, differingPixels: differingPixels(stopped, converged) },
  };
  console.log(
    `${size} paused orbit ${orbitMedian.toFixed(1)} ms, ${paused.ratio.toFixed(2)} × animated; stopped ${PAUSED.stopped} frames: ${paused.stopped.differingPixels} pixels differ from renderAt`,
  );
  return paused;
}

async function measure() {
  const started = Date.now();
  const server = await preview({ preview: { port: 0, host: '127.0.0.1' } });
  const base = server.resolvedUrls.local[0];
  const browser = await chromium.launch({ executablePath, args: [...flags, '--disable-background-networking'] });
  const results = {
    date: new Date().toISOString(),
    machine: `${os.cpus().length} × ${os.cpus()[0]?.model ?? 'CPU'}, ${Math.round(os.totalmem() / 2 ** 30)} GiB`,
    browser: browser.version(),
    flags,
    frames: FRAMES,
    warmup: WARMUP,
    referenceFrames: REFERENCE_FRAMES,
    t: T,
    sequence: SEQUENCE,
    sizes: SIZES.map(([w, h]) => `${w}x${h}`),
    motionSequence: MOTION,
    pausedSequence: PAUSED,
    reference: [],
    runs: [],
    motion: [],
    paused: [],
    look: [],
    layer: [],
    seconds: { sizes: {} },
  };
  try {
    mkdirSync(PICTURES, { recursive: true });
    for (const [width, height] of SIZES) {
      const size = `${width}x${height}`;
      const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
      page.setDefaultTimeout(1_800_000);
      page.on('console', (m) => m.type() === 'error' && console.error(`  console: ${m.text()}`));
      const t0 = Date.now();
      if (!results.bases && !NO_BASES && !LAYER_ONLY && !MOTION_ONLY) {
        await open(page, base, `t=${T}&cloud.enabled=false&planet.enabled=false`);
        results.renderer ??= await page.evaluate(() => window.noiseLab.app.rendererName());
        results.bases = await basisCosts(page);
        const perlin = results.bases[0].nsPerSample;
        for (const b of results.bases)
          console.log(
            `basis ${b.basis.padEnd(8)} ${b.nsPerSample.toFixed(1)} ns a sample, ${(b.nsPerSample / perlin).toFixed(2)} × Perlin`,
          );
        if (BASES_ONLY) break;
      }
      if ((LAYER_ONLY || MOTION_ONLY) && !results.renderer) {
        await open(page, base, `t=${T}&cloud.enabled=false&planet.enabled=false`);
        results.renderer = await page.evaluate(() => window.noiseLab.app.rendererName());
      }
      const phases = (results.seconds.sizes[size] = { bases: seconds(t0) });
      if (MOTION_ONLY) {
        const tMotion = Date.now();
        results.motion.push(await measureMotion(page, base, size));
        results.paused.push(await measurePaused(page, base, size));
        phases.motion = seconds(tMotion);
        await page.close();
        continue;
      }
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
      await page.evaluate(
        () => (window.noiseLab.set('planet.enabled', true), window.noiseLab.set('cloud.enabled', false)),
      );
      const refPlanet = await time(page, REFERENCE_FRAMES, 0);
      await page.evaluate(() => window.noiseLab.set('cloud.enabled', true));
      const tEnd = T + SEQUENCE.dt * (SEQUENCE.frames - 1);
      await toSequenceEnd(page);
      const refEnd = await referencePicture(page, tEnd);
      save(`${size}-reference`, ref.picture);
      save(`${size}-reference-animated`, refEnd.picture);
      results.reference.push({
        size,
        frameMs: refFrame.wall,
        cloudMs: refCloud.wall,
        planetMs: refPlanet.wall,
        gpu: { frameMs: refFrame.gpu, cloudMs: refCloud.gpu, planetMs: refPlanet.gpu },
        cloudPixels: ref.pixels,
        animatedCloudPixels: refEnd.pixels,
      });
      phases.reference = seconds(t1);
      console.log(
        `${size} reference: frame ${refFrame.wall.toFixed(0)} ms, planet off ${refCloud.wall.toFixed(0)} ms, planet ${refPlanet.wall.toFixed(1)} ms  [${phases.reference} s]`,
      );

      const t2 = Date.now();
      for (const { quality, noise, cycle = 16 } of RUN_LIST) {
        const t3 = Date.now();
        let levelsSeen = null,
          liveMs = null,
          budgetMs = null;
        if (quality === 'auto') {
          // Auto adapts only while time runs: watch it live for 12 s, then freeze; it holds its
          // level and cycle. The last 6 s's frames give the interval it runs at.
          await open(page, base, `cloud.quality=auto&cloud.noiseSource=${noise}`);
          ({
            seen: levelsSeen,
            liveMs,
            budgetMs,
          } = await page.evaluate(async () => {
            const { app } = window.noiseLab;
            const seen = [];
            let from = null;
            for (let i = 0; i < 24; i++) {
              seen.push(`${app.level}/${app.cycle}`);
              if (i === 12) from = { frame: app.frame, at: performance.now() };
              await new Promise((r) => setTimeout(r, 500));
            }
            return {
              seen,
              liveMs: (performance.now() - from.at) / Math.max(1, app.frame - from.frame),
              budgetMs: app.auto.budgetMs,
            };
          }));
          await page.evaluate((t) => (window.noiseLab.app.view.reset(), window.noiseLab.renderAt(t)), T);
        } else {
          await open(page, base, `t=${T}&cloud.quality=${quality}&cloud.cycle=${cycle}&cloud.noiseSource=${noise}`);
        }
        const {
          level,
          cycle: atCycle,
          bake,
          baked,
        } = await page.evaluate(() => ({
          level: window.noiseLab.app.level,
          cycle: window.noiseLab.app.cycle,
          bake: window.noiseLab.app.cloud.lastBake,
          baked: window.noiseLab.app.cloud.baked,
        }));

        const frame = await time(page);
        const picture = await still(page);
        await page.evaluate(() => window.noiseLab.set('planet.enabled', false));
        const cloud = await time(page);
        await page.evaluate(
          () => (window.noiseLab.set('planet.enabled', true), window.noiseLab.set('cloud.enabled', false)),
        );
        const planet = await time(page);
        await page.evaluate(() => window.noiseLab.set('cloud.enabled', true));

        const sequence = (dt, frames, orbit) => animate(page, dt, frames, orbit);
        const sequenceMs = await sequence(SEQUENCE.dt, SEQUENCE.frames, SEQUENCE.orbit);
        const last = await shot(page);

        const name = `${size}-${runName({ quality, noise, cycle })}`;
        save(name, picture);
        save(`${name}-animated`, last);
        // What a newcomer sees: Auto's moving frame at the interval it ran at live, 0.5° a frame,
        // against Reference there, and its grid figure.
        let newcomer = null;
        if (quality === 'auto') {
          const dt = Math.round(liveMs) / 1000;
          const ms = await sequence(dt, SEQUENCE.frames, SEQUENCE.orbit);
          const moving = await shot(page);
          const scale = await cloudScale(page);
          save(`${size}-auto-newcomer`, moving);
          await toSequenceEnd(page);
          await page.evaluate(() => window.noiseLab.set('cloud.quality', 'reference'));
          const there = await referencePicture(page, T + dt * (SEQUENCE.frames - 1));
          await page.evaluate(() => window.noiseLab.set('cloud.quality', 'auto'));
          save(`${size}-auto-newcomer-reference`, there.picture);
          newcomer = {
            dt,
            frameMs: median(ms.slice(-SEQUENCE.measured)),
            ssim: maskedSsim(moving, there.picture, there.mask),
            grid: worstGrid(moving, there.mask, gridPeriods(scale, atCycle)),
          };
          console.log(
            `${size} auto newcomer: ${level}/${atCycle} at ${dt} s a frame, SSIM ${newcomer.ssim.toFixed(4)} against Reference, grid ${newcomer.grid.x?.toFixed(2)} / ${newcomer.grid.y?.toFixed(2)}`,
          );
        }
        const run = {
          size,
          quality,
          cycle: atCycle,
          noise: baked ? 'baked' : 'procedural',
          level,
          levelsSeen,
          liveMs,
          budgetMs,
          newcomer,
          still: {
            frameMs: frame.wall,
            cloudMs: cloud.wall,
            planetMs: planet.wall,
            gpu: { frameMs: frame.gpu, cloudMs: cloud.gpu, planetMs: planet.gpu },
            ssim: maskedSsim(picture, ref.picture, ref.mask),
          },
          animated: {
            frameMs: median(sequenceMs.slice(-SEQUENCE.measured)),
            wallMs: sequenceMs,
            ssim: maskedSsim(last, refEnd.picture, refEnd.mask),
          },
          bake: baked ? bake : null,
        };
        results.runs.push(run);
        console.log(
          `${size} ${quality.padEnd(6)} ${run.noise.padEnd(10)} (${level}) still ${run.still.frameMs.toFixed(0)} ms SSIM ${run.still.ssim.toFixed(4)}; animated ${run.animated.frameMs.toFixed(1)} ms SSIM ${run.animated.ssim.toFixed(4)}${bake && baked ? `; bake ${bake.ms.toFixed(0)} ms` : ''}`,
        );
        console.log(`  [${seconds(t3)} s]`);
      }
      phases.levels = seconds(t2);

      const t5 = Date.now();
      results.paused.push(await measurePaused(page, base, size));
      results.motion.push(await measureMotion(page, base, size));
      phases.motion = seconds(t5);

      const t4 = Date.now();
      const look = await measureLook(page, base, size);
      results.look.push(look);
      phases.look = seconds(t4);
      const behind = look.light.behind;
      console.log(
        `${size} look: silhouette ${Object.entries(look.silhouette)
          .map(([k, v]) => `${k} ${v.toFixed(3)}`)
          .join(
            ', ',
          )}; edge ${look.edgePx} px; side ${look.light.side.litOverShaded.toFixed(2)}, high ${look.light.high.topOverBase.toFixed(2)}, behind ${behind.rimOverCore.ratio.toFixed(2)} (the sun ${behind.angleDeg.toFixed(1)}° from the view); powder ${look.powder.meanDifference.toFixed(2)}/255  [${phases.look} s]`,
      );
      for (const c of look.clipping)
        console.log(
          `  ${c.preset.padEnd(12)} ${c.cloud ? `${(c.share * 100).toFixed(3)}% of ${c.pixels} cloud pixels clipped` : 'no cloud'}`,
        );
      await page.close();
    }
    if (AGAINST) results.costs = await compareCosts(browser, AGAINST);
  } finally {
    await browser.close();
    await server.close();
  }
  results.seconds.total = seconds(started);
  return results;
}

// Tables: bench/README.md's, and the console's.
const sizesOf = (results) => results.sizes ?? [...new Set(results.reference.map((r) => r.size))];

function levelsTables(results) {
  const mib = (bytes) => `${(bytes / 2 ** 20).toFixed(1)} MiB`;
  return results.reference
    .map((ref) => {
      const rows = results.runs
        .filter((r) => r.size === ref.size)
        .map((r) => {
          // Auto's levels in the order it went through them.
          const level = r.levelsSeen?.length
            ? r.levelsSeen.filter((l, i, all) => i === 0 || all[i - 1] !== l).join(' → ')
            : `${r.level}/${r.cycle ?? 16}`;
          const bake = r.bake ? `${r.bake.ms.toFixed(0)} ms, ${mib(r.bake.bytes)}` : '';
          return `| ${cap(r.quality)} | ${r.noise} | ${level} | ${r.still.frameMs.toFixed(0)} ms | ${r.still.ssim.toFixed(3)} | ${r.animated.frameMs.toFixed(1)} ms | ${r.animated.ssim.toFixed(3)} | ${bake} |`;
        });
      return [
        `**${sizeName(ref.size)}**: Reference takes ${ref.frameMs.toFixed(0)} ms a frame (a frame with the planet off: ${ref.cloudMs.toFixed(0)} ms); the cloud covers ${ref.cloudPixels.toLocaleString('en-US')} pixels at t = ${results.t} and ${ref.animatedCloudPixels.toLocaleString('en-US')} where the animated run ends.`,
        '',
        '| Quality | Noise | Level / cycle | Still: whole frame | Still: SSIM | Animated: whole frame | Animated: SSIM of the last frame | Bake |',
        '| --- | --- | --- | ---: | ---: | ---: | ---: | ---: |',
        ...rows,
      ].join('\n');
    })
    .join('\n\n');
}

/**
 * Auto from a live start: its animated frame against the best run of the levels table whose
 * animated frame fits the budget here (the software renderer's 100 ms), and what a newcomer sees.
 */
function autoRows(results) {
  const auto = (size) => results.runs?.find((r) => r.size === size && r.quality === 'auto');
  // Where none fits, the cheapest is the best Auto can do.
  const best = (size) => {
    const budget = auto(size)?.budgetMs;
    const runs = (results.runs ?? []).filter((r) => r.size === size && r.quality !== 'auto' && r.noise === 'baked');
    const fits = runs.filter((r) => r.animated.frameMs <= budget);
    if (!fits.length)
      return runs.length ? runs.reduce((a, b) => (b.animated.frameMs < a.animated.frameMs ? b : a)) : null;
    return fits.reduce((a, b) => (b.animated.ssim > a.animated.ssim ? b : a));
  };
  return [
    {
      measure:
        "Auto from a live start, animated: SSIM short of the best level and cycle whose animated frame fits Auto's budget here (100 ms on a software renderer; where none does, the cheapest)",
      value: (s) => (auto(s) && best(s) ? best(s).animated.ssim - auto(s).animated.ssim : null),
      target: goal('≤', 0.01),
      format: fixed(3),
    },
    {
      measure: 'The default page, Auto settled: its moving frame at its own interval against Reference (SSIM)',
      value: (s) => auto(s)?.newcomer?.ssim,
      target: goal('≥', 0.9, { at: ['1280x720'] }),
      format: fixed(3),
    },
    {
      measure: "The default page, Auto settled: its moving frame's grid figure (the worse axis)",
      value: (s) => (auto(s)?.newcomer ? Math.max(auto(s).newcomer.grid.x, auto(s).newcomer.grid.y) : null),
      target: goal('≤', 1.25, { at: ['1280x720'] }),
      format: fixed(2),
    },
  ];
}

/** The moving cloud's targets, then Auto's, the paused run's and, with --against, the costs'. */
function movingRows(results) {
  const paused = (size) => results.paused?.find((p) => p.size === size);
  return [
    ...(results.motion?.length ? motionRows(results) : []),
    ...(results.runs?.some((r) => r.quality === 'auto') ? autoRows(results) : []),
    {
      measure: "High, time paused, orbiting: frame time over the animated one's",
      value: (s) => paused(s)?.ratio,
      target: goal('≤', 1.2),
      format: fixed(2, ' ×'),
    },
    {
      measure: `High, then ${PAUSED.stopped} frames with the camera stopped: pixels that differ from renderAt`,
      value: (s) => paused(s)?.stopped.differingPixels,
      target: goal('=', 0, { text: '0' }),
      format: String,
    },
    ...(results.costs ? costRows(results) : []),
  ];
}

/** Each block of bench/README.md this run has data for, by marker name. */
function blocks(results) {
  const sizes = sizesOf(results);
  return {
    levels: results.runs?.length ? levelsTables(results) : null,
    bases: results.bases ? basesTable(results) : null,
    look: results.look?.length ? targetTable(lookRows(results), sizes) : null,
    motion: results.motion?.length || results.paused?.length ? targetTable(movingRows(results), sizes) : null,
    'motion-figures': results.motion?.some((m) => m.runs) ? motionTable(results) : null,
    layer: results.layer?.length ? targetTable(layerRows(results), sizes) : null,
    'layer-ceilings': results.layer?.some((l) => l.ceilings?.length) ? ceilingsTable(results) : null,
    'layer-motion': results.layer?.some((l) => l.motion) ? layerMotionTable(results) : null,
    load: results.load ? loadTable(results.load) : null,
  };
}

/** Every target measured, and whether it is met. */
function checks(results) {
  const groups = {
    look: results.look?.length ? lookRows(results) : [],
    motion: results.motion?.length || results.paused?.length ? movingRows(results) : [],
    layer: results.layer?.length ? layerRows(results) : [],
  };
  return Object.entries(groups).flatMap(([group, rows]) =>
    rows.flatMap((row) =>
      sizesOf(results)
        .map((size) => ({ group, size, measure: row.measure, target: row.target?.text, ...judge(row, size) }))
        .filter((c) => c.met !== null),
    ),
  );
}

if (LOAD_ONLY) {
  const load = await measureLoad();
  console.log(loadTable(load));
  writeLoad(load, { out: arg('out', 'bench/results.json'), readme: NO_README ? null : TABLES_PAGE });
  process.exit(0);
}
let results = README_FROM ? JSON.parse(readFileSync(README_FROM, 'utf8')) : await measure();
// A full run measures the first load too (after the rest, on the same build).
if (!README_FROM && !LAYER_ONLY && !BASES_ONLY && !MOTION_ONLY)
  results.load = { date: new Date().toISOString(), ...(await measureLoad()) };
let written = null;
if (!README_FROM) {
  results.checks = checks(results);
  const out = arg('out', 'bench/results.json');
  const took = results.seconds;
  written = out;
  // A layer-only (or motion-only, or bases-only) run replaces the layer's (the motion's, the paused
  // run's and the costs'; the bases') figures at its sizes in an earlier full run's file and keeps
  // the rest; a run under other flags or another browser goes beside it instead.
  const partial = LAYER_ONLY
    ? { keys: ['layer'], group: 'layer', name: 'layer' }
    : MOTION_ONLY
      ? { keys: ['motion', 'paused'], group: 'motion', name: 'motion' }
      : BASES_ONLY
        ? { keys: ['bases'], group: 'bases', name: 'bases' }
        : null;
  if (partial && existsSync(out)) {
    const full = JSON.parse(readFileSync(out, 'utf8'));
    const same =
      JSON.stringify(full.flags) === JSON.stringify(results.flags) &&
      full.browser === results.browser &&
      full.renderer === results.renderer;
    if (full.runs?.length && same) {
      const sizes = results.seconds.sizes ? Object.keys(results.seconds.sizes) : [];
      // The motion's entries before this table's form (one per level and interval) go.
      const keep = (key) => (l) => !sizes.includes(l.size) && (key !== 'motion' || l.runs);
      // The bases are one table for the machine, not one a size: a bases-only run replaces it.
      for (const key of partial.keys)
        full[key] = key === 'bases' ? results.bases : (full[key] ?? []).filter(keep(key)).concat(results[key]);
      if (MOTION_ONLY) {
        full.motionSequence = results.motionSequence;
        delete full.motionDts;
        if (results.costs) full.costs = results.costs;
      }
      const ours = (c) => c.group === partial.group && sizes.includes(c.size);
      full.checks = (full.checks ?? []).filter((c) => !ours(c)).concat(results.checks.filter(ours));
      full[`${partial.name}Run`] = {
        date: results.date,
        sizes,
        note: `these sizes of results.${partial.keys.join(' and results.')} are from this later --${partial.name}-only run`,
        seconds: results.seconds,
      };
      results = full;
    } else if (full.runs?.length) {
      written = out.replace(/(\.json)?$/, `.${partial.name}-only.json`);
      console.warn(`${out} was measured under other flags, browser or renderer: this run goes to ${written}`);
    }
  }
  writeFileSync(written, `${JSON.stringify(results, null, 2)}\n`);

  const pad = (s, n) => String(s).padStart(n);
  console.log(`\nRenderer: ${results.renderer}\nMachine: ${results.machine}; Chromium ${results.browser}`);
  console.log('\nsize      quality  noise       level    still ms  SSIM    animated ms  SSIM    bake ms');
  for (const r of LAYER_ONLY || MOTION_ONLY ? [] : results.runs) {
    console.log(
      `${r.size.padEnd(9)} ${r.quality.padEnd(8)} ${r.noise.padEnd(11)} ${r.level.padEnd(8)} ${pad(r.still.frameMs.toFixed(0), 8)}  ${r.still.ssim.toFixed(4)} ${pad(r.animated.frameMs.toFixed(1), 11)}  ${r.animated.ssim.toFixed(4)} ${pad(r.bake ? r.bake.ms.toFixed(0) : '', 8)}`,
    );
  }
  const { look, motion, layer, 'layer-ceilings': ceilings } = blocks(results);
  if (layer) console.log(`\nLayer\n${layer}`);
  if (ceilings) console.log(`\nWhat the layer's targets would take\n${ceilings}`);
  if (look) console.log(`\nLook\n${look}`);
  if (motion) console.log(`\nMotion\n${motion}`);
  if (results.motion?.some((m) => m.runs)) console.log(`\n${motionTable(results)}`);
  const missed = results.checks.filter((c) => !c.met);
  console.log(
    `\n${results.checks.length - missed.length} of ${results.checks.length} targets met${missed.length ? `; missed: ${missed.map((c) => `${c.measure} at ${c.size}`).join('; ')}` : ''}`,
  );
  const phase = Object.entries(took.sizes).map(
    ([size, p]) =>
      `${size}: ${Object.entries(p)
        .map(([k, s]) => `${k} ${s} s`)
        .join(', ')}`,
  );
  console.log(`\nwrote ${written}; the run took ${(took.total / 60).toFixed(1)} min (${phase.join('; ')})`);
}
// A layer-only run that went beside the full run's file leaves bench/README.md to that file's figures.
if (!NO_README && !((LAYER_ONLY || MOTION_ONLY || BASES_ONLY) && written !== arg('out', 'bench/results.json')))
  rewriteReadme(blocks(results));
