import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import * as THREE from 'three';
import { gridFigure, maskedSsim } from '../../scripts/cloud-metrics.mjs';
import { differenceMask, diffFraction, meanLuma, openApp, runLive, runPaused, shoot } from './helpers';

/** The erosion's baked texture: 64³ half floats, alongside the basis's. */
const EROSION_BYTES = 64 ** 3 * 2;

/** Bytes a texel, per channel count of a three.js format and per component type. */
const CHANNELS: Record<number, number> = { [THREE.RedFormat]: 1, [THREE.RGFormat]: 2, [THREE.RGBAFormat]: 4 };
const COMPONENT_BYTES: Record<number, number> = {
  [THREE.UnsignedByteType]: 1,
  [THREE.HalfFloatType]: 2,
  [THREE.FloatType]: 4,
};

/**
 * The GPU memory the cloud's textures hold, from the objects it holds: each texture's width ×
 * height × depth × its format's channels × its type's bytes.
 */
async function gpuMemory(
  page: Page,
): Promise<{ baked: number; bakedCount: number; basis: number; targets: number; canvas: string }> {
  const found = await page.evaluate(() => {
    type Target = {
      width: number;
      height: number;
      depth: number;
      textures: { format: number; type: number }[];
      depthBuffer: boolean;
    } | null;
    const cloud = window.noiseLab!.app.cloud as unknown as {
      bake: { targets: Target[]; erosion: Target };
      marchTarget: Target;
      resolve: { history: Target[]; correctionTarget: Target };
      shadow: { target: Target };
    };
    const list = (ts: Target[]) =>
      ts
        .filter((t) => t !== null)
        .map((t) => ({
          width: t!.width,
          height: t!.height,
          depth: t!.depth,
          depthBuffer: t!.depthBuffer,
          textures: t!.textures.map((x) => ({ format: x.format, type: x.type })),
        }));
    const c = window.noiseLab!.app.canvas;
    return {
      baked: list([...cloud.bake.targets, cloud.bake.erosion]),
      targets: list([cloud.marchTarget, ...cloud.resolve.history, cloud.resolve.correctionTarget, cloud.shadow.target]),
      canvas: `${c.width}×${c.height}`,
    };
  });
  type Found = (typeof found)['baked'];
  const bytes = (t: Found[number]) => {
    let n = 0;
    for (const x of t.textures) {
      expect(CHANNELS[x.format], `format ${x.format}`).toBeDefined();
      expect(COMPONENT_BYTES[x.type], `type ${x.type}`).toBeDefined();
      n += t.width * t.height * t.depth * CHANNELS[x.format]! * COMPONENT_BYTES[x.type]!;
    }
    // A depth buffer, where one is asked for: 4 bytes a pixel.
    return n + (t.depthBuffer ? t.width * t.height * 4 : 0);
  };
  const sum = (ts: Found) => ts.reduce((s, t) => s + bytes(t), 0);
  return {
    baked: sum(found.baked),
    bakedCount: found.baked.length,
    basis: bytes(found.baked[0]!),
    targets: sum(found.targets),
    canvas: found.canvas,
  };
}

/** Largest channel difference at each pixel, over the pixels in `mask` (all if none). */
function errors(a: PNG, b: PNG, mask?: Uint8Array): { mean: number; over: (level: number) => number } {
  const d: number[] = [];
  for (let i = 0; i < a.width * a.height; i++) {
    if (mask && !mask[i]) continue;
    d.push(Math.max(...[0, 1, 2].map((c) => Math.abs(a.data[i * 4 + c]! - b.data[i * 4 + c]!))));
  }
  return {
    mean: d.reduce((s, x) => s + x, 0) / d.length,
    over: (level) => d.filter((x) => x > level).length / d.length,
  };
}

/**
 * High with a cycle of 16 at t = 2, planet off, at `width`×`height`: the panel put away (H) and the
 * analysis hidden, so the cloud is framed in the whole canvas, as the bench's motion runs have it.
 */
