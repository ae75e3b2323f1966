import { expect, type Locator, type Page } from '@playwright/test';
import { PNG } from 'pngjs';

/**
 * Hide the overlays, so only the canvas's own pixels are compared. Through CSSOM, not an injected
 * stylesheet (Playwright's `style` option): the page's CSP rightly blocks inline styles.
 */
export async function hideOverlays(page: Page, hidden = true): Promise<void> {
  await page.evaluate((h) => {
    for (const el of document.querySelectorAll<HTMLElement>(
      '.lil-gui.lil-root, #analysis, #sheet, #stats, #explorer-info, .noise-editor',
    ))
      el.style.visibility = h ? 'hidden' : '';
  }, hidden);
}

export interface Watch {
  errors: string[];
  foreignRequests: string[];
}

/** Record console errors, page errors and any request that leaves the page's origin. */
export function watch(page: Page): Watch {
  const w: Watch = { errors: [], foreignRequests: [] };
  page.on('console', (m) => {
    if (m.type() === 'error') w.errors.push(m.text());
  });
  page.on('pageerror', (e) => w.errors.push(`pageerror: ${e.message}`));
  page.on('request', (r) => {
    const url = new URL(r.url());
    if (url.protocol === 'data:' || url.protocol === 'blob:') return;
    if (url.origin !== new URL(page.url() === 'about:blank' ? r.url() : page.url()).origin)
      w.foreignRequests.push(r.url());
  });
  return w;
}

export const frameCount = (page: Page): Promise<number> =>
  page.evaluate(() => Number(document.querySelector<HTMLCanvasElement>('#scene')?.dataset.frame ?? 0));

/**
 * A query as the app writes links now: one that sets the planet says its version (src/panel/url.ts),
 * or it would open as a link made before Amplitude was normalised.
 */
