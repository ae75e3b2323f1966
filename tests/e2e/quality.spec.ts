import { expect, test, type Page } from '@playwright/test';
import { openApp } from './helpers';

interface MarchStats {
  /** Pixels whose ray entered the box. */
  rays: number;
  steps: number;
  /** Rays that marched fewer samples than the level's steps (an early exit). */
  short: number;
  /** Rays that skipped the noise somewhere as empty space. */
  skipping: number;
  /** Rays that did not start half a step into the box (jittered). */
  jittered: number;
}

/** Draw the cloud with the march's own counts in place of its colour (cloud.frag's MARCH_STATS). */
async function marchStats(page: Page, quality: string): Promise<MarchStats> {
  // Planet off, so every ray runs through the whole box; a dense cloud, so rays could stop early.
  await openApp(page, `?t=2&planet.enabled=false&cloud.density=20&cloud.coverage=0.9&cloud.quality=${quality}`);
  return page.evaluate(async () => {
    const { app } = window.noiseLab!;
    const material = app.cloud.mesh.material;
    material.defines.MARCH_STATS = '';
    material.needsUpdate = true;
    await window.noiseLab!.renderAt(2);
    const { data } = app.readCloudTarget();
    const steps = app.cloud.uniforms.uSteps.value as number;
    const s = { rays: 0, steps, short: 0, skipping: 0, jittered: 0 };
    for (let i = 0; i < data.length; i += 4) {
      if (data[i]! === 0) continue; // the ray missed the box
      s.rays++;
      if (data[i]! < steps) s.short++;
      if (data[i + 1]! > 0) s.skipping++;
      if (Math.abs(data[i + 2]! - 127.5) > 1) s.jittered++;
    }
    return s;
  });
}

test('Reference marches every step of every ray, from the same half-step start, evaluating the noise at each', async ({
  page,
}) => {
  const reference = await marchStats(page, 'reference');
  expect(reference.steps).toBe(128);
  expect(reference.rays).toBeGreaterThan(5000);
  expect([reference.short, reference.skipping, reference.jittered]).toEqual([0, 0, 0]);
  // The same measure sees all three at High, where they are on: it can fail.
  const high = await marchStats(page, 'high');
  expect(high.short / high.rays, 'early exit').toBeGreaterThan(0.05);
  expect(high.skipping / high.rays, 'empty-space skipping').toBeGreaterThan(0.5);
  expect(high.jittered / high.rays, 'jitter').toBeGreaterThan(0.5);
});

test("while time runs on Auto, the loop hands Auto each frame's interval and the GPU time of its level", async ({
  page,
}) => {
  await openApp(page, '?cloud.quality=auto&view.autoRotate=false');
  const samples = await page.evaluate(async () => {
    const { app } = window.noiseLab!;
    const seen: { intervalMs: number; gpuMs?: number | null }[] = [];
    const auto = app.auto!;
    const observe = auto.observe.bind(auto);
    auto.observe = (frame, now) => (seen.push({ ...frame }), observe(frame, now));
    await new Promise((r) => setTimeout(r, 2500));
    return seen;
  });
  expect(samples.length).toBeGreaterThan(5);
  for (const s of samples) expect(s.intervalMs).toBeGreaterThan(0);
  // SwiftShader offers the timer extension here: Auto is judging by GPU time, not by the interval.
  const timed = samples.filter((s) => typeof s.gpuMs === 'number' && s.gpuMs > 0);
  expect(timed.length / samples.length).toBeGreaterThan(0.5);
});

test("Auto's cycle reaches the march: held at High with a cycle of 4, the loop's moving frame marches a quarter of the rays a still one does", async ({
  page,
}) => {
  // Time runs (no ?t=), so the loop draws with temporal reuse; the planet off so every ray crosses the box.
  await openApp(
    page,
    '?cloud.quality=auto&cloud.cycle=auto&view.autoRotate=false&planet.enabled=false&cloud.density=20&cloud.coverage=0.9',
  );
  const r = await page.evaluate(async () => {
    const { app } = window.noiseLab!;
    const material = app.cloud.mesh.material;
    material.defines.MARCH_STATS = '';
    material.needsUpdate = true;
    app.auto!.hold({ level: 'high', cycle: 4 });
    app.applyQuality();
    const canvas = app.canvas;
    const rays = (): number => {
      const { data } = app.readCloudTarget();
      let n = 0;
      for (let i = 0; i < data.length; i += 4) if (data[i]! > 0) n++;
      return n;
    };
    // The loop's next frames: read each right after the loop drew it, in the same animation frame.
    const frame = (): Promise<void> =>
      new Promise((done) => {
        const seen = canvas.dataset.frame;
        const wait = (): void => void (canvas.dataset.frame !== seen ? done() : requestAnimationFrame(wait));
        requestAnimationFrame(wait);
      });
    const moving: number[] = [];
    for (let i = 0; i < 4; i++) {
      await frame();
      moving.push(rays());
    }
    const dataset = { quality: canvas.dataset.quality, cycle: canvas.dataset.cycle };
    await window.noiseLab!.renderAt(2);
    return { moving, still: rays(), dataset };
  });
  expect(r.dataset).toEqual({ quality: 'high', cycle: '4' });
  expect(r.still).toBeGreaterThan(2000);
  // One pixel of each 2×2 block (a cycle of 16 would march one in 16).
  for (const n of r.moving) expect(Math.abs(n / r.still - 1 / 4), `${n} of ${r.still}`).toBeLessThan(0.03);
});