async function openFramed(page: Page, width: number, height: number, cycle = 16): Promise<void> {
  await page.setViewportSize({ width, height });
  await openApp(page, `?t=2&planet.enabled=false&view.autoRotate=false&cloud.quality=high&cloud.cycle=${cycle}`);
  await page.evaluate(async () => {
    window.noiseLab!.gui.hide();
    document.querySelector<HTMLElement>('#analysis')!.style.display = 'none';
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  });
}

/** The march's own output, with MARCH_STATS: how many pixels it marched, and where. */
async function marchedPixels(
  page: Page,
  draw: 'still' | 'temporal',
): Promise<{ rays: number; width: number; height: number; maxX: number; maxY: number }> {
  return page.evaluate(async (draw) => {
    const { app } = window.noiseLab!;
    const material = app.cloud.mesh.material;
    material.defines.MARCH_STATS = '';
    material.needsUpdate = true;
    if (draw === 'still') await window.noiseLab!.renderAt(2);
    else await window.noiseLab!.renderSequence(2, 0.1, 1);
    const { data, width, height } = app.readCloudTarget();
    let rays = 0,
      maxX = -1,
      maxY = -1;
    for (let i = 0; i < width * height; i++) {
      if (data[i * 4]! === 0) continue;
      rays++;
      maxX = Math.max(maxX, i % width);
      maxY = Math.max(maxY, Math.floor(i / width));
    }
    delete material.defines.MARCH_STATS;
    material.needsUpdate = true;
    return { rays, width, height, maxX, maxY };
  }, draw);
}

