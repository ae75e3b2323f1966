import { expect, test } from '@playwright/test';
import { diffFraction, openApp, runLive, shoot } from './helpers';

test('frames at the same frozen time are identical; another time differs', async ({ page }) => {
  await openApp(page, '?t=3');
  const a = await shoot(page);
  await page.evaluate(() => window.noiseLab!.renderAt(3));
  const b = await shoot(page);
  expect(diffFraction(a, b, 0)).toBe(0);
  await page.evaluate(() => window.noiseLab!.renderAt(9));
  const c = await shoot(page);
  expect(diffFraction(a, c)).toBeGreaterThan(0.01);
});

test('the cloud billows over time on its own (planet hidden, nothing rotates)', async ({ page }) => {
  await openApp(page, '?t=0&planet.enabled=false');
  const a = await shoot(page);
  await page.evaluate(() => window.noiseLab!.renderAt(4));
  expect(diffFraction(a, await shoot(page))).toBeGreaterThan(0.01);
});

test('the picture moves when time is not frozen', async ({ page }) => {
  await openApp(page, '?');
  const a = await shoot(page);
  await page.waitForTimeout(1500);
  const b = await shoot(page);
  expect(diffFraction(a, b)).toBeGreaterThan(0.005);
  // Pause holds it still, once the cloud's reuse has marched its cycle's last pixels (a frame each
  // step of the cycle Auto has picked, which takes longer on a loaded machine: wait for them, not
  // for a fixed time).
  const { paused, cycle } = await page.evaluate(() => {
    window.noiseLab!.set('animation.paused', true);
    return { paused: window.noiseLab!.app.frame, cycle: window.noiseLab!.app.cycle };
  });
  await page.waitForFunction(([f, n]) => window.noiseLab!.app.frame >= f! + n!, [paused, cycle]);
  const c = await shoot(page);
  await page.waitForTimeout(800);
  expect(diffFraction(c, await shoot(page), 0)).toBe(0);
});

test('renderSequence draws n frames as the loop would, orbiting between them, and leaves the last one frozen', async ({
  page,
}) => {
  // Time running in the loop first: it was converging its own picture, and must not draw over the sequence's.
  await openApp(page, '?cloud.quality=low');
  await runLive(page);
  const result = await page.evaluate(async () => {
    const { app } = window.noiseLab!;
    const angle = () => Math.atan2(app.camera.position.x, app.camera.position.z);
    const a0 = angle(),
      y0 = app.camera.position.y;
    const before = app.frame;
    const ms = await window.noiseLab!.renderSequence(1, 0.25, 4, { orbit: 5 });
    return {
      ms,
      frozen: app.frozenTime,
      turned: ((angle() - a0) * 180) / Math.PI,
      dy: app.camera.position.y - y0,
      drawn: app.frame - before,
      frame: app.frame,
    };
  });
  // Its four frames, and none of the loop's after them.
  expect(result.drawn).toBe(4);
  expect(result.ms).toHaveLength(4);
  for (const ms of result.ms) expect(ms).toBeGreaterThan(0);
  expect(result.frozen).toBe(1.75);
  // Three turns between four frames, about the vertical axis.
  expect(result.turned).toBeCloseTo(15, 6);
  expect(result.dy).toBeCloseTo(0, 9);
  // The loop does not draw over the last frame (cloud.spec.ts compares it with the still one).
  const last = await shoot(page);
  await page.waitForTimeout(500);
  expect(await page.evaluate(() => window.noiseLab!.app.frame)).toBe(result.frame);
  expect(diffFraction(last, await shoot(page), 0)).toBe(0);
});

test('renderSequence refuses bad arguments with a clear error', async ({ page }) => {
  await openApp(page, '?t=0&cloud.quality=low');
  const errors = await page.evaluate(async () => {
    const calls: [number, number, number, unknown][] = [
      [0, 0.1, 0, {}],
      [0, 0.1, 2.5, {}],
      [NaN, 0.1, 2, {}],
      [0, Infinity, 2, {}],
      [0, 0.1, 2, { orbit: 'left' }],
    ];
    const out: string[] = [];
    for (const [t0, dt, n, o] of calls) {
      try {
        await window.noiseLab!.renderSequence(t0, dt, n, o as { orbit?: number });
        out.push('no error');
      } catch (e) {
        out.push((e as Error).message);
      }
    }
    return out;
  });
  expect(errors[0]).toMatch(/n must be a whole number of frames from 1/);
  expect(errors[1]).toMatch(/n must be a whole number/);
  expect(errors[2]).toMatch(/t0 must be a finite number/);
  expect(errors[3]).toMatch(/dt must be a finite number/);
  expect(errors[4]).toMatch(/orbit must be a finite number/);
});

test.describe('time that loops', () => {
  test('with a loop, the frame at t and at t + loop are the same, the spinning planet too; half a loop on differs', async ({
    page,
  }) => {
    await openApp(page, '?t=1.3&animation.loop=4&cloud.quality=low');
    const a = await shoot(page);
    await page.evaluate(() => window.noiseLab!.renderAt(5.3));
    expect(diffFraction(a, await shoot(page), 1)).toBe(0);
    await page.evaluate(() => window.noiseLab!.renderAt(13.3));
    expect(diffFraction(a, await shoot(page), 1)).toBe(0);
    await page.evaluate(() => window.noiseLab!.renderAt(3.3));
    expect(diffFraction(a, await shoot(page))).toBeGreaterThan(0.01);
    // Without the loop, t + 4 is another picture.
    await page.evaluate(() => (window.noiseLab!.set('animation.loop', 0), window.noiseLab!.renderAt(1.3)));
    const b = await shoot(page);
    await page.evaluate(() => window.noiseLab!.renderAt(5.3));
    expect(diffFraction(b, await shoot(page))).toBeGreaterThan(0.01);
  });

  test('no frame jumps: across the loop’s end the cloud changes no more than between any two frames', async ({
    page,
  }) => {
    await openApp(page, '?t=0&animation.loop=3&planet.enabled=false&cloud.quality=low');
    const frames: Awaited<ReturnType<typeof shoot>>[] = [];
    for (const t of [2.2, 2.4, 2.6, 2.8, 3.0, 3.2, 3.4]) {
      await page.evaluate((time) => window.noiseLab!.renderAt(time), t);
      frames.push(await shoot(page));
    }
    const steps = frames.slice(1).map((f, i) => diffFraction(frames[i]!, f, 4));
    const wrap = steps[3]!; // 2.8 to 3.0, where the loop comes round
    const others = steps.filter((_, i) => i !== 3);
    for (const s of steps) expect(s).toBeGreaterThan(0);
    expect(wrap).toBeLessThan(1.5 * Math.max(...others));
    // A jump for scale: from 2.8 straight back to the loop's middle.
    await page.evaluate(() => window.noiseLab!.renderAt(1.5));
    expect(diffFraction(frames[3]!, await shoot(page), 4)).toBeGreaterThan(2 * Math.max(...others));
  });
});
