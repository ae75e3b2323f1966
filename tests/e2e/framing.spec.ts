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

/** Fingers dragged by touch events (CDP), each in 8 steps on a straight line from its start to its end. */
async function fingers(page: Page, from: [number, number][], to: [number, number][]): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  const at = (k: number) =>
    from.map(([x, y], id) => ({ x: x + ((to[id]![0] - x) * k) / 8, y: y + ((to[id]![1] - y) * k) / 8, id }));
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
  for (let k = 1; k <= 8; k++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(k) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

const inside = (mask: Uint8Array, width: number, box: Box): number => {
  let n = 0;
  for (let y = Math.max(0, Math.floor(box.top)); y < Math.ceil(box.bottom); y++) {
    for (let x = Math.max(0, Math.floor(box.left)); x < Math.min(width, Math.ceil(box.right)); x++)
      n += mask[y * width + x] ?? 0;
  }
  return n;
};

/** The frame as it is, then with only the planet, then with nothing: where each one drew. */
async function masks(page: Page): Promise<{ planet: Uint8Array; cloud: Uint8Array; width: number }> {
  const t = 2;
  const frame = async (planet: boolean, cloud: boolean) => {
    await page.evaluate(
      ([p, c, time]) => (
        window.noiseLab!.set('planet.enabled', p),
        window.noiseLab!.set('cloud.enabled', c),
        window.noiseLab!.renderAt(time)
      ),
      [planet, cloud, t] as const,
    );
    return shoot(page);
  };
  const both = await frame(true, true),
    planet = await frame(true, false),
    empty = await frame(false, false);
  return { planet: differenceMask(planet, empty, 3), cloud: differenceMask(both, planet, 3), width: both.width };
}

// Weather twice: from the link (the camera is built with the layer), and chosen after the box was
// framed (the shape's change must reframe: without it, 305 of the shell's pixels lie under the analysis overlay).
for (const [width, height, look, later] of [
  [1280, 720, '', false],
  [1600, 900, '', false],
  [1920, 1080, '', false],
  [1280, 720, 'Weather', false],
  [1280, 720, 'Weather', true],
] as const) {
  test(`at ${width}×${height} the planet and the whole cloud${look ? ` (${look}'s layer${later ? ', chosen after opening' : ''})` : ''} lie clear of the panel and the analysis overlay`, async ({
    page,
  }) => {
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
    for (const [name, mask] of [
      ['planet', m.planet],
      ['cloud', m.cloud],
    ] as const) {
      expect(inside(mask, m.width, panel), `${name} under the panel`).toBe(0);
      expect(inside(mask, m.width, analysis), `${name} under the analysis overlay`).toBe(0);
    }
  });
}