test.describe('temporal reuse', () => {
  // Each block starts the cycle at a phase of its own (cycle.glsl's blockPhase): in one frame the
  // blocks march every pixel of a block in about equal shares, so no grid of fresh dots shows.
  for (const [cycle, side] of [
    [16, 4],
    [4, 2],
  ] as const) {
    test(`with a cycle of ${cycle}, one frame's blocks march each of the ${side * side} pixels of a block in about equal shares`, async ({
      page,
    }) => {
      // 640×360: High's cloud target is 320×180, enough blocks for each share to be seen.
      await page.setViewportSize({ width: 640, height: 360 });
      await openApp(
        page,
        `?t=2&planet.enabled=false&cloud.density=20&cloud.coverage=0.9&cloud.quality=high&cloud.cycle=${cycle}`,
      );
      const shares = await page.evaluate(async () => {
        const { app } = window.noiseLab!;
        const material = app.cloud.mesh.material;
        material.defines.MARCH_STATS = '';
        material.needsUpdate = true;
        await window.noiseLab!.renderSequence(2, 0.1, 1);
        const { data } = app.readCloudTarget();
        const count = new Map<number, number>();
        let blocks = 0;
        for (let i = 0; i < data.length; i += 4) {
          if (data[i]! === 0) continue;
          blocks++;
          count.set(data[i + 3]!, (count.get(data[i + 3]!) ?? 0) + 1);
        }
        return { blocks, shares: [...count.entries()].map(([at, n]) => [at, n / blocks] as const) };
      });
      expect(shares.blocks).toBeGreaterThan(200);
      // 1 + x + 4y for each pixel of the block.
      const positions = Array.from({ length: side * side }, (_, k) => 1 + (k % side) + 4 * Math.floor(k / side));
      expect(shares.shares.map(([at]) => at).sort((a, b) => a - b)).toEqual(positions);
      // Each between half and one and a half of its even share (measured: 0.67 to 1.32 at 16, 0.95 to 1.04 at 4).
      for (const [at, share] of shares.shares)
        expect(Math.abs(share * side * side - 1), `pixel ${at}`).toBeLessThan(0.5);
    });
  }

  // Each cycle: one pixel of each 4×4 block a frame, of each 2×2, or every pixel.
  for (const [cycle, side] of [
    [16, 4],
    [4, 2],
    [1, 1],
  ] as const) {
    test(`with a cycle of ${cycle}, a frame while time runs marches one pixel in ${cycle}; a still frame marches them all`, async ({
      page,
    }) => {
      await openApp(page, `?t=2&planet.enabled=false&cloud.quality=high&cloud.cycle=${cycle}`);
      const still = await marchedPixels(page, 'still');
      // Time ran in the loop before the frame: the march's target must still hold that frame's alone.
      await runLive(page);
      const partial = await marchedPixels(page, 'temporal');
      expect(still.rays).toBeGreaterThan(3000);
      expect(partial.rays / still.rays).toBeGreaterThan(0.85 / cycle);
      expect(partial.rays / still.rays).toBeLessThan(1.15 / cycle);
      // Packed into the corner block grid, one texel per block.
      expect(partial.maxX).toBeLessThan(Math.ceil(still.width / side));
      expect(partial.maxY).toBeLessThan(Math.ceil(still.height / side));
      // Off, every frame marches every pixel.
      await page.evaluate(() => window.noiseLab!.set('cloud.temporal', false));
      expect((await marchedPixels(page, 'temporal')).rays).toBe(still.rays);
    });
  }

  // The box, and the layer (whose history is turned back with the planet between t = 7 and t = 2);
  // and a cycle of 4, whose 4 frames cover every pixel.
  for (const [look, cycle] of [
    ['', 16],
    ['Weather', 16],
    ['', 4],
  ] as const) {
    test(`with time standing still, ${cycle} frames cover every pixel: the ${cycle}th matches the full march exactly, the one before does not${look ? ` (${look}'s layer)` : ''}`, async ({
      page,
    }) => {
      await openApp(page, `?t=2&cloud.quality=high&cloud.cycle=${cycle}${look ? `&preset=${look}` : ''}`);
      await page.evaluate(() => window.noiseLab!.renderAt(2));
      const converged = await shoot(page);
      const after = async (n: number) => {
        // Start from another time's history, so only frames at t = 2 can make the picture; and
        // with time running in the loop, so the sequence's last frame is what the canvas keeps.
        await page.evaluate(() => window.noiseLab!.renderAt(7));
        await runLive(page);
        await page.evaluate((n) => window.noiseLab!.renderSequence(2, 0, n), n);
        return shoot(page);
      };
      expect(diffFraction(await after(cycle - 1), converged, 0)).toBeGreaterThan(0);
      expect(diffFraction(await after(cycle), converged, 0)).toBe(0);
    });
  }

  test('with time paused, a moving camera reuses the march as animation does, and 16 frames after it stops the picture is the full march', async ({
    page,
  }) => {
    // The live loop: no ?t=, time paused.
    await openApp(
      page,
      '?animation.paused=true&view.autoRotate=false&planet.enabled=false&cloud.quality=high&cloud.cycle=16',
    );
    const settled = () =>
      page.waitForFunction(
        async () => {
          const frame = () => Number(document.querySelector<HTMLCanvasElement>('#scene')!.dataset.frame);
          const before = frame();
          await new Promise((r) => setTimeout(r, 600));
          return frame() === before;
        },
        null,
        { timeout: 60_000 },
      );
    await settled();
    // Every draw of the cloud from here on: its stride, whether the resolve took the history as
    // it is (nothing changed), and whether a turn of the camera came just before it.
    await page.evaluate(() => {
      const cloud = window.noiseLab!.app.cloud as unknown as {
        render: (...a: unknown[]) => void;
        resolve: { stride: { value: number }; material: { uniforms: { uStill: { value: boolean } } } };
      };
      const log: { stride: number; still: boolean; turned: boolean }[] = [];
      (window as unknown as { draws: typeof log }).draws = log;
      const render = cloud.render.bind(cloud);
      cloud.render = (...args) => {
        render(...args);
        log.push({
          stride: cloud.resolve.stride.value,
          still: cloud.resolve.material.uniforms.uStill.value,
          turned: (window as unknown as { turned: boolean }).turned,
        });
        (window as unknown as { turned: boolean }).turned = false;
      };
    });
    // Orbit as a drag does, a turn a frame: the next turn once the loop has drawn this one (it
    // keeps one frame in flight, so a frame may take more than one animation frame).
    await page.evaluate(async () => {
      const frame = (): number => Number(document.querySelector<HTMLCanvasElement>('#scene')!.dataset.frame);
      for (let i = 0; i < 6; i++) {
        const before = frame();
        window.noiseLab!.app.view.orbit(1);
        (window as unknown as { turned: boolean }).turned = true;
        while (frame() === before) await new Promise((r) => requestAnimationFrame(r));
      }
    });
    await settled();
    const draws = await page.evaluate(
      () => (window as unknown as { draws: { stride: number; still: boolean; turned: boolean }[] }).draws,
    );
    const moving = draws.filter((d) => d.turned);
    // Each frame after a turn marched one pixel of each 4×4 block, with the camera's motion.
    expect(moving.length).toBe(6);
    expect(moving.every((d) => d.stride === 4 && !d.still)).toBe(true);
    // Stopped: 16 more frames, each adding exact pixels to the history as it is, then the loop rests.
    const after = draws.slice(draws.lastIndexOf(moving[5]!) + 1);
    expect(after.length).toBe(16);
    expect(after.every((d) => d.stride === 4 && d.still)).toBe(true);
    const live = await shoot(page);
    await page.evaluate(() => window.noiseLab!.renderAt(window.noiseLab!.app.time));
    const full = await shoot(page);
    expect(diffFraction(live, full, 0)).toBe(0);
  });

  test('renderAt gives the converged picture whatever came before: after a moving sequence, the same pixels', async ({
    page,
  }) => {
    await openApp(page, '?t=2&cloud.quality=high&view.autoRotate=false');
    const start = await page.evaluate(async () => {
      await window.noiseLab!.renderAt(2);
      return window.noiseLab!.app.camera.position.toArray();
    });
    const first = await shoot(page);
    await page.evaluate(async (start) => {
      const { app } = window.noiseLab!;
      await app.renderSequence(4, 0.2, 10, { orbit: 2 });
      app.view.lookFrom(start);
      await window.noiseLab!.renderAt(2);
    }, start);
    expect(diffFraction(first, await shoot(page), 0)).toBe(0);
  });

  test('orbiting and billowing leave no ghosts: 24 frames in, the picture stays close to the full march at that time and camera', async ({
    page,
  }) => {
    await openApp(page, '?t=2&cloud.quality=high&cloud.cycle=16&view.autoRotate=false');
    const run = async (dt: number, orbit: number, unclamped = false) => {
      await page.evaluate((unclamped) => {
        const { app } = window.noiseLab!;
        const resolve = (
          app.cloud as unknown as { resolve: { material: { defines: Record<string, unknown>; needsUpdate: boolean } } }
        ).resolve.material;
        if (unclamped) resolve.defines.HISTORY_UNCLAMPED = '';
        else delete resolve.defines.HISTORY_UNCLAMPED;
        resolve.needsUpdate = true;
        app.view.reset();
        return window.noiseLab!.renderAt(2);
      }, unclamped);
      // From the converged picture, with the loop drawing (converging it, paused), then the
      // sequence: the picture read must be the sequence's last, not one the loop drew after it.
      await runPaused(page);
      const t = await page.evaluate(
        async ([dt, orbit]) => {
          await window.noiseLab!.app.renderSequence(2, dt, 24, { orbit });
          return 2 + 23 * dt;
        },
        [dt, orbit] as const,
      );
      const last = await shoot(page);
      await page.evaluate((t) => window.noiseLab!.renderAt(t), t);
      const still = await shoot(page);
      await page.evaluate(() => window.noiseLab!.set('cloud.enabled', false));
      await page.evaluate((t) => window.noiseLab!.renderAt(t), t);
      const mask = differenceMask(still, await shoot(page), 2);
      await page.evaluate(() => window.noiseLab!.set('cloud.enabled', true));
      return errors(last, still, mask);
    };
    // A 30 fps animation, turning half a degree a frame: a few levels off (the history is
    // resampled each frame, and up to 15 frames old), and few pixels a ghost's 48 levels off.
    // The cloud's edges are crisp, so the pixels where they have moved a fraction of a pixel
    // since they were marched are the ones far off (5.5, 4.2% and 0.4% here).
    const gentle = await run(1 / 30, 0.5);
    // At 60 frames a second, and with time paused while the camera turns, the clamp is widened
    // (clipExpansion): a ghost gets further past the new samples' range, and must still be rare.
    const quick = await run(1 / 60, 1);
    const turning = await run(0, 3);
    expect(gentle.mean).toBeLessThan(6);
    expect(gentle.over(24)).toBeLessThan(0.06);
    expect(gentle.over(48)).toBeLessThan(0.008);
    // Measured: 5.4 and 0.3% at 1/60 s, 1° a frame; 2.8% turning 3° a frame (the corner clamp,
    // BLOCK_CLAMP: 0.9% and 2.5%; a clamp on this frame's samples alone: 4.5% and 8.2%).
    expect(quick.mean).toBeLessThan(6);
    expect(quick.over(48)).toBeLessThan(0.008);
    expect(turning.over(48)).toBeLessThan(0.035);
    // Turning 3° a frame while the cloud billows ten times faster: the clamp keeps most of it.
    const fast = await run(0.3, 3);
    expect(fast.over(48)).toBeLessThan(0.08);
    // Without the clamp the same run keeps more of the old frames.
    const unclamped = await run(0.3, 3, true);
    expect(unclamped.over(48)).toBeGreaterThan(fast.over(48) * 1.2);
  });

  test('at 60 frames a second the moving cloud keeps its detail: the last of 1.2 s of frames against its own still', async ({
    page,
  }) => {
    // 320×180, planet off, orbiting 5° a second; the still is drawn at the last frame's time and camera.
    await openFramed(page, 320, 180);
    const dt = 1 / 60,
      frames = 73;
    await page.evaluate(
      async ([dt, frames]) => {
        const { app } = window.noiseLab!;
        app.view.reset();
        await window.noiseLab!.renderAt(2);
        await app.renderSequence(2, dt!, frames!, { orbit: 5 * dt! });
      },
      [dt, frames],
    );
    const last = await shoot(page);
    const end = 2 + (frames - 1) * dt;
    await page.evaluate((t) => window.noiseLab!.renderAt(t), end);
    const still = await shoot(page);
    await page.evaluate(async (t) => {
      window.noiseLab!.set('cloud.enabled', false);
      await window.noiseLab!.renderAt(t);
    }, end);
    const cloud = differenceMask(still, await shoot(page), 2);
    // The history clamped to the range of new samples 4 pixels apart flattened the detail between
    // them: 0.90 here; widened by half its range at this frame rate, 0.95.
    expect(maskedSsim(last, still, cloud)).toBeGreaterThan(0.93);
  });

  test('a sequence starts the cycle over: the same sequence twice, from the same picture, draws the same pixels', async ({
    page,
  }) => {
    await openApp(page, '?t=2&planet.enabled=false&view.autoRotate=false&cloud.quality=high&cloud.cycle=16');
    const sequence = async () => {
      const step = await page.evaluate(async () => {
        const { app } = window.noiseLab!;
        app.view.reset();
        await window.noiseLab!.renderAt(2);
        await app.renderSequence(2, 0.1, 5, { orbit: 0.5 });
        return (app.cloud.resolve as unknown as { cycle: { value: number } }).cycle.value;
      });
      return { step, picture: await shoot(page) };
    };
    const first = await sequence();
    // Five frames from the cycle's first step: the last marched its fifth.
    expect(first.step).toBe(4);
    const again = await sequence();
    expect(again.step).toBe(4);
    expect(diffFraction(first.picture, again.picture, 0)).toBe(0);
  });

  // High's cloud target at 640×360 is 320×180: a cycle of 16's 4×4 blocks are 8 canvas pixels
  // apart, a cycle of 4's 2×2 blocks 4.
  // The corner clamp's figure shows the measure sees a grid where there is one: 3.6 at a cycle
  // of 16, 1.62 at 4. A grid of fresh dots (every 2×2 block at one phase) reads 1.19 at 4, under
  // the limit: the shares test above is the one that sees it.
  for (const [cycle, period, clampedAbove] of [
    [16, 8, 1.6],
    [4, 4, 1.45],
  ] as const)
    test(`the moving cloud shows no grid at a cycle of ${cycle}: at 0.1 s a frame its luma steps do not repeat with the ${period}-pixel block, where the corner clamp (one range a block) made them`, async ({
      page,
    }) => {
      // 640×360, planet off, as the bench's motion runs.
      await openFramed(page, 640, 360, cycle);
      const dt = 0.1,
        end = 3.2,
        degrees = 0.5;
      await page.evaluate((t) => window.noiseLab!.renderAt(t), end);
      const own = await shoot(page);
      await page.evaluate(async (t) => {
        window.noiseLab!.set('cloud.enabled', false);
        await window.noiseLab!.renderAt(t);
      }, end);
      const cloud = differenceMask(own, await shoot(page), 2);
      await page.evaluate(() => window.noiseLab!.set('cloud.enabled', true));
      // The worse of two lengths three frames apart (which pixels were marched last), either axis.
      const worst = async (blockClamp: boolean) => {
        const figures: number[] = [];
        for (const frames of [13, 16]) {
          await page.evaluate(
            async ({ frames, dt, end, degrees, blockClamp }) => {
              const { app } = window.noiseLab!;
              const m = app.cloud.resolve.material;
              if (blockClamp) m.defines.BLOCK_CLAMP = '';
              else delete m.defines.BLOCK_CLAMP;
              m.needsUpdate = true;
              app.view.reset();
              app.view.orbit(-(frames - 1) * degrees);
              const t0 = end - (frames - 1) * dt;
              await window.noiseLab!.renderAt(t0);
              await app.renderSequence(t0, dt, frames, { orbit: degrees });
            },
            { frames, dt, end, degrees, blockClamp },
          );
          const g = gridFigure(await shoot(page), cloud, period);
          figures.push(g.x!, g.y!);
        }
        return Math.max(...figures);
      };
      // Measured at a cycle of 16: 1.20 (Reference's own reads 1.06 here, High's still 1.17); with
      // the corner clamp, 3.6 (its samples are no longer at the blocks' corners).
      const ours = await worst(false);
      const clamped = await worst(true);
      console.log(`cycle ${cycle}: grid figure ${ours.toFixed(2)}, with the corner clamp ${clamped.toFixed(2)}`);
      expect(ours).toBeLessThan(1.3);
      expect(clamped).toBeGreaterThan(clampedAbove);
    });

  test('Reference and temporal reuse off draw every frame in full: a sequence ends on the still picture', async ({
    page,
  }) => {
    for (const query of ['cloud.quality=high&cloud.temporal=false', 'cloud.quality=reference']) {
      await openApp(page, `?t=1&${query}&view.autoRotate=false`);
      const frame = await page.evaluate(async (fast) => {
        await window.noiseLab!.renderSequence(1, 0.25, fast ? 3 : 2, { orbit: 1 });
        return window.noiseLab!.app.frozenTime!;
      }, query.includes('high'));
      const last = await shoot(page);
      await page.evaluate((t) => window.noiseLab!.renderAt(t), frame);
      expect(diffFraction(last, await shoot(page), 0), query).toBe(0);
    }
  });
});

