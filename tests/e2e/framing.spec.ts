import { expect, test, type Page } from '@playwright/test';
import { differenceMask, openApp, openPanel, shoot, toScreen } from './helpers';

interface Box {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

const rectOf = (page: Page, selector: string): Promise<Box> =>
  page.locator(selector).evaluate((el) => {
    const r = el.getBoundingClientRect();
    return { left: r.left, top: r.top, right: r.right, bottom: r.bottom };
  });

const inside = (mask: Uint8Array, width: number, box: Box): number => {
  let n = 0;
  for (let y = Math.max(0, Math.floor(box.top)); y < Math.ceil(box.bottom); y++) {
    for (let x = Math.max(0, Math.floor(box.left)); x < Math.min(width, Math.ceil(box.right)); x++) n += mask[y * width + x] ?? 0;
  }
  return n;
};

/** The frame as it is, then with only the planet, then with nothing: where each one drew. */
async function masks(page: Page): Promise<{ planet: Uint8Array; cloud: Uint8Array; width: number }> {
  const t = 2;
  const frame = async (planet: boolean, cloud: boolean) => {
    await page.evaluate(([p, c, time]) => (window.noiseLab!.set('planet.enabled', p), window.noiseLab!.set('cloud.enabled', c), window.noiseLab!.renderAt(time)), [planet, cloud, t] as const);
    return shoot(page);
  };
  const both = await frame(true, true), planet = await frame(true, false), empty = await frame(false, false);
  return { planet: differenceMask(planet, empty, 3), cloud: differenceMask(both, planet, 3), width: both.width };
}

// Weather twice: from the link (the camera is built with the layer), and chosen after the box was
// framed (the shape's change must reframe: without it, 305 of the shell's pixels lie under the analysis overlay).
for (const [width, height, look, later] of [[1280, 720, '', false], [1600, 900, '', false], [1920, 1080, '', false], [1280, 720, 'Weather', false], [1280, 720, 'Weather', true]] as const) {
  test(`at ${width}×${height} the planet and the whole cloud${look ? ` (${look}'s layer${later ? ', chosen after opening' : ''})` : ''} lie clear of the panel and the analysis overlay`, async ({ page }) => {
    await page.setViewportSize({ width, height });
    await openApp(page, `?t=2&cloud.quality=low${look && !later ? `&preset=${look}` : ''}`);
    if (later) expect(await page.evaluate((name) => window.noiseLab!.preset(name), look)).toBe(true);
    // The overlay's size settles once its first analysis is drawn.
    await expect(page.locator('#analysis')).toHaveAttribute('data-shown', /octaves/);
    await expect(page.locator('#analysis')).toHaveAttribute('open', '');
    await expect(page.locator('.lil-gui.lil-root')).not.toHaveClass(/lil-closed/);
    const panel = await rectOf(page, '.lil-gui.lil-root');
    const analysis = await rectOf(page, '#analysis');
    const m = await masks(page);
    const count = (mask: Uint8Array) => mask.reduce((a, b) => a + b, 0);
    expect(count(m.planet)).toBeGreaterThan(20_000);
    expect(count(m.cloud)).toBeGreaterThan(5_000);
    for (const [name, mask] of [['planet', m.planet], ['cloud', m.cloud]] as const) {
      expect(inside(mask, m.width, panel), `${name} under the panel`).toBe(0);
      expect(inside(mask, m.width, analysis), `${name} under the analysis overlay`).toBe(0);
    }
  });
}

test('orbiting turns about the planet\'s centre, which stays where the framing put it; closing the panel reframes', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await openApp(page, '?t=2&cloud.quality=low');
  const centre = async () => ({ ...(await toScreen(page, [[0, 0, 0]]))[0]!, framing: await page.evaluate(() => ({ ...window.noiseLab!.app.view.framing })) });
  const start = await centre();
  // Off the canvas's middle: the panel's side is given up.
  expect(start.x).toBeLessThan(640 - 60);
  expect(start.x).toBeCloseTo(start.framing.x, 3);
  for (const from of [[2.5, 1, 2.5], [-3, -0.5, 1], [0.2, 3.5, 0.5]]) {
    await page.evaluate((p) => window.noiseLab!.app.view.lookFrom(p), from);
    const now = await centre();
    expect(now.x).toBeCloseTo(start.x, 3);
    expect(now.y).toBeCloseTo(start.y, 3);
  }
  await page.locator('.lil-gui.lil-root > .lil-title').click();
  await expect.poll(async () => (await centre()).x).toBeGreaterThan(start.x + 40);
  await openPanel(page);
  await expect.poll(async () => (await centre()).x).toBeCloseTo(start.x, 3);
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 1 });

  test('the panel starts closed and the whole planet shows; opened, the panel scrolls within the screen', async ({ page }) => {
    await openApp(page, '?t=2&cloud.quality=low');
    const root = page.locator('.lil-gui.lil-root');
    await expect(root).toHaveClass(/lil-closed/);
    const title = await rectOf(page, '.lil-gui.lil-root');
    const m = await masks(page);
    let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity, n = 0;
    m.planet.forEach((v, i) => {
      if (!v) return;
      n++;
      const x = i % m.width, y = Math.floor(i / m.width);
      minX = Math.min(minX, x); maxX = Math.max(maxX, x); minY = Math.min(minY, y); maxY = Math.max(maxY, y);
    });
    // All of it: clear of every edge and of the title bar, and a good part of the width.
    expect(minX).toBeGreaterThan(4);
    expect(maxX).toBeLessThan(390 - 4);
    expect(minY).toBeGreaterThan(title.bottom);
    expect(maxY).toBeLessThan(844 - 4);
    expect((maxX - minX) / 390).toBeGreaterThan(0.45);
    expect(n).toBeGreaterThan(0.6 * (Math.PI / 4) * (maxX - minX) * (maxY - minY));

    await root.locator(':scope > .lil-title').tap();
    await expect(root).not.toHaveClass(/lil-closed/);
    const open = await rectOf(page, '.lil-gui.lil-root');
    expect(open.bottom).toBeLessThanOrEqual(844);
    const list = root.locator(':scope > .lil-children');
    const { scrollHeight, clientHeight } = await list.evaluate((el) => ({ scrollHeight: el.scrollHeight, clientHeight: el.clientHeight }));
    expect(scrollHeight).toBeGreaterThan(clientHeight);
    // The last control can be reached by scrolling the panel, not the page.
    const last = root.locator('.lil-gui > .lil-title', { hasText: 'Share & save' });
    await last.scrollIntoViewIfNeeded();
    const box = (await last.boundingBox())!;
    // To the pixel: scrolling may leave it on a half pixel.
    expect(Math.floor(box.y + box.height)).toBeLessThanOrEqual(844);
    expect(await page.evaluate(() => window.scrollY)).toBe(0);
  });
});