test("orbiting turns about the planet's centre, which stays where the framing put it; closing the panel reframes", async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await openApp(page, '?t=2&cloud.quality=low');
  const centre = async () => ({
    ...(await toScreen(page, [[0, 0, 0]]))[0]!,
    framing: await page.evaluate(() => ({ ...window.noiseLab!.app.view.framing })),
  });
  const start = await centre();
  // Off the canvas's middle: the panel's side is given up.
  expect(start.x).toBeLessThan(640 - 60);
  expect(start.x).toBeCloseTo(start.framing.x, 3);
  for (const from of [
    [2.5, 1, 2.5],
    [-3, -0.5, 1],
    [0.2, 3.5, 0.5],
  ]) {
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

  /** The planet's box on screen, and the share of the scene (planet and cloud) under `over`. */
  const sceneAround = async (page: Page, over: Box) => {
    // The frames are shot with the overlays hidden (the sheet too: it is opaque), so what it covers counts.
    const m = await masks(page);
    let minX = Infinity,
      maxX = -Infinity,
      minY = Infinity,
      maxY = -Infinity,
      n = 0;
    m.planet.forEach((v, i) => {
      if (!v) return;
      n++;
      const x = i % m.width,
        y = Math.floor(i / m.width);
      minX = Math.min(minX, x);
      maxX = Math.max(maxX, x);
      minY = Math.min(minY, y);
      maxY = Math.max(maxY, y);
    });
    return {
      minX,
      maxX,
      minY,
      maxY,
      n,
      under: covered(
        m.planet.map((p, i) => p | m.cloud[i]!),
        m.width,
        [over],
      ),
    };
  };
  /** The sheet once its height and the framing have settled (a short transition, then a frame). */
  const settled = async (page: Page, state: string): Promise<Box> => {
    await expect(page.locator('#sheet')).toHaveAttribute('data-state', state);
    await page.waitForTimeout(400);
    return rectOf(page, '#sheet');
  };

  test('the panel and the analysis are one sheet: closed and half leave the whole scene in view, full scrolls to the last control', async ({
    page,
  }) => {
    await openApp(page, '?t=2&cloud.quality=low');
    expect(
      await page.evaluate(() =>
        ['.lil-gui.lil-root', '#analysis'].map((s) =>
          document.querySelector('#sheet .sheet-body')!.contains(document.querySelector(s)),
        ),
      ),
    ).toEqual([true, true]);
    const handle = page.locator('#sheet .sheet-handle');
    for (const [state, height] of [
      ['closed', 44],
      ['half', 422],
    ] as const) {
      if (state === 'half') await handle.tap();
      const sheet = await settled(page, state);
      expect(sheet.top).toBeCloseTo(844 - height, 0);
      const s = await sceneAround(page, sheet);
      // All of the planet: clear of every edge and of the sheet, and a good part of the width.
      expect(s.minX, state).toBeGreaterThan(4);
      expect(s.maxX, state).toBeLessThan(390 - 4);
      expect(s.minY, state).toBeGreaterThan(4);
      expect(s.maxY, state).toBeLessThan(sheet.top);
      expect((s.maxX - s.minX) / 390, state).toBeGreaterThan(0.45);
      expect(s.n, state).toBeGreaterThan(0.6 * (Math.PI / 4) * (s.maxX - s.minX) * (s.maxY - s.minY));
      expect(s.under, `${state}: the scene under the sheet`).toBe(0);
    }
    // Half, with the analysis open in it: its title shows in the sheet, and the scene stays clear.
    await page.locator('#analysis summary').tap();
    await expect(page.locator('#analysis')).toHaveAttribute('data-shown', /octaves/);
    const half = await settled(page, 'half');
    expect((await rectOf(page, '#analysis summary')).top).toBeGreaterThan(half.top);
    expect((await sceneAround(page, half)).under).toBe(0);

    await handle.tap();
    const full = await settled(page, 'full');
    expect(full.bottom).toBeLessThanOrEqual(844);
    const body = page.locator('#sheet .sheet-body');
    const { scrollHeight, clientHeight } = await body.evaluate((el) => ({
      scrollHeight: el.scrollHeight,
      clientHeight: el.clientHeight,
    }));
    expect(scrollHeight).toBeGreaterThan(clientHeight);
    // The last control can be reached by scrolling the sheet, not the page.
    const last = page.locator('.lil-gui > .lil-title', { hasText: 'Share & save' });
    await last.scrollIntoViewIfNeeded();
    const box = (await last.boundingBox())!;
    // To the pixel: scrolling may leave it on a half pixel.
    expect(Math.floor(box.y + box.height)).toBeLessThanOrEqual(844);
    expect(await page.evaluate(() => window.scrollY)).toBe(0);
    await handle.tap();
    await settled(page, 'closed');
  });

  test("the sheet's handle follows a finger, and let go it settles at the nearest of closed, half and full", async ({
    page,
  }) => {
    await openApp(page, '?t=2&cloud.quality=low');
    const drag = (from: number, to: number) => fingers(page, [[195, from]], [[195, to]]);
    // The handle is the sheet's top 44 px: its middle is 22 px below the sheet's top.
    await drag(844 - 22, 500); // 366 px tall: nearest half (422)
    expect((await settled(page, 'half')).top).toBeCloseTo(422, 0);
    await drag(422 + 22, 120); // 746 px: nearest full (836)
    expect((await settled(page, 'full')).top).toBeCloseTo(8, 0);
    await drag(8 + 22, 790); // 76 px: nearest closed
    expect((await settled(page, 'closed')).top).toBeCloseTo(800, 0);
    // A tap is not a drag: one state on.
    await page.locator('#sheet .sheet-handle').tap();
    await settled(page, 'half');
    // A mouse's drag ends in a click on the handle: that click moves it no further.
    await page.mouse.move(195, 422 + 22);
    await page.mouse.down();
    await page.mouse.move(195, 100, { steps: 8 });
    await page.mouse.up();
    expect((await settled(page, 'full')).top).toBeCloseTo(8, 0);
  });

  test.describe('held sideways, 844×390', () => {
    test.use({ viewport: { width: 844, height: 390 } });

    test('the sheet opens from the right: closed and half leave the whole scene in view, and a drag across settles at the nearest state', async ({
      page,
    }) => {
      await openApp(page, '?t=2&cloud.quality=low');
      await expect(page.locator('#sheet')).toHaveClass(/side/);
      for (const [state, width] of [
        ['closed', 44],
        ['half', 422],
      ] as const) {
        if (state === 'half') await page.locator('#sheet .sheet-handle').tap();
        const sheet = await settled(page, state);
        expect([sheet.left, sheet.top, sheet.bottom]).toEqual([844 - width, 0, 390]);
        const s = await sceneAround(page, sheet);
        expect(s.minX, state).toBeGreaterThan(4);
        expect(s.maxX, state).toBeLessThan(sheet.left);
        expect(s.minY, state).toBeGreaterThan(4);
        expect(s.maxY, state).toBeLessThan(390 - 4);
        expect(s.n, state).toBeGreaterThan(0.6 * (Math.PI / 4) * (s.maxX - s.minX) * (s.maxY - s.minY));
        expect(s.under, `${state}: the scene under the sheet`).toBe(0);
      }
      // Closed, the planet is as large as on a desktop: the overlays no longer squeeze it.
      await page.locator('#sheet .sheet-handle').tap();
      await page.locator('#sheet .sheet-handle').tap();
      await settled(page, 'closed');
      expect(await page.evaluate(() => window.noiseLab!.app.view.framing.scale)).toBe(1);
      const drag = (from: number, to: number) => fingers(page, [[from, 195]], [[to, 195]]);
      await drag(844 - 22, 420); // 446 px wide: nearest half (422)
      expect((await settled(page, 'half')).left).toBeCloseTo(422, 0);
      await drag(422 + 22, 60); // 806 px: nearest full (836)
      expect((await settled(page, 'full')).left).toBeCloseTo(8, 0);
    });
  });

  test("a screen that becomes a phone's takes the sheet, the panel open inside it", async ({ page }) => {
    // Narrow and short first: the overlays, the panel closed. Then upright: the sheet.
    await page.setViewportSize({ width: 320, height: 400 });
    await openApp(page, '?t=2&cloud.quality=low');
    await expect(page.locator('#sheet')).toHaveCount(0);
    await expect(page.locator('.lil-gui.lil-root')).toHaveClass(/lil-closed/);
    await page.setViewportSize({ width: 390, height: 844 });
    await expect(page.locator('#sheet')).toHaveAttribute('data-state', 'closed');
    await page.locator('#sheet .sheet-handle').tap();
    await settled(page, 'half');
    const first = await page
      .locator('.lil-gui.lil-root .lil-controller')
      .first()
      .evaluate((el) => el.getBoundingClientRect().toJSON() as Box);
    expect(first.top).toBeGreaterThan(422);
    expect(first.bottom).toBeLessThan(844);
    // And back: the overlays again, the scene framed clear of them.
    await page.setViewportSize({ width: 320, height: 400 });
    await expect(page.locator('#sheet')).toHaveCount(0);
    expect(
      await page.evaluate(() => document.querySelector('.lil-gui.lil-root')!.parentElement === document.body),
    ).toBe(true);
    // Closed there, the panel opens again in the sheet: the sheet has no other way to open it.
    await page.locator('.lil-gui.lil-root > .lil-title').click();
    await expect(page.locator('.lil-gui.lil-root')).toHaveClass(/lil-closed/);
    await page.setViewportSize({ width: 390, height: 844 });
    await settled(page, 'half');
    await expect(page.locator('.lil-gui.lil-root')).not.toHaveClass(/lil-closed/);
    expect(
      await page
        .locator('.lil-gui.lil-root .lil-controller')
        .first()
        .evaluate((el) => el.getBoundingClientRect().bottom),
    ).toBeLessThan(844);
  });
});