test.describe('baked noise', () => {
  test('Reference marches procedural noise though Noise source says baked; High reads the texture', async ({
    page,
  }) => {
    await openApp(page, '?t=1&cloud.quality=reference');
    const state = () =>
      page.evaluate(() => {
        const { app } = window.noiseLab!;
        return {
          source: window.noiseLab!.params.cloud.noiseSource,
          baked: app.cloud.baked,
          define: 'BAKED_NOISE' in app.cloud.mesh.material.defines,
        };
      });
    expect(await state()).toEqual({ source: 'baked', baked: false, define: false });
    await page.evaluate(() => (window.noiseLab!.set('cloud.quality', 'high'), window.noiseLab!.renderAt(1)));
    expect(await state()).toEqual({ source: 'baked', baked: true, define: true });
  });

  test('draws the same cloud as the procedural noise, re-bakes only when the basis or the seed changes, and its baked noise stays within 32 MB', async ({
    page,
  }) => {
    await openApp(page, '?t=2&planet.enabled=false&cloud.quality=high');
    const state = () =>
      page.evaluate(() => {
        const { cloud } = window.noiseLab!.app;
        return { baked: cloud.baked, bake: cloud.lastBake };
      });
    const first = await state();
    expect(first.baked).toBe(true);
    const baked = await shoot(page);
    await page.evaluate(() => (window.noiseLab!.set('cloud.noiseSource', 'procedural'), window.noiseLab!.renderAt(2)));
    const procedural = await shoot(page);
    expect((await state()).baked).toBe(false);
    // Close to the noise it stores: trilinear filtering between 6 texels a cell.
    const same = errors(baked, procedural);
    expect(same.over(24)).toBeLessThan(0.002);
    // Another seed is another cloud: far more than that.
    await page.evaluate(() => (window.noiseLab!.set('cloud.seed', 7), window.noiseLab!.renderAt(2)));
    expect(errors(await shoot(page), procedural).over(24)).toBeGreaterThan(0.01);

    await page.evaluate(() => (window.noiseLab!.set('cloud.noiseSource', 'baked'), window.noiseLab!.renderAt(2)));
    const reseeded = await state();
    expect(reseeded.bake).not.toEqual(first.bake);
    // Counted from the textures the cloud holds, by their real size, format and type: the baked
    // noise (the basis read, the one the next bake goes into, and the erosion's 64³), which the
    // 32 MB is for; and the render targets (march, history, correction, shadow map), which grow with the
    // canvas and are logged beside it.
    const held = await gpuMemory(page);
    console.log(
      `cloud GPU memory: baked ${(held.baked / 2 ** 20).toFixed(2)} MiB, render targets ${(held.targets / 2 ** 20).toFixed(2)} MiB at ${held.canvas}`,
    );
    expect(held.bakedCount).toBe(3);
    expect(reseeded.bake!.bytes).toBe(held.baked);
    expect(held.baked).toBeLessThanOrEqual(32 * 2 ** 20);
    // What the app reports for its first bake, with one basis texture, is what it held then.
    expect(first.bake!.bytes).toBe(held.baked - held.basis);
    // Octaves are applied when the texture is read: no bake.
    const before = await page.evaluate(() => window.noiseLab!.app.cloud.lastBake);
    await page.evaluate(() => (window.noiseLab!.set('cloud.octaves', 3), window.noiseLab!.renderAt(2)));
    expect(
      await page.evaluate(
        (b) =>
          window.noiseLab!.app.cloud.lastBake === b ||
          JSON.stringify(window.noiseLab!.app.cloud.lastBake) === JSON.stringify(b),
        before,
      ),
    ).toBe(true);
  });

  test('while time runs a re-bake is spread over frames, the old texture read until the new one is done', async ({
    page,
  }) => {
    await openApp(page, '?t=2&cloud.quality=low');
    const progress = await page.evaluate(async () => {
      const { app } = window.noiseLab!;
      const cloud = app.cloud as unknown as {
        bake: { slice: number | null };
        uniforms: { uBakedNoise: { value: unknown } };
      };
      const read = cloud.uniforms.uBakedNoise.value;
      window.noiseLab!.set('cloud.seed', 3);
      const seen: [number | null, boolean][] = [];
      for (let i = 0; i < 9; i++) {
        await app.renderSequence(2 + i * 0.05, 0, 1);
        seen.push([cloud.bake.slice, cloud.uniforms.uBakedNoise.value === read]);
      }
      return seen;
    });
    // 192 slices, 24 a frame: eight frames, the old texture read for the first seven.
    expect(progress.slice(0, 7)).toEqual([1, 2, 3, 4, 5, 6, 7].map((k) => [24 * k, true]));
    expect(progress[7]).toEqual([null, false]);
    expect(progress[8]).toEqual([null, false]);
  });

  test('Gabor is baked over 8 cells, even for Reference, and draws a cloud of its own', async ({ page }) => {
    await openApp(page, '?t=2&planet.enabled=false&cloud.quality=low');
    const perlin = await shoot(page);
    await page.evaluate(() => (window.noiseLab!.set('cloud.basis', 'gabor'), window.noiseLab!.renderAt(2)));
    const state = () =>
      page.evaluate(() => {
        const { cloud } = window.noiseLab!.app;
        return { baked: cloud.baked, define: cloud.mesh.material.defines.BAKED_NOISE, bytes: cloud.lastBake?.bytes };
      });
    // 8 cells at 8 texels a cell: 64³ half floats, and the erosion's.
    expect(await state()).toEqual({ baked: true, define: 8, bytes: 64 ** 3 * 2 + EROSION_BYTES });
    const gabor = await shoot(page);
    expect(diffFraction(perlin, gabor, 24)).toBeGreaterThan(0.02);
    // Still a cloud: something drawn over the sky's dark background.
    expect(meanLuma(gabor)).toBeGreaterThan(meanLuma(perlin) * 0.5);
    await page.evaluate(() => (window.noiseLab!.set('cloud.quality', 'reference'), window.noiseLab!.renderAt(2)));
    expect((await state()).baked).toBe(true);
  });

  test("the cloud's Period sets the lattice it bakes and computes over", async ({ page }) => {
    await openApp(page, '?t=2&planet.enabled=false&cloud.quality=low&cloud.period=4');
    const state = () =>
      page.evaluate(() => {
        const { cloud } = window.noiseLab!.app;
        const d = cloud.mesh.material.defines;
        return {
          period: d.NOISE_PERIOD,
          tile: 'TILE_OCTAVES' in d,
          baked: d.BAKED_NOISE,
          bytes: cloud.lastBake?.bytes,
        };
      });
    // 4 cells at 6 texels a cell.
    expect(await state()).toEqual({ period: 4, tile: true, baked: 4, bytes: 24 ** 3 * 2 + EROSION_BYTES });
    const four = await shoot(page);
    await page.evaluate(() => (window.noiseLab!.set('cloud.period', 0), window.noiseLab!.renderAt(2)));
    expect(await state()).toEqual({ period: 32, tile: false, baked: 32, bytes: 192 ** 3 * 2 + EROSION_BYTES });
    expect(diffFraction(four, await shoot(page), 24)).toBeGreaterThan(0.01);
    // Simplex does not tile: its Period is ignored (and greyed out in the panel).
    await page.evaluate(
      () => (
        window.noiseLab!.set('cloud.basis', 'simplex'),
        window.noiseLab!.set('cloud.period', 4),
        window.noiseLab!.renderAt(2)
      ),
    );
    expect(await page.evaluate(() => 'TILE_OCTAVES' in window.noiseLab!.app.cloud.mesh.material.defines)).toBe(false);
  });
});

test("Ultra's still is the full march at the canvas's resolution: within SSIM 0.97 of Reference, where High is not", async ({
  page,
}) => {
  await page.setViewportSize({ width: 320, height: 180 });
  const picture = async (quality: string): Promise<PNG> => {
    await openApp(page, `?t=2&planet.enabled=false&view.autoRotate=false&cloud.quality=${quality}`);
    await page.evaluate(() => window.noiseLab!.renderAt(2));
    return shoot(page);
  };
  const reference = await picture('reference');
  await page.evaluate(async () => {
    window.noiseLab!.set('cloud.enabled', false);
    await window.noiseLab!.renderAt(2);
  });
  const cloud = differenceMask(reference, await shoot(page), 2);
  const ultra = await picture('ultra');
  expect(await page.evaluate(() => [window.noiseLab!.app.level, window.noiseLab!.app.cloud.baked])).toEqual([
    'ultra',
    false,
  ]);
  // Measured: Ultra 0.995, High 0.86.
  expect(maskedSsim(ultra, reference, cloud)).toBeGreaterThan(0.97);
  expect(maskedSsim(await picture('high'), reference, cloud)).toBeLessThan(0.95);
});
