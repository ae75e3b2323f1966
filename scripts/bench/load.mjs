// The first load (`npm run bench -- --load-only`, and part of every full `npm run bench`): every chunk the build emits,
// raw and gzipped (gzip -9), and whether the page loads it first; and the time from navigation to
// the first drawn frame at 640x360, with the parts of the first frame the app measures itself
// (User Timing, `noise-lab:*`: src/gpu/boot-timing.ts). Each load is a fresh browser context, so
// nothing is cached. Writes `load` into bench/results.json and the bench:load table of bench/README.md.
//
//   npm run bench -- --load-only
//   node scripts/bench/load.mjs --dist /tmp/old-dist --no-write     another build, printed only
import { chromium } from '@playwright/test';
import { existsSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { TABLES_PAGE } from './readme.mjs';
import { preview } from 'vite';
import { executablePath, flags } from './browser.mjs';
import { median } from './config.mjs';

/** The budget's size, and the size the issue's 4.8 s was measured at. */
export const LOAD_SIZES = [
  [640, 360],
  [1280, 720],
];
const LOADS = 5;
/** The first frame's parts, in the order the app draws them. */
const PARTS = [
  'app',
  'ui',
  'planet-bake',
  'cloud-bake',
  'cloud-shadow',
  'planet-draw',
  'cloud-march',
  'composite',
  'first-frame-finish',
];

/** Each script the build emits, its size raw and gzipped, and whether index.html loads it (or preloads it) first. */
export function chunkSizes(dist = 'dist') {
  const html = readFileSync(join(dist, 'index.html'), 'utf8');
  const first = new Set([...html.matchAll(/(?:src|href)="\.?\/?(assets\/[^"]+\.js)"/g)].map((m) => m[1]));
  const assets = join(dist, 'assets');
  return readdirSync(assets)
    .filter((f) => f.endsWith('.js'))
    .map((f) => {
      const bytes = readFileSync(join(assets, f));
      return {
        file: `assets/${f}`,
        raw: statSync(join(assets, f)).size,
        gzip: gzipSync(bytes, { level: 9 }).length,
        first: first.has(`assets/${f}`),
      };
    })
    .sort((a, b) => Number(b.first) - Number(a.first) || b.gzip - a.gzip);
}

/** Open the app `loads` times, each in a fresh context: navigation to the first frame, and its parts, in ms. */
export async function firstFrames(browser, base, [width, height], loads = LOADS) {
  const runs = [];
  for (let i = 0; i < loads; i++) {
    const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: 1 });
    const page = await context.newPage();
    // When the canvas first says it has drawn a frame (data-frame, set as each frame ends): a
    // build without the app's own marks is measured the same way.
    await page.addInitScript(() => {
      new MutationObserver((_, observer) => {
        const canvas = document.querySelector('#scene');
        if (!canvas) return;
        observer.disconnect();
        new MutationObserver((__, o) => {
          window.__firstFrameAt = performance.now();
          o.disconnect();
        }).observe(canvas, { attributes: true, attributeFilter: ['data-frame'] });
      }).observe(document, { childList: true, subtree: true });
    });
    await page.goto(base);
    await page.waitForFunction(() => window.__firstFrameAt !== undefined, null, { timeout: 120_000 });
    runs.push(
      await page.evaluate(() => {
        const nav = performance.getEntriesByType('navigation')[0];
        const script = performance.getEntriesByType('resource').find((e) => /\/assets\/index-[\w-]+\.js$/.test(e.name));
        const parts = {};
        for (const e of performance.getEntriesByType('measure'))
          if (e.name.startsWith('noise-lab:') && !(e.name.slice(10) in parts)) parts[e.name.slice(10)] = e.duration;
        return {
          firstFrameMs: window.__firstFrameAt,
          // From the script's arrival to the boot's first line: parsing and running the bundle's modules.
          scriptMs: script?.responseEnd ?? nav.responseEnd,
          bootMs: performance.getEntriesByName('noise-lab:boot')[0]?.startTime ?? null,
          parts,
        };
      }),
    );
    await context.close();
  }
  const parts = {};
  for (const name of PARTS) {
    const values = runs.map((r) => r.parts[name]).filter((v) => v !== undefined);
    if (values.length) parts[name] = median(values);
  }
  const boot = runs.filter((r) => r.bootMs !== null);
  return {
    size: `${width}x${height}`,
    loads,
    firstFrameMs: median(runs.map((r) => r.firstFrameMs)),
    runsMs: runs.map((r) => r.firstFrameMs),
    scriptArrivedMs: median(runs.map((r) => r.scriptMs)),
    bootStartMs: boot.length ? median(boot.map((r) => r.bootMs)) : null,
    parts,
  };
}