/** The boxes of every overlay shown over the canvas: the panel, the analysis view, each open editor. */
const overlays = (page: Page): Promise<Box[]> =>
  page.evaluate(() =>
    [...document.querySelectorAll('.lil-gui.lil-root, #analysis, .noise-editor')]
      .filter((el) => !(el as HTMLElement).hidden && el.getClientRects().length > 0)
      .map((el) => {
        const r = el.getBoundingClientRect();
        return { left: r.left, top: r.top, right: r.right, bottom: r.bottom };
      }),
  );

/** The share of the scene's pixels (planet and cloud) under any of `boxes`. */
function covered(mask: Uint8Array, width: number, boxes: readonly Box[]): number {
  let scene = 0,
    under = 0;
  mask.forEach((m, i) => {
    if (!m) return;
    scene++;
    const x = (i % width) + 0.5,
      y = Math.floor(i / width) + 0.5;
    if (boxes.some((b) => x >= b.left && x < b.right && y >= b.top && y < b.bottom)) under++;
  });
  return under / scene;
}

/** The most of the scene an overlay may cover at a desktop size, with any view open. */
const MOST_COVERED = 0.02;

// Each view the panel opens, and the report with an editor beside it: the framing keeps the
// planet and the cloud clear of every overlay, the report a column in the editors' dock.
for (const [width, height] of [
  [1280, 720],
  [1600, 900],
  [1920, 1080],
] as const) {
  test(`at ${width}×${height}, with the Spectrum, the Report, the code editor or the Report and the editor open, at most 2% of the scene lies under an overlay`, async ({
    page,
  }) => {
    await page.setViewportSize({ width, height });
    await openApp(page, '?t=2&cloud.quality=low');
    await expect(page.locator('#analysis')).toHaveAttribute('data-shown', /octaves/);
    const states: [string, () => Promise<void>][] = [
      ['spectrum', async () => {}],
      [
        'report',
        async () => {
          await page.locator('#analysis .view-report').click();
          await expect(page.locator('#analysis .report')).toHaveAttribute('data-state', 'shown');
        },
      ],
      [
        'report and editor',
        async () => {
          await page.evaluate(() => window.noiseLab!.editors.open('planet'));
          await expect(page.locator('.noise-editor').first()).toBeVisible();
        },
      ],
      [
        'editor',
        async () => {
          await page.locator('#analysis .view-spectrum').click();
          await expect(page.locator('#analysis canvas.spectrum')).toBeVisible();
        },
      ],
    ];
    for (const [name, open] of states) {
      await open();
      // The framing follows the overlays' new boxes (a ResizeObserver), then the frame is drawn.
      await page.waitForTimeout(300);
      const boxes = await overlays(page);
      const m = await masks(page);
      const scene = m.planet.map((p, i) => p | m.cloud[i]!);
      const share = covered(scene, m.width, boxes);
      console.log(
        `${width}×${height}, ${name}: ${boxes.length} overlays, ${(100 * share).toFixed(2)}% of the scene under them, framed at ${(await page.evaluate(() => window.noiseLab!.app.view.framing.scale)).toFixed(2)}`,
      );
      expect(
        scene.reduce((a, b) => a + b, 0),
        name,
      ).toBeGreaterThan(20_000);
      expect(share, `${name}: the scene under an overlay`).toBeLessThanOrEqual(MOST_COVERED);
      await page.evaluate(
        () => (window.noiseLab!.set('planet.enabled', true), window.noiseLab!.set('cloud.enabled', true)),
      );
    }
  });
}

