// Records what Auto sees in the live loop at each step it may choose (a level and its reuse cycle:
// each frame's interval and GPU time, `seconds` a step, Auto held there), into
// tests/unit/fixtures/auto-frames-NAME.json, keyed `level/cycle`,
// which the unit test of Auto replays (tests/unit/quality.test.ts). On SwiftShader: NAME
// swiftshader; with --gpu on a GPU: gpu.
//
//   npm run build && node scripts/bench/auto-frames.mjs [--gpu] [--seconds 6] [--name gpu]
import { chromium } from '@playwright/test';
import { writeFileSync } from 'node:fs';
import { preview } from 'vite';
import { GPU, executablePath, flags } from './browser.mjs';
import { arg } from './config.mjs';

const seconds = Number(arg('seconds', 6));
// Every step of Auto's ladder (src/model/quality.ts LADDER); on SwiftShader not Ultra's shorter cycles,
// which a software renderer never reaches (a frame of each takes seconds here).
const STEPS = ['low/16', 'medium/16', 'high/16', 'high/4', 'ultra/16', ...(GPU ? ['ultra/4', 'ultra/1'] : [])];
const name = arg('name', GPU ? 'gpu' : 'swiftshader');
const server = await preview({
  preview: { port: 0, host: '127.0.0.1' },
  build: { outDir: arg('dist', 'dist') },
  base: '/noise-lab/',
  logLevel: 'silent',
});
const browser = await chromium.launch({ executablePath, args: flags });
try {
  const page = await browser.newPage({ viewport: { width: 640, height: 360 }, deviceScaleFactor: 1 });
  await page.goto(server.resolvedUrls.local[0]);
  await page.waitForFunction(() => Number(document.querySelector('#scene')?.dataset.frame) > 0);
  const recorded = await page.evaluate(
    async ([ms, steps]) => {
      const { app } = window.noiseLab;
      const frames = {};
      let level = null;
      // Auto is asked about every frame, as in the loop, but held at the level being recorded.
      app.auto.observe = (frame) => {
        if (level)
          frames[level].push({
            intervalMs: +frame.intervalMs.toFixed(3),
            gpuMs: frame.gpuMs == null ? null : +frame.gpuMs.toFixed(3),
          });
        return false;
      };
      for (const l of steps) {
        const [at, cycle] = l.split('/');
        app.auto.hold({ level: at, cycle: Number(cycle) });
        app.applyQuality();
        level = null;
        // The level's first frames compile its shaders: not what Auto judges it by.
        await new Promise((r) => setTimeout(r, 1500));
        frames[l] = [];
        level = l;
        await new Promise((r) => setTimeout(r, ms));
      }
      return { renderer: app.rendererName(), frames };
    },
    [seconds * 1000, STEPS],
  );
  const out = `tests/unit/fixtures/auto-frames-${name}.json`;
  writeFileSync(
    out,
    `${JSON.stringify({ recorded: new Date().toISOString(), browser: browser.version(), size: '640x360', ...recorded }, null, 1)}\n`,
  );
  console.log(
    `${out} on ${recorded.renderer}: ${STEPS.map((l) => `${l} ${recorded.frames[l].length} frames`).join(', ')}`,
  );
} finally {
  await browser.close();
  await server.close();
}