export const linkOfNow = (query: string): string => {
  const [search, hash = ''] = query.split(/(?=#)/);
  if (!/(^|[?&])planet\./.test(search!) || /(^|[?&])v=/.test(search!)) return query;
  return `${search!.startsWith('?') ? `?v=2&${search!.slice(1)}` : `${search}&v=2`}${hash}`;
};

/**
 * Open the app and wait until it has drawn a frame. Narrow screens (the tests' 320×200 among
 * them) start with the panel closed: `panel: true` opens it, for tests that use its controls.
 */
export async function openApp(page: Page, query = '?t=1', { panel = false } = {}): Promise<void> {
  await page.goto(linkOfNow(query));
  await page.waitForFunction(() => Number(document.querySelector<HTMLCanvasElement>('#scene')?.dataset.frame) > 0);
  if (panel) await openPanel(page);
}

/**
 * Open the panel if it is closed (a phone's sheet to full), and wait for its controls to show. Its folders open too (only
 * Planet starts open), except Share & save, which the tests open by its title as a user does.
 */
export async function openPanel(page: Page): Promise<void> {
  const root = page.locator('.lil-gui.lil-root');
  // A phone's panel is in the sheet (src/panel/sheet.ts): a tap on its handle goes one state on, to full.
  const sheet = page.locator('#sheet');
  for (let n = 0; n < 2 && (await sheet.count()) > 0 && (await sheet.getAttribute('data-state')) !== 'full'; n++)
    await sheet.locator('.sheet-handle').click();
  if ((await sheet.count()) > 0) await expect(sheet).toHaveAttribute('data-state', 'full');
  if (await root.evaluate((el) => el.classList.contains('lil-closed')))
    await root.locator(':scope > .lil-title').click();
  await expect(root).not.toHaveClass(/lil-closed/);
  await page.evaluate(() => window.noiseLab!.gui.folders.forEach((f) => f._title !== 'Share & save' && f.open()));
  await expect(root.locator('.lil-controller').first()).toBeVisible();
}

/**
 * Let the loop draw `frames` frames before a sequence, as after a user watched the cloud: with
 * time running (live: temporal reuse converging a moving picture), or paused where it is (it goes
 * on converging the picture without changing it, so the sequence starts from the same history).
 * What the sequence then leaves on the canvas must be its own last frame all the same.
 */
async function runLoop(page: Page, paused: boolean, frames: number): Promise<void> {
  const start = await page.evaluate((p) => {
    const { app } = window.noiseLab!;
    app.frozenTime = null;
    window.noiseLab!.set('animation.paused', p);
    app.invalidate();
    return app.frame;
  }, paused);
  await page.waitForFunction(([f, n]) => window.noiseLab!.app.frame >= f! + n!, [start, frames]);
}

export const runLive = (page: Page, frames = 4): Promise<void> => runLoop(page, false, frames);
export const runPaused = (page: Page, frames = 2): Promise<void> => runLoop(page, true, frames);

/** Wait for the loop to draw a frame after `before`. */
export async function nextFrame(page: Page, before: number): Promise<void> {
  await page.waitForFunction(
    (b) => Number(document.querySelector<HTMLCanvasElement>('#scene')?.dataset.frame) > b,
    before,
  );
}

export async function shoot(page: Page): Promise<PNG> {
  await hideOverlays(page);
  try {
    return PNG.sync.read(await page.locator('#scene').screenshot());
  } finally {
    await hideOverlays(page, false);
  }
}

/** 1 where the two shots' RGB differs by more than `tolerance` (0–255) in any channel: what one drew that the other did not. */
export function differenceMask(a: PNG, b: PNG, tolerance = 2): Uint8Array {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  const mask = new Uint8Array(a.width * a.height);
  for (let i = 0; i < mask.length; i++)
    mask[i] = [0, 1, 2].some((c) => Math.abs(a.data[i * 4 + c]! - b.data[i * 4 + c]!) > tolerance) ? 1 : 0;
  return mask;
}

/** Fraction of pixels whose RGB differs by more than `tolerance` (0–255) in any channel. */
export function diffFraction(a: PNG, b: PNG, tolerance = 2): number {
  return differenceMask(a, b, tolerance).reduce((n, m) => n + m, 0) / (a.width * a.height);
}

/**
 * Where world points land on the canvas, in CSS px, through the app's camera (view offset
 * included). With `far`, each is a direction, taken 50 units out from the camera (inside the far plane).
 */
export function toScreen(
  page: Page,
  points: readonly (readonly number[])[],
  { far = false } = {},
): Promise<{ x: number; y: number; inFront: boolean }[]> {
  return page.evaluate(
    ([list, asDirection]) => {
      const { app } = window.noiseLab!;
      app.camera.updateMatrixWorld();
      const r = app.canvas.getBoundingClientRect();
      return list.map((p) => {
        const w = app.camera.position.clone().set(p[0]!, p[1]!, p[2]!);
        if (asDirection) w.multiplyScalar(50).add(app.camera.position);
        const n = w.project(app.camera);
        return { x: ((n.x + 1) / 2) * r.width, y: ((1 - n.y) / 2) * r.height, inFront: n.z > -1 && n.z < 1 };
      });
    },
    [points, far] as const,
  );
}

/** Mean brightness 0–255, to tell a drawn frame from a blank one. */
export function meanLuma(png: PNG): number {
  let sum = 0;
  for (let i = 0; i < png.data.length; i += 4)
    sum += 0.2126 * png.data[i]! + 0.7152 * png.data[i + 1]! + 0.0722 * png.data[i + 2]!;
  return sum / (png.width * png.height);
}

/** Exactly this text, as a pattern: labels may hold parentheses. */
const exactly = (text: string): RegExp => new RegExp(`^${text.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}$`);

/** A lil-gui folder by its title. */
export function folder(page: Page, title: string): Locator {
  return page.locator('.lil-gui').filter({ has: page.locator(':scope > .lil-title', { hasText: exactly(title) }) });
}

/** A controller by folder title and its visible name. */
export function controller(page: Page, folderTitle: string, name: string): Locator {
  return folder(page, folderTitle)
    .locator('.lil-controller')
    .filter({ has: page.locator('.lil-name', { hasText: exactly(name) }) });
}

/** The cloud's opacity (0–255) over each screen pixel, from its full march; the cloud target is half the canvas. */
export async function cloudCover(page: Page, width: number, height: number): Promise<Uint8Array> {
  const t = await page.evaluate(() => window.noiseLab!.app.readCloudTarget());
  const data = Object.values(t.data) as number[];
  const cover = new Uint8Array(width * height);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      // Any cloud in the texels the composite blends for this pixel.
      let a = 0;
      const cx = (x + 0.5) * (t.width / width) - 0.5,
        cy = (height - 1 - y + 0.5) * (t.height / height) - 0.5;
      for (const ty of [Math.floor(cy), Math.ceil(cy)])
        for (const tx of [Math.floor(cx), Math.ceil(cx)]) {
          const i = Math.min(t.height - 1, Math.max(0, ty)) * t.width + Math.min(t.width - 1, Math.max(0, tx));
          a = Math.max(a, data[i * 4 + 3]!);
        }
      cover[y * width + x] = a;
    }
  }
  return cover;
}
