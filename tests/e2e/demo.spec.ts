import { readFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { PNG } from 'pngjs';
import { controller, diffFraction, folder, meanLuma, openApp, openPanel, shoot, watch } from './helpers';

/** Collect CSP violations from the first script on. */
test.beforeEach(async ({ page }) => {
  await page.addInitScript(() => {
    const seen: string[] = [];
    (window as unknown as { cspViolations: string[] }).cspViolations = seen;
    document.addEventListener('securitypolicyviolation', (e) => seen.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
});
const violations = (page: import('@playwright/test').Page) =>
  page.evaluate(() => (window as unknown as { cspViolations?: string[] }).cspViolations ?? []);
// Whatever a test exercised, it must not have broken the policy.
test.afterEach(async ({ page }) => {
  if (page.url().startsWith('http')) expect(await violations(page)).toEqual([]);
});

test('the built page carries a strict CSP and runs under it, from a sub-path, with every request answered', async ({
  page,
}) => {
  const failed: string[] = [];
  page.on('response', (r) => r.status() >= 400 && failed.push(`${r.status()} ${r.url()}`));
  const w = watch(page);
  await openApp(page, '?t=1&stats=1', { panel: true });
  expect(new URL(page.url()).pathname).toBe('/noise-lab/');
  const csp = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  expect(csp).toContain("default-src 'self'");
  expect(csp).toContain("object-src 'none'");
  expect(csp).not.toContain('unsafe-inline');
  expect(csp).not.toContain('unsafe-eval');
  // The panel's stylesheet is linked, not injected.
  await expect(page.locator('.lil-gui.lil-root')).toHaveCSS('position', 'fixed');
  // The analysis, closed on this narrow page, works once opened.
  await page.evaluate(() => void (document.querySelector<HTMLDetailsElement>('#analysis')!.open = true));
  await expect(page.locator('#analysis')).toHaveAttribute('data-shown', /persistence/);
  await expect(page.locator('#stats')).toBeVisible();
  await controller(page, 'View', 'Frame time').locator('input').uncheck();
  await expect(page.locator('#stats')).toHaveCount(0);
  await folder(page, 'Share & save').locator('.lil-title').first().click();
  expect(await violations(page)).toEqual([]);
  expect(failed).toEqual([]);
  expect(w.errors).toEqual([]);
});

test('Copy link puts the whole look in the URL, and the link opens the same look', async ({ page, browser }) => {
  await openApp(page, '?t=1', { panel: true });
  await page.evaluate(() => {
    window.noiseLab!.app.view.lookFrom([2.5, 1, 2.5]);
    window.noiseLab!.set('planet.octaves', 3);
    window.noiseLab!.set('planet.palette', 'gas giant');
    window.noiseLab!.set('cloud.persistence', 0.71);
    window.noiseLab!.set('view.wireframe', true);
  });
  await folder(page, 'Share & save').locator('.lil-title').first().click();
  await controller(page, 'Share & save', 'Copy link').locator('button').click();
  await expect(page).toHaveURL(/planet\.octaves=3/);
  const link = page.url();
  expect(link).toMatch(/[?&]t=1(&|$)/);
  const params = await page.evaluate(() => JSON.stringify(window.noiseLab!.params));
  const before = await shoot(page);
  const other = await browser.newPage({ viewport: { width: 320, height: 200 } });
  await other.goto(link);
  await other.waitForFunction(() => window.noiseLab);
  expect(await other.evaluate(() => JSON.stringify(window.noiseLab!.params))).toBe(params);
  await other.waitForFunction(() => Number(document.querySelector<HTMLElement>('#scene')?.dataset.frame) > 0);
  // The same panel state, so the same framing.
  await openPanel(other);
  await other.evaluate(() => window.noiseLab!.renderAt(1));
  expect(diffFraction(before, await shoot(other))).toBeLessThan(0.01);
  await other.close();
});

test('a preset, then Copy link: the link opens the same frame, pixel for pixel (the spin does not snap)', async ({
  page,
  browser,
}) => {
  await openApp(page, '?t=1&cloud.quality=low', { panel: true });
  const angle = () => page.evaluate(() => window.noiseLab!.app.planet.mesh.rotation.y);
  const before = await angle();
  const select = page.locator('.lil-gui.lil-root > .lil-children > .lil-controller select').first();
  await select.selectOption('Ocean world');
  await page.evaluate(() => window.noiseLab!.renderAt(1));
  expect(await angle()).toBe(before);
  await folder(page, 'Share & save').locator('.lil-title').first().click();
  await controller(page, 'Share & save', 'Copy link').locator('button').click();
  await expect(page).toHaveURL(/planet\.seaLevel=/);
  const shot = await shoot(page);
  const other = await browser.newPage({ viewport: { width: 320, height: 200 } });
  await openApp(other, page.url().slice(page.url().indexOf('?')), { panel: true });
  await folder(other, 'Share & save').locator('.lil-title').first().click();
  await other.evaluate(() => window.noiseLab!.renderAt(1));
  expect(diffFraction(shot, await shoot(other), 0)).toBe(0);
  await other.close();
});

test('built-in presets: the dropdown and ?preset=, each a different look', async ({ page }) => {
  await openApp(page, '?t=1&cloud.quality=low', { panel: true });
  const select = page.locator('.lil-gui.lil-root > .lil-children > .lil-controller select').first();
  const names = await select.locator('option').allTextContents();
  expect(names.length).toBeGreaterThanOrEqual(4);
  const shots = [];
  for (const name of names) {
    await select.selectOption(name);
    await page.evaluate(() => window.noiseLab!.renderAt(1));
    shots.push(await shoot(page));
  }
  for (let i = 0; i < shots.length; i++)
    for (let j = i + 1; j < shots.length; j++)
      expect(diffFraction(shots[i]!, shots[j]!), `${names[i]} vs ${names[j]}`).toBeGreaterThan(0.05);

  // Nothing of one preset survives into the next.
  await page.evaluate(() => (window.noiseLab!.preset('storm cloud'), window.noiseLab!.preset('Blue marble')));
  expect(await page.evaluate(() => window.noiseLab!.params.animation.speed)).toBe(1);
  await expect(select).toHaveValue('Blue marble');

  await openApp(page, '?t=1&preset=rOCKY%20moon&planet.octaves=4', { panel: true });
  const p = await page.evaluate(() => window.noiseLab!.params);
  expect([p.planet.palette, p.cloud.enabled, p.planet.octaves]).toEqual(['lunar', false, 4]);
  await expect(select).toHaveValue('Rocky moon');
});

test('named looks are saved in localStorage, load back, and a corrupt store is ignored', async ({ page }) => {
  await openApp(page, '?t=1', { panel: true });
  await folder(page, 'Share & save').locator('.lil-title').first().click();
  await page.evaluate(() => window.noiseLab!.set('planet.frequency', 3.3));
  await controller(page, 'Share & save', 'Look name').locator('input').fill('tall');
  await controller(page, 'Share & save', 'Save look').locator('button').click();
  await page.evaluate(() => window.noiseLab!.set('planet.frequency', 0.5));
  await controller(page, 'Share & save', 'Load look').locator('button').click();
  expect(await page.evaluate(() => window.noiseLab!.params.planet.frequency)).toBe(3.3);
  expect(
    await page.evaluate(
      () => JSON.parse(localStorage.getItem('noise-lab:presets')!).tall.folders.Planet.controllers.Frequency,
    ),
  ).toBe(3.3);

  // A look saved before Sunlight existed: loading it puts Sunlight back to its default, not where it was.
  await page.evaluate(() => {
    const looks = JSON.parse(localStorage.getItem('noise-lab:presets')!);
    delete looks.tall.folders.Cloud.controllers.Sunlight;
    localStorage.setItem('noise-lab:presets', JSON.stringify(looks));
  });
  await openApp(page, '?t=1', { panel: true });
  await folder(page, 'Share & save').locator('.lil-title').first().click();
  await page.evaluate(
    () => (window.noiseLab!.set('cloud.sunlight', 1.7), window.noiseLab!.set('planet.frequency', 0.5)),
  );
  await controller(page, 'Share & save', 'Load look').locator('button').click();
  expect(
    await page.evaluate(() => [window.noiseLab!.params.cloud.sunlight, window.noiseLab!.params.planet.frequency]),
  ).toEqual([1, 3.3]);

  // A look saved before Amplitude was normalised (no Heights): it keeps the rule it was saved with,
  // and a look saved since keeps its own.
  expect(
    await page.evaluate(
      () => JSON.parse(localStorage.getItem('noise-lab:presets')!).tall.folders.Planet.controllers.Heights,
    ),
  ).toBe('normalised');
  await page.evaluate(() => {
    const looks = JSON.parse(localStorage.getItem('noise-lab:presets')!);
    looks.old = JSON.parse(JSON.stringify(looks.tall));
    delete looks.old.folders.Planet.controllers.Heights;
    localStorage.setItem('noise-lab:presets', JSON.stringify(looks));
  });
  await openApp(page, '?t=1', { panel: true });
  await folder(page, 'Share & save').locator('.lil-title').first().click();
  await controller(page, 'Share & save', 'Saved looks').locator('select').selectOption('old');
  await controller(page, 'Share & save', 'Load look').locator('button').click();
  expect(await page.evaluate(() => window.noiseLab!.params.planet.heights)).toBe('as it comes');
  await controller(page, 'Share & save', 'Saved looks').locator('select').selectOption('tall');
  await controller(page, 'Share & save', 'Load look').locator('button').click();
  expect(await page.evaluate(() => window.noiseLab!.params.planet.heights)).toBe('normalised');

  // A corrupt entry beside a good one, then a store that is not JSON at all.
  const warnings: string[] = [];
  page.on('console', (m) => m.type() === 'warning' && warnings.push(m.text()));
  const w = watch(page);
  await page.evaluate(() =>
    localStorage.setItem(
      'noise-lab:presets',
      JSON.stringify({ broken: 42, tall: JSON.parse(localStorage.getItem('noise-lab:presets')!).tall }),
    ),
  );
  await openApp(page, '?t=1', { panel: true });
  await expect(controller(page, 'Share & save', 'Saved looks').locator('option')).toHaveText(['tall']);
  await page.evaluate(() => localStorage.setItem('noise-lab:presets', '{{{ not json'));
  await openApp(page, '?t=1', { panel: true });
  expect(warnings.filter((t) => /corrupt|not JSON/.test(t)).length).toBe(2);
  expect(w.errors).toEqual([]);
});

test('S and the Save PNG button download the frame at the canvas size', async ({ page }) => {
  await openApp(page, '?t=1&cloud.quality=low');
  const [download] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('s')]);
  expect(download.suggestedFilename()).toBe('noise-lab.png');
  const png = PNG.sync.read(readFileSync((await download.path())!));
  expect([png.width, png.height]).toEqual([320, 200]);
  // The frame, not an empty buffer: lit planet and cloud somewhere, and more than stars on average.
  expect(meanLuma(png)).toBeGreaterThan(10);
  expect(png.data.reduce((m, v, i) => (i % 4 === 3 ? m : Math.max(m, v)), 0)).toBeGreaterThan(150);

  await openPanel(page);
  await folder(page, 'Share & save').locator('.lil-title').first().click();
  const [again] = await Promise.all([
    page.waitForEvent('download'),
    controller(page, 'Share & save', 'Save PNG (S)').locator('button').click(),
  ]);
  expect(again.suggestedFilename()).toBe('noise-lab.png');
});

test('Space pauses, H hides the panel', async ({ page }) => {
  await openApp(page, '?cloud.quality=low');
  await page.locator('#scene').click({ position: { x: 40, y: 40 } });
  await page.keyboard.press('Space');
  expect(await page.evaluate(() => window.noiseLab!.params.animation.paused)).toBe(true);
  await page.keyboard.press('Space');
  expect(await page.evaluate(() => window.noiseLab!.params.animation.paused)).toBe(false);
  await page.keyboard.press('h');
  await expect(page.locator('.lil-gui.lil-root')).toBeHidden();
  await page.keyboard.press('h');
  await expect(page.locator('.lil-gui.lil-root')).toBeVisible();
});

test('drag orbits, and the wheel zooms within limits', async ({ page }) => {
  await openApp(page, '?t=1&cloud.quality=low');
  const camera = () => page.evaluate(() => window.noiseLab!.app.camera.position.toArray());
  const before = await camera();
  // Left of the panel, which takes 245 of the 320 pixels.
  await page.mouse.move(40, 100);
  await page.mouse.down();
  await page.mouse.move(10, 80, { steps: 5 });
  await page.mouse.up();
  const after = await camera();
  expect(Math.hypot(after[0]! - before[0]!, after[1]! - before[1]!, after[2]! - before[2]!)).toBeGreaterThan(0.3);
  const distance = () => page.evaluate(() => window.noiseLab!.app.camera.position.length());
  await page.mouse.move(30, 100);
  for (let i = 0; i < 30; i++) await page.mouse.wheel(0, -400);
  await expect.poll(distance).toBeGreaterThanOrEqual(1.8 - 1e-6);
  expect(await distance()).toBeLessThan(2.2);
  for (let i = 0; i < 60; i++) await page.mouse.wheel(0, 400);
  await expect.poll(distance).toBeGreaterThan(11);
  expect(await distance()).toBeLessThanOrEqual(12 + 1e-6);
});

test('prefers-reduced-motion starts paused', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await openApp(page, '?cloud.quality=low');
  expect(await page.evaluate(() => window.noiseLab!.params.animation.paused)).toBe(true);
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 1 });
  test('the panel fits and works at 390×844', async ({ page }) => {
    await openApp(page, '?t=1&cloud.quality=low');
    await page.locator('#sheet .sheet-handle').tap();
    await expect(page.locator('#sheet')).toHaveAttribute('data-state', 'half');
    const box = (await page.locator('.lil-gui.lil-root').boundingBox())!;
    expect(box.x).toBeGreaterThanOrEqual(0);
    expect(box.x + box.width).toBeLessThanOrEqual(390);
    await expect(page.locator('#analysis')).not.toHaveAttribute('open', '');
    // Inside the phone's scrolling panel every folder starts open (a wide screen opens Planet only).
    expect(
      await page.evaluate(() => window.noiseLab!.gui.folders.filter((f) => f._closed).map((f) => f._title)),
    ).toEqual(['Share & save']);
    const octaves = controller(page, 'Planet', 'Octaves').locator('input');
    await octaves.scrollIntoViewIfNeeded();
    await octaves.tap();
    await octaves.fill('3');
    await octaves.press('Enter');
    expect(await page.evaluate(() => window.noiseLab!.params.planet.octaves)).toBe(3);
    await folder(page, 'Planet').locator(':scope > .lil-title').tap();
    await expect(controller(page, 'Planet', 'Octaves')).toBeHidden();
  });
});