/** The box of an element's own text: its first line, where a title is. */
const textBox = (page: Page, selector: string): Promise<Box> =>
  page
    .locator(selector)
    .first()
    .evaluate((el) => {
      const range = document.createRange();
      range.selectNodeContents(el);
      const r = range.getClientRects()[0] ?? el.getBoundingClientRect();
      return { left: r.left, top: r.top, right: r.right, bottom: r.bottom };
    });
const meet = (a: Box, b: Box): boolean => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;

// The analysis view's title (its summary: Spectrum's and Report's) never runs under the panel's
// bar or its folders, open or collapsed, on a phone and a tablet (touch: a finger's taller bar) and
// a desktop.
for (const [width, height, finger] of [
  [390, 844, true],
  [768, 1024, true],
  [1280, 720, false],
] as const) {
  test.describe(`at ${width}×${height}${finger ? ', by touch' : ''}`, () => {
    test.use({ viewport: { width, height }, hasTouch: finger, isMobile: finger, deviceScaleFactor: 1 });

    test("the Spectrum's and the Report's titles lie clear of the panel", async ({ page }) => {
      await openApp(page, '?t=2&cloud.quality=low');
      const analysis = page.locator('#analysis');
      // A narrow screen starts with the overlays closed: open the analysis view as a user would
      // (on a phone, in the sheet: its handle first).
      const sheet = (await page.locator('#sheet').count()) > 0;
      if (sheet) await page.locator('#sheet .sheet-handle').tap();
      if (!(await analysis.evaluate((el) => (el as HTMLDetailsElement).open)))
        await page.locator('#analysis summary').click();
      for (const view of ['spectrum', 'report'] as const) {
        await page.locator(`#analysis .view-${view}`).click();
        if (view === 'report') await expect(page.locator('#analysis .report')).toHaveAttribute('data-state', 'shown');
        await page.waitForTimeout(200);
        const title = await textBox(page, '#analysis summary');
        expect(title.right - title.left, `${view}: the title shows`).toBeGreaterThan(40);
        for (const other of sheet ? ['.lil-gui.lil-root', '#sheet .sheet-handle'] : ['.lil-gui.lil-root']) {
          const box = await rectOf(page, other);
          expect(
            meet(title, box),
            `${view}: title ${JSON.stringify(title)} under ${other} ${JSON.stringify(box)}`,
          ).toBe(false);
        }
      }
    });
  });
}