/** The chunks and the first frames of the build in `dist`, served under /noise-lab/ as on Pages. */
export async function measureLoad({ dist = 'dist' } = {}) {
  const server = await preview({
    preview: { port: 0, host: '127.0.0.1' },
    build: { outDir: dist },
    base: '/noise-lab/',
    logLevel: 'silent',
  });
  const browser = await chromium.launch({ executablePath, args: flags });
  try {
    const base = server.resolvedUrls.local[0];
    const firstFrame = [];
    for (const size of LOAD_SIZES) firstFrame.push(await firstFrames(browser, base, size));
    return { chunks: chunkSizes(dist), firstFrame };
  } finally {
    await browser.close();
    await server.close();
  }
}

const kib = (bytes) => (bytes / 1024).toFixed(1);

/** bench/README.md's table: each chunk, then the first frame and its parts. */
export function loadTable(load) {
  const rows = load.chunks.map(
    (c) =>
      `| \`${c.file.replace(/-[\w-]{8}\.js$/, '-*.js')}\` | ${c.first ? 'first load' : 'when asked for'} | ${kib(c.raw)} | ${kib(c.gzip)} |`,
  );
  const firstLoad = load.chunks.filter((c) => c.first).reduce((n, c) => n + c.gzip, 0);
  const frames = load.firstFrame.map((f) => {
    const parts = Object.entries(f.parts)
      .map(([name, ms]) => `${name} ${ms.toFixed(0)}`)
      .join(', ');
    return `At ${f.size}: ${f.firstFrameMs.toFixed(0)} ms (median of ${f.loads} fresh loads: ${f.runsMs.map((ms) => ms.toFixed(0)).join(', ')}); the script had arrived at ${f.scriptArrivedMs.toFixed(0)} ms${f.bootStartMs === null ? '' : ` and the boot began at ${f.bootStartMs.toFixed(0)} ms`}; the first frame's parts, median ms: ${parts || '(not measured by this build)'}.`;
  });
  return [
    '| Chunk | Loaded | Raw KiB | Gzipped KiB (gzip -9) |',
    '| --- | --- | ---: | ---: |',
    ...rows,
    '',
    `First load: ${kib(firstLoad)} KiB gzipped (budget 200). From navigation to the first drawn frame:`,
    '',
    ...frames.map((f) => `- ${f}`),
  ].join('\n');
}

/** Put `load` into the results file (kept as it is otherwise) and its table into bench/README.md. */
export function writeLoad(load, { out = 'bench/results.json', readme = TABLES_PAGE } = {}) {
  const results = existsSync(out) ? JSON.parse(readFileSync(out, 'utf8')) : {};
  results.load = { date: new Date().toISOString(), ...load };
  writeFileSync(out, `${JSON.stringify(results, null, 2)}\n`);
  if (!readme) return;
  const text = readFileSync(readme, 'utf8');
  const block = /^(<!-- bench:load -->\n)[\s\S]*?^(<!-- \/bench:load -->)$/m;
  if (!block.test(text)) throw new Error(`${readme} has no <!-- bench:load --> … <!-- /bench:load --> lines`);
  writeFileSync(
    readme,
    text.replace(block, (_, open, close) => `${open}\n${loadTable(load)}\n\n${close}`),
  );
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const arg = (name, fallback) => {
    const i = process.argv.indexOf(`--${name}`);
    return i > 0 ? process.argv[i + 1] : fallback;
  };
  const load = await measureLoad({ dist: arg('dist', 'dist') });
  console.log(loadTable(load));
  if (!process.argv.includes('--no-write')) writeLoad(load);
}
