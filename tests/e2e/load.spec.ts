// The first load: the code editor is a chunk of its own, fetched only when an editor
// opens, and a link's code draws without it. The budget of the first load is tests/unit/bundle.test.ts.
import { expect, test, type Page, type Route } from '@playwright/test';
import { encodeCode } from '../../src/model/codec';
import { diffFraction, openApp, shoot, watch } from './helpers';

/** The editor's chunks: CodeMirror's editor, its templates and its readout. */
const EDITOR_CHUNK = /\/assets\/(editor|templates|readout)-[\w-]+\.js$/;

/** Every path the page requests, as it requests it. */
function requests(page: Page): string[] {
  const paths: string[] = [];
  page.on('request', (r) => paths.push(new URL(r.url()).pathname));
  return paths;
}

/** Wait until the work that follows the first frame (the analysis's chunk) has been asked for, and the network has rested. */
async function settled(page: Page, paths: string[]): Promise<void> {
  await expect.poll(() => paths.some((p) => /\/assets\/panel-[\w-]+\.js$/.test(p))).toBe(true);
  await page.waitForLoadState('networkidle');
}

const BUMPS = 'float userNoise(vec3 p) {\n  return sin(3.0 * p.x) * cos(3.0 * p.y);\n}\n';
const RIDGES = 'float userNoise(vec3 p) {\n  return abs(sin(5.0 * p.z)) - 0.5;\n}\n';
const link = (code: string | null): string =>
  `?t=1&cloud.enabled=false${code === null ? '' : `&planet.basis=custom#planet.code=${encodeCode(code)}`}`;

test('a plain load fetches none of the editor; choosing the custom basis fetches it once and opens the editor', async ({
  page,
}) => {
  const w = watch(page);
  const paths = requests(page);
  await openApp(page, '?t=1', { panel: true });
  await settled(page, paths);
  expect(paths.filter((p) => EDITOR_CHUNK.test(p))).toEqual([]);
  // Choosing the custom basis opens its editor.
  await page.evaluate(() => window.noiseLab!.set('planet.basis', 'custom'));
  await expect(page.locator('#editor-planet .cm-content')).toContainText('userNoise');
  expect(paths.filter((p) => EDITOR_CHUNK.test(p)).length).toBeGreaterThanOrEqual(1);
  const fetched = paths.length;
  // The cloud's editor is the same chunk, fetched once.
  await page.evaluate(() => window.noiseLab!.set('cloud.basis', 'custom'));
  await expect(page.locator('#editor-cloud .cm-content')).toContainText('userNoise');
  expect(paths.slice(fetched).filter((p) => EDITOR_CHUNK.test(p))).toEqual([]);
  expect(w.errors).toEqual([]);
});

test("a link carrying code draws its custom basis while the editor's chunk has not loaded, and the editor opens with that code when it has", async ({
  page,
  browser,
}) => {
  // Hold the editor's chunks: asked for, never answered until the checks are done.
  let release: () => void = () => {};
  const held = new Promise<void>((r) => (release = r));
  const asked: string[] = [];
  await page.route(EDITOR_CHUNK, async (route: Route) => {
    asked.push(route.request().url());
    await held;
    await route.continue();
  });
  await openApp(page, link(BUMPS));
  expect(asked.length, 'a link with a custom basis shows its editor, so it asks for the chunk').toBeGreaterThanOrEqual(
    1,
  );
  await expect(page.locator('#editor-planet')).toHaveCount(0);
  expect(await page.evaluate(() => window.noiseLab!.app.custom.reports.planet?.ok)).toBe(true);
  const bumps = await shoot(page);

  // The same look with Perlin, and with other code: the picture is the link's code.
  const other = await browser.newPage({ viewport: page.viewportSize()! });
  await other.route(EDITOR_CHUNK, (route) => route.abort());
  await openApp(other, link(null));
  const perlin = await shoot(other);
  await openApp(other, link(RIDGES));
  const ridges = await shoot(other);
  await other.close();
  expect(diffFraction(bumps, perlin)).toBeGreaterThan(0.1);
  expect(diffFraction(bumps, ridges)).toBeGreaterThan(0.1);

  release();
  await expect(page.locator('#editor-planet .cm-content')).toContainText('sin(3.0 * p.x)');
  expect(await page.evaluate(() => window.noiseLab!.editors.get('planet')!.code)).toBe(BUMPS);
});

test('an editor whose chunk cannot be fetched says so, the scene draws on, and the next try opens it', async ({
  page,
}) => {
  const w = watch(page);
  await page.route(EDITOR_CHUNK, (route) => route.abort());
  await openApp(page, '?t=1&cloud.enabled=false');
  await page.evaluate(() => window.noiseLab!.set('planet.basis', 'custom'));
  await expect(page.locator('#message')).toContainText('the code editor could not load');
  expect(w.errors.filter((e) => e.startsWith('pageerror'))).toEqual([]);
  const frame = await page.evaluate(() => window.noiseLab!.app.frame);
  await page.evaluate(() => window.noiseLab!.set('planet.octaves', 3));
  await page.waitForFunction((f) => window.noiseLab!.app.frame > f, frame);
  await page.unroute(EDITOR_CHUNK);
  await page.evaluate(() => window.noiseLab!.editors.open('planet'));
  await expect(page.locator('#editor-planet .cm-content')).toContainText('userNoise');
});