test('a shader that fails to compile is shown with its message and line', async ({ page }) => {
  await openApp(page, '?t=1&cloud.quality=low');
  await page.evaluate(() => {
    const m = window.noiseLab!.app.planet.mesh.material;
    m.fragmentShader = m.fragmentShader.replace('void main() {', 'void main() {\n  undefinedThing = 1.0;');
    m.needsUpdate = true;
    window.noiseLab!.app.invalidate();
  });
  const alert = page.getByRole('alert');
  await expect(alert).toBeVisible();
  await expect(alert).toContainText('A shader failed to compile');
  await expect(alert).toContainText(/line \d+: undefinedThing = 1\.0;/);
});

test.describe('no leaks', () => {
  test.use({ viewport: { width: 160, height: 100 } });

  test('200 Detail changes and 50 preset switches leave geometries and textures where they started', async ({
    page,
  }) => {
    test.setTimeout(180_000);
    await openApp(page, '?t=1&cloud.quality=low');
    const memory = () => page.evaluate(() => ({ ...window.noiseLab!.app.renderer.info.memory }));
    // The second frame makes the last of what every frame uses (the history's other target).
    await page.evaluate(() => window.noiseLab!.renderAt(1));
    const start = await memory();
    await page.evaluate(async () => {
      for (let i = 0; i < 200; i++) {
        window.noiseLab!.set('planet.detail', 1 + (i % 24));
        await window.noiseLab!.renderAt(1);
      }
      window.noiseLab!.set('planet.detail', 40);
      await window.noiseLab!.renderAt(1);
    });
    expect(await memory()).toEqual(start);
    const names = ['Blue marble', 'Weather', 'Rocky moon', 'Ocean world', 'Gas giant', 'Storm cloud'];
    await page.evaluate(async (list) => {
      for (let i = 0; i < 50; i++) {
        window.noiseLab!.preset(list[i % list.length]!);
        await window.noiseLab!.renderAt(1);
      }
      window.noiseLab!.preset('Blue marble');
      await window.noiseLab!.renderAt(1);
    }, names);
    expect(await memory()).toEqual(start);
  });

  test('600 frames run with no console error', async ({ page }) => {
    test.setTimeout(180_000);
    const w = watch(page);
    await openApp(page, '?cloud.quality=low');
    const start = Number(await page.locator('#scene').getAttribute('data-frame'));
    await page.waitForFunction(
      (s) => Number(document.querySelector<HTMLElement>('#scene')!.dataset.frame) >= s + 600,
      start,
      { timeout: 170_000 },
    );
    expect(w.errors).toEqual([]);
  });
});
