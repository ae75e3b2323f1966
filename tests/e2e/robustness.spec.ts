import { expect, test } from '@playwright/test';
import { diffFraction, frameCount, meanLuma, nextFrame, openApp, shoot, watch } from './helpers';

test('without WebGL2 the page says so in words', async ({ page }) => {
  const w = watch(page);
  await page.addInitScript(() => {
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      return type === 'webgl2' ? null : (original as (...a: unknown[]) => unknown).call(this, type, ...rest);
    } as typeof original;
  });
  await page.goto('?t=1');
  await expect(page.getByRole('alert')).toContainText('WebGL2');
  await expect(page.getByRole('alert')).toBeVisible();
  expect(w.errors).toEqual([]);
});

test('the scene survives a context loss and comes back the same', async ({ page }) => {
  await openApp(page, '?t=1');
  const before = await shoot(page);
  await page.evaluate(() => {
    const ext = window.noiseLab!.app.renderer.getContext().getExtension('WEBGL_lose_context')!;
    (window as unknown as { lose: WEBGL_lose_context }).lose = ext;
    ext.loseContext();
  });
  await page.waitForFunction(() => window.noiseLab!.app.renderer.getContext().isContextLost());
  const frame = await frameCount(page);
  await page.evaluate(() => (window as unknown as { lose: WEBGL_lose_context }).lose.restoreContext());
  await nextFrame(page, frame);
  const after = await shoot(page);
  expect(meanLuma(after)).toBeGreaterThan(10);
  expect(diffFraction(before, after)).toBeLessThan(0.01);
});

test('resizing follows the window', async ({ page }) => {
  await openApp(page, '?t=1');
  await page.setViewportSize({ width: 240, height: 150 });
  await page.waitForFunction(() => document.querySelector<HTMLCanvasElement>('#scene')!.width === 240);
  expect(await page.evaluate(() => document.querySelector<HTMLCanvasElement>('#scene')!.height)).toBe(150);
  expect(meanLuma(await shoot(page))).toBeGreaterThan(10);
});

test('the pixel ratio is clamped to 2', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 160, height: 100 }, deviceScaleFactor: 3 });
  const page = await context.newPage();
  await openApp(page, '?t=1&cloud.enabled=false');
  expect(
    await page.evaluate(() => [
      window.noiseLab!.app.renderer.getPixelRatio(),
      document.querySelector<HTMLCanvasElement>('#scene')!.width,
    ]),
  ).toEqual([2, 320]);
  await context.close();
});

test('dispose() lets go of everything it listened to: the store, the window and the document', async ({ page }) => {
  await page.addInitScript(() => {
    // Which listeners window and document hold, as they come and go (removing an absent one is a no-op).
    const live = new Map<string, Set<unknown>>();
    (window as unknown as { liveListeners: Map<string, Set<unknown>> }).liveListeners = live;
    const key = (t: EventTarget, type: string) => `${t === window ? 'window' : 'document'}:${type}`;
    const add = EventTarget.prototype.addEventListener,
      remove = EventTarget.prototype.removeEventListener;
    EventTarget.prototype.addEventListener = function (
      this: EventTarget,
      type: string,
      fn: unknown,
      ...rest: unknown[]
    ) {
      if (this === window || this === document) {
        const k = key(this, type);
        if (!live.has(k)) live.set(k, new Set());
        live.get(k)!.add(fn);
      }
      return (add as (...a: unknown[]) => void).call(this, type, fn, ...rest);
    } as typeof add;
    EventTarget.prototype.removeEventListener = function (
      this: EventTarget,
      type: string,
      fn: unknown,
      ...rest: unknown[]
    ) {
      if (this === window || this === document) live.get(key(this, type))?.delete(fn);
      return (remove as (...a: unknown[]) => void).call(this, type, fn, ...rest);
    } as typeof remove;
  });
  await openApp(page, '?t=1&cloud.quality=low');
  const result = await page.evaluate(async () => {
    const { app } = window.noiseLab!;
    const live = (window as unknown as { liveListeners: Map<string, Set<unknown>> }).liveListeners;
    const snapshot = () =>
      JSON.stringify(
        [...live]
          .map(([k, fns]) => [k, fns.size])
          .filter(([, n]) => n !== 0)
          .sort(),
      );
    const before = { store: app.store.listenerCount, events: snapshot() };
    // A second app on its own canvas, sharing the page's store, drawn once and then disposed.
    const canvas = document.createElement('canvas');
    document.body.append(canvas);
    const Lab = app.constructor as new (c: HTMLCanvasElement, s: typeof app.store, t: number | null) => typeof app;
    const second = new Lab(canvas, app.store, 1);
    second.view.avoid([document.body]);
    await second.renderAt(1);
    const during = { store: app.store.listenerCount, events: snapshot() };
    second.dispose();
    canvas.remove();
    // The store still drives the first app, and nothing of the second one hears it.
    window.noiseLab!.set('planet.octaves', 3);
    return { before, during, after: { store: app.store.listenerCount, events: snapshot() } };
  });
  expect(result.during.store).toBeGreaterThan(result.before.store);
  expect(result.during.events).not.toBe(result.before.events);
  expect(result.after).toEqual(result.before);
});