test.describe('with a finger', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 1 });

  test('where the pointer is coarse, every control the panel shows is at least 40 px tall', async ({ page }) => {
    await openApp(page, '?t=2&cloud.quality=low', { panel: true });
    expect(await page.evaluate(() => matchMedia('(pointer: coarse)').matches)).toBe(true);
    const heights = await page
      .locator('.lil-gui .lil-controller')
      .evaluateAll((els) =>
        els
          .filter((el) => el.getClientRects().length > 0)
          .map((el) => [el.querySelector('.lil-name')?.textContent ?? '', el.getBoundingClientRect().height] as const),
      );
    expect(heights.length).toBeGreaterThan(20);
    // To the layout's rounding: a 40 px row can measure 39.9999.
    for (const [name, h] of heights) expect(Math.round(h), name).toBeGreaterThanOrEqual(40);
  });
});

test('with a mouse, the panel keeps its compact rows', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await openApp(page, '?t=2&cloud.quality=low', { panel: true });
  expect(await page.evaluate(() => matchMedia('(pointer: fine)').matches)).toBe(true);
  const h = await page
    .locator('.lil-gui .lil-controller')
    .first()
    .evaluate((el) => el.getBoundingClientRect().height);
  expect(h).toBeLessThan(30);
});

test.describe('touch, on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 1 });

  test("one finger orbits the planet, two pinch to zoom, and a tap on the sheet's handle opens it", async ({
    page,
  }) => {
    await openApp(page, '?t=2&cloud.quality=low');
    const camera = () => page.evaluate(() => window.noiseLab!.app.camera.position.toArray());
    const start = await camera();
    // One finger across the scene: the camera turns about the planet at the same distance.
    await fingers(page, [[150, 500]], [[270, 500]]);
    const turned = await camera();
    const angle = (p: number[]) => Math.atan2(p[0]!, p[2]!);
    expect(Math.abs(angle(turned) - angle(start)), 'the orbit turned').toBeGreaterThan(0.2);
    expect(Math.hypot(...turned)).toBeCloseTo(Math.hypot(...start), 3);
    // Two fingers apart: nearer. Together again: further.
    await fingers(
      page,
      [
        [160, 450],
        [230, 520],
      ],
      [
        [96, 386],
        [294, 584],
      ],
    );
    const nearer = Math.hypot(...(await camera()));
    expect(nearer).toBeLessThan(0.9 * Math.hypot(...turned));
    await fingers(
      page,
      [
        [96, 386],
        [294, 584],
      ],
      [
        [160, 450],
        [230, 520],
      ],
    );
    expect(Math.hypot(...(await camera()))).toBeGreaterThan(1.05 * nearer);
    // The sheet starts closed on a phone; a tap on its handle opens it, the panel's controls in view.
    const sheet = page.locator('#sheet');
    await expect(sheet).toHaveAttribute('data-state', 'closed');
    const preset = page.locator('.lil-gui.lil-root .lil-controller').first();
    expect(await preset.evaluate((el) => el.getBoundingClientRect().top)).toBeGreaterThanOrEqual(844);
    await sheet.locator('.sheet-handle').tap();
    await expect(sheet).toHaveAttribute('data-state', 'half');
    await expect.poll(() => preset.evaluate((el) => el.getBoundingClientRect().bottom)).toBeLessThan(844);
  });
});
