// The custom basis: the user's GLSL in the planet, the cloud, the noise view, the
// spectrum, the exports and links, checked against the app's own noise.
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { DEFAULT_CODE, TEMPLATES } from '../../src/custom/templates';
import { encodeCode } from '../../src/model/codec';
import { diffFraction, openApp, shoot, watch } from './helpers';

const IMPROVED = readFileSync(new URL('./fixtures/improved-noise.glsl', import.meta.url), 'utf8');
const WHITE = TEMPLATES.find((t) => t.name === 'White noise')!.code;

/** The editor's parts, inside its shadow root. */
const editor = (page: Page, source = 'planet') => {
  const host = page.locator(`#editor-${source}`);
  return {
    host,
    content: host.locator('.cm-content'),
    status: host.locator('.status'),
    readout: host.locator('.readout'),
    run: host.locator('button.run'),
  };
};

/** Submit code as the editor does after a pause in typing; resolves to whether it runs. */
const submit = (page: Page, code: string, source = 'planet'): Promise<boolean> =>
  page.evaluate(([c, s]) => window.noiseLab!.app.custom.submit(s as 'planet', c!), [code, source] as const);

const render = (page: Page, t = 1): Promise<void> => page.evaluate((time) => window.noiseLab!.renderAt(time), t);

/** A grid of points in [-2, 2]³. */
function grid(n = 12): Float32Array {
  const out: number[] = [];
  for (let i = 0; i < n; i++)
    for (let j = 0; j < n; j++)
      for (let k = 0; k < 3; k++)
        out.push(-2 + (4 * (i + 0.31)) / n, -2 + (4 * (j + 0.17)) / n, -2 + (4 * (k * 4 + (i % 4) + 0.5)) / 12);
  return new Float32Array(out);
}

const sample = async (page: Page, source: 'planet' | 'cloud', points: Float32Array): Promise<number[]> =>
  page.evaluate(async ([s, p]) => Array.from(await window.noiseLab!.sample(s as 'planet', new Float32Array(p))), [
    source,
    Array.from(points),
  ] as const);

const largest = (a: number[], b: number[]): number => a.reduce((m, v, i) => Math.max(m, Math.abs(v - b[i]!)), 0);

test.describe('custom basis', () => {
  test("a compile error shows at its line in the user's text, with the driver's message, while the last working code stays on screen; typing fires no shortcut", async ({
    page,
  }) => {
    const w = watch(page);
    const downloads: string[] = [];
    page.on('download', (d) => downloads.push(d.suggestedFilename()));
    await openApp(page, '?t=1&planet.basis=custom&cloud.enabled=false');
    const { content, status, host } = editor(page);
    await expect(host).toBeVisible();
    await render(page);
    const before = await shoot(page);
    // Type, as a user does, a function that calls what does not exist, on the code's last line.
    const line = DEFAULT_CODE.split('\n').length;
    expect(line).toBeGreaterThan(20);
    const typed = 'float broken(float s) { return notDeclared * s; }';
    await content.click();
    await page.keyboard.press('Control+End');
    await page.keyboard.type(typed);
    await expect(status).toHaveAttribute('data-kind', 'error');
    await expect(status).toContainText(`Line ${line}: `);
    await expect(status).toContainText('notDeclared');
    const report = await page.evaluate(() => window.noiseLab!.app.custom.reports.planet!);
    expect(report.errors[0]!.line).toBe(line);
    expect(report.code.split('\n')[line - 1]).toBe(typed);
    // The marker sits on that line in the editor.
    await expect(host.locator('.cm-lintRange-error')).toHaveText(typed);
    // Space, H and S typed in the editor are text, not the page's shortcuts.
    await page.keyboard.type(' hs');
    expect(await page.evaluate(() => [window.noiseLab!.params.animation.paused, window.noiseLab!.gui._hidden])).toEqual(
      [false, false],
    );
    // The store kept the working code, so the planet is as it was.
    expect(await page.evaluate(() => window.noiseLab!.params.planet.code)).toBe(DEFAULT_CODE);
    await render(page);
    expect(diffFraction(before, await shoot(page), 0)).toBe(0);
    // S saves a PNG, a download: none came of the typed s. S outside the editor (the shot took its
    // focus) does save one, so the check can fail; a save the typed s began would have come first.
    expect(downloads).toEqual([]);
    const saved = page.waitForEvent('download');
    await page.keyboard.press('s');
    expect((await saved).suggestedFilename()).toBe('noise-lab.png');
    expect(downloads).toEqual(['noise-lab.png']);
    // Mend it: it compiles, runs, and the store holds the editor's text. (The shot hid the editor, which took its focus.)
    await content.click();
    await page.keyboard.press('Control+End');
    for (let i = 0; i < ' hs'.length + 'notDeclared * s; }'.length; i++) await page.keyboard.press('Backspace');
    await page.keyboard.type('0.0 * s; }');
    await expect(status).toHaveAttribute('data-kind', 'ok');
    await expect(host.locator('.cm-lintRange-error')).toHaveCount(0);
    const code = await page.evaluate(() => window.noiseLab!.params.planet.code as string);
    expect(code.split('\n')[line - 1]).toBe('float broken(float s) { return 0.0 * s; }');
    expect(w.errors.filter((e) => !/GL_INVALID|WebGL/.test(e))).toEqual([]);
  });

  test('an error past the first lines, a missing userNoise, and a clash with a name of the app are all reported, and nothing throws', async ({
    page,
  }) => {
    const w = watch(page);
    await openApp(page, '?t=1&planet.basis=custom&cloud.enabled=false');
    const lines = DEFAULT_CODE.split('\n');
    const at = lines.findIndex((l) => l.includes('vec3 f = p - floor(p);'));
    lines[at] = '  vec3 f = p - floor(p) + undeclaredOffset;';
    expect(await submit(page, lines.join('\n'))).toBe(false);
    expect(await page.evaluate(() => window.noiseLab!.app.custom.reports.planet!.errors[0]!.line)).toBe(at + 1);
    expect(await submit(page, 'float myNoise(vec3 p) { return 0.0; }')).toBe(false);
    await expect(editor(page).status).toContainText('userNoise');
    // improvedNoise3 is the app's own, with this very signature: a redefinition.
    expect(
      await submit(
        page,
        'float improvedNoise3(vec3 p) { return 0.0; }\nfloat userNoise(vec3 p) { return improvedNoise3(p); }',
      ),
    ).toBe(false);
    expect(await page.evaluate(() => window.noiseLab!.app.custom.reports.planet!.errors[0]!.line)).toBe(1);
    // An endless loop compiles; it is the GPU that must give up on it (the context-loss test).
    expect(await page.evaluate(() => window.noiseLab!.params.planet.code)).toBe(DEFAULT_CODE);
    await render(page);
    expect(w.errors.filter((e) => !/GL_INVALID|WebGL/.test(e))).toEqual([]);
  });

  test("a code that compiles alone but clashes with a name in the planet's own shader: the code before runs again, the error is at its line, and nothing throws", async ({
    page,
  }) => {
    const w = watch(page);
    await openApp(page, '?t=1&planet.basis=custom&cloud.enabled=false');
    await render(page);
    const before = await shoot(page);
    // uBakeSize is a uniform of the planet's bake shader only: the probe, which has none, takes the code.
    const clash = 'float uBakeSize = 0.0;\nfloat userNoise(vec3 p) { return sin(p.x) + uBakeSize; }';
    expect(await submit(page, clash)).toBe(true);
    await render(page);
    const { status } = editor(page);
    await expect(status).toHaveAttribute('data-kind', 'error');
    await expect(status).toContainText("in the app's planet shader");
    const report = await page.evaluate(() => window.noiseLab!.app.custom.reports.planet!);
    expect([report.ok, report.code, report.errors[0]!.line]).toEqual([false, clash, 1]);
    expect(await page.evaluate(() => window.noiseLab!.params.planet.code)).toBe(DEFAULT_CODE);
    expect(await page.evaluate(() => window.noiseLab!.editors.get('planet')!.code)).toBe(clash);
    await render(page);
    expect(diffFraction(before, await shoot(page), 0)).toBe(0);
    expect(w.errors.filter((e) => !/GL_INVALID|WebGL/.test(e))).toEqual([]);
  });

  test('the default template drives the planet, the cloud and the noise view: each is the built-in value noise with cosine interpolation it writes out, and not Perlin', async ({
    page,
  }) => {
    test.setTimeout(180_000);
    await openApp(page, '?t=1&cloud.noiseSource=procedural&cloud.quality=low');
    await page.evaluate(() => window.noiseLab!.editors.open('planet'));
    const points = grid();
    const shots: Record<string, Awaited<ReturnType<typeof shoot>>> = {};
    const states: [string, Record<string, unknown>][] = [
      ['planet', { 'cloud.enabled': false, 'planet.enabled': true, 'view.mode': 'scene' }],
      ['cloud', { 'cloud.enabled': true, 'planet.enabled': false, 'view.mode': 'scene' }],
      ['noise view', { 'cloud.enabled': true, 'planet.enabled': true, 'view.mode': 'noise' }],
    ];
    for (const basis of ['custom', 'value', 'perlin']) {
      await page.evaluate((b) => {
        for (const s of ['planet', 'cloud']) {
          window.noiseLab!.set(`${s}.basis`, b);
          window.noiseLab!.set(`${s}.interpolation`, 'cosine');
        }
      }, basis);
      for (const [name, state] of states) {
        await page.evaluate((st) => Object.entries(st).forEach(([k, v]) => window.noiseLab!.set(k, v)), state);
        await render(page);
        shots[`${basis} ${name}`] = await shoot(page);
      }
      shots[`${basis} samples`] = {
        data: [...(await sample(page, 'planet', points)), ...(await sample(page, 'cloud', points))],
      } as never;
    }
    const values = (b: string) => (shots[`${b} samples`] as unknown as { data: number[] }).data;
    // The numbers: the template is the built-in, to float rounding; Perlin is another noise.
    expect(largest(values('custom'), values('value'))).toBeLessThan(1e-3);
    expect(largest(values('custom'), values('perlin'))).toBeGreaterThan(0.2);
    for (const [name] of states) {
      const same = diffFraction(shots[`custom ${name}`]!, shots[`value ${name}`]!, 8);
      const other = diffFraction(shots[`custom ${name}`]!, shots[`perlin ${name}`]!, 8);
      expect(same, `${name}: custom against value`).toBeLessThan(0.02);
      expect(other, `${name}: custom against perlin`).toBeGreaterThan(0.05);
    }
  });

  test('in the noise view the custom basis has the lattice, the colour maps and the readout under the cursor, as any basis', async ({
    page,
  }) => {
    await openApp(page, '?t=1&planet.basis=custom&cloud.enabled=false&view.mode=noise');
    await render(page);
    const grey = await shoot(page);
    await page.evaluate(() => window.noiseLab!.set('explorer.colormap', 'viridis'));
    await render(page);
    const viridis = await shoot(page);
    expect(diffFraction(grey, viridis, 8)).toBeGreaterThan(0.5);
    await page.evaluate(() => window.noiseLab!.set('explorer.lattice', true));
    await render(page);
    expect(diffFraction(viridis, await shoot(page), 8)).toBeGreaterThan(0.01);
    // The readout is the custom noise at the point under the pointer (above the editor's sheet),
    // the value the grey picture draws there as 0.5 + 0.5 v: the mean of the four pixels about the
    // pointer, which sits on their corner. (A flipped axis reads another point.)
    await page.evaluate(
      () => (window.noiseLab!.set('explorer.colormap', 'grey'), window.noiseLab!.set('explorer.lattice', false)),
    );
    await render(page);
    const shot = await shoot(page);
    expect(diffFraction(grey, shot, 0)).toBe(0);
    const box = (await page.locator('#scene').boundingBox())!;
    const readout = () => page.evaluate(() => Number(document.querySelector<HTMLElement>('#scene')!.dataset.readout));
    for (const [x, y] of [
      [60, 40],
      [250, 30],
      [160, 45],
    ] as const) {
      const p = await page.evaluate(
        ([px, py]) =>
          window.noiseLab!.app.explorer.pointAt(px, py, window.noiseLab!.app.canvas.getBoundingClientRect().width)!,
        [x, y] as const,
      );
      const expected = (await sample(page, 'planet', new Float32Array(p)))[0]!;
      let drawn = 0;
      for (const [dx, dy] of [
        [-1, -1],
        [0, -1],
        [-1, 0],
        [0, 0],
      ])
        drawn += ((shot.data[((y + dy!) * shot.width + x + dx!) * 4]! / 255) * 2 - 1) / 4;
      await page.mouse.move(box.x + x, box.y + y);
      await expect.poll(readout).toBeCloseTo(expected, 4);
      console.log(`readout at ${x}, ${y}: ${expected.toFixed(4)}, drawn ${drawn.toFixed(4)}`);
      // Measured within 0.003; a grey level is 0.008.
      expect(Math.abs(expected - drawn), `${x}, ${y}`).toBeLessThan(0.01);
    }
  });

  test('a copy of Improved Noise, named fade, lerp and grad as Perlin named them, compared with the built-in Perlin: 0 difference; without the fade, the difference layer shows where', async ({
    page,
  }) => {
    test.setTimeout(120_000);
    await openApp(
      page,
      '?t=1&planet.basis=custom&cloud.enabled=false&view.mode=noise&explorer.layer=difference&explorer.width=3',
    );
    const { readout } = editor(page);
    expect(await submit(page, IMPROVED)).toBe(true);
    await expect(readout).toContainText('largest difference 0,');
    await expect(readout).toContainText('mean 0.');
    const host = editor(page).host;
    expect(Number(await host.getAttribute('data-largest'))).toBe(0);
    await render(page);
    const same = await shoot(page);
    // Black where they agree: everywhere.
    const lit = (png: typeof same, level = 12): number => {
      let n = 0;
      for (let i = 0; i < png.data.length; i += 4) if (png.data[i]! + png.data[i + 1]! + png.data[i + 2]! > level) n++;
      return n / (png.width * png.height);
    };
    expect(lit(same)).toBe(0);
    // Forget the fade: the readout says how much, the layer where (all but the lattice's planes).
    expect(await submit(page, IMPROVED.replace('return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);', 'return t;'))).toBe(
      true,
    );
    await expect(readout).not.toContainText('largest difference 0,');
    expect(Number(await host.getAttribute('data-largest'))).toBeGreaterThan(0.05);
    await render(page);
    expect(lit(await shoot(page))).toBeGreaterThan(0.3);
    // Compare with is the choice it names: the default template is value noise with cosine
    // interpolation, so against value (cosine) it agrees, against Perlin it does not.
    await page.evaluate(() => window.noiseLab!.set('planet.interpolation', 'cosine'));
    expect(await submit(page, DEFAULT_CODE)).toBe(true);
    await expect.poll(async () => Number(await host.getAttribute('data-largest'))).toBeGreaterThan(0.05);
    await render(page);
    // A channel sum over 60 is a difference over about 1.6e-3.
    expect(lit(await shoot(page), 60)).toBeGreaterThan(0.3);
    await page.evaluate(() => window.noiseLab!.set('planet.compare', 'value'));
    await expect(readout).toContainText('Against value');
    // SwiftShader's cos, which the template calls, is off by about 3e-4; the app's is exact.
    await expect.poll(async () => Number(await host.getAttribute('data-largest'))).toBeLessThan(1e-3);
    await render(page);
    expect(lit(await shoot(page), 60)).toBe(0);
  });

  test('white noise: the spectrum of the white-noise template is flat, its fitted slope within ±0.3 of 0', async ({
    page,
  }) => {
    await openApp(page, '?t=1&planet.basis=custom&cloud.enabled=false');
    await page.evaluate(() => void (document.querySelector<HTMLDetailsElement>('#analysis')!.open = true));
    const slope = async (): Promise<number> => {
      const shown = await page.locator('#analysis').getAttribute('data-shown');
      await page.waitForFunction(
        (s) =>
          document.querySelector<HTMLElement>('#analysis')!.dataset.shown !== s ||
          document.querySelector<HTMLElement>('#analysis')!.dataset.requested === s,
        shown,
      );
      await page.waitForFunction(
        () =>
          document.querySelector<HTMLElement>('#analysis')!.dataset.shown ===
          document.querySelector<HTMLElement>('#analysis')!.dataset.requested,
      );
      return Number(await page.locator('#analysis').getAttribute('data-slope'));
    };
    // The value template first: a steep spectrum, so the measure can tell.
    expect(await slope()).toBeLessThan(-2.5);
    expect(await submit(page, WHITE)).toBe(true);
    await page.waitForFunction(
      () =>
        document.querySelector<HTMLElement>('#analysis')!.dataset.shown ===
          document.querySelector<HTMLElement>('#analysis')!.dataset.requested &&
        Math.abs(Number(document.querySelector<HTMLElement>('#analysis')!.dataset.slope)) < 1,
    );
    expect(Math.abs(await slope())).toBeLessThanOrEqual(0.3);
  });

  test('a link carries the code exactly, and opens with it in the editor and running; saved looks keep it', async ({
    page,
    context,
  }) => {
    await openApp(page, '?t=1&cloud.enabled=false');
    await page.evaluate(() => window.noiseLab!.set('planet.basis', 'custom'));
    expect(await submit(page, IMPROVED)).toBe(true);
    const link = await page.evaluate(() => window.noiseLab!.link());
    expect(link).toMatch(/#planet\.code=[A-Za-z0-9_-]+$/);
    expect(link).toContain('planet.basis=custom');
    const other = await context.newPage();
    await other.goto(link.replace(/^https?:\/\/[^/]+/, ''));
    await other.waitForFunction(() => Number(document.querySelector<HTMLCanvasElement>('#scene')?.dataset.frame) > 0);
    expect(await other.evaluate(() => window.noiseLab!.params.planet.code)).toBe(IMPROVED);
    expect(await other.evaluate(() => window.noiseLab!.params.planet.basis)).toBe('custom');
    await expect(other.locator('#editor-planet .cm-content')).toContainText('Ken Perlin');
    expect(
      await other.locator('#editor-planet').evaluate((el) => el.shadowRoot!.querySelector('.cm-content')!.textContent),
    ).toBe(IMPROVED.replace(/\n/g, ''));
    await other.close();
    // A saved look, then Reset, then Load: the code comes back.
    await page.evaluate(() => {
      const share = window.noiseLab!.gui.folders.find((f) => f._title === 'Share & save')!;
      share.controllers
        .find((c) => c.property === 'save')!
        .domElement.querySelector('button')!
        .click();
      window
        .noiseLab!.gui.folders.find((f) => f._title === 'View')!
        .controllers.find((c) => c.property === 'reset')!
        .domElement.querySelector('button')!
        .click();
    });
    expect(await page.evaluate(() => window.noiseLab!.params.planet.code)).toBe(DEFAULT_CODE);
    // The editor shows what runs: a code from elsewhere (Reset, a saved look) replaces its text.
    const shown = (): Promise<string> => page.evaluate(() => window.noiseLab!.editors.get('planet')!.code);
    expect(await shown()).toBe(DEFAULT_CODE);
    await page.evaluate(() =>
      window
        .noiseLab!.gui.folders.find((f) => f._title === 'Share & save')!
        .controllers.find((c) => c.property === 'load')!
        .domElement.querySelector('button')!
        .click(),
    );
    expect(await page.evaluate(() => window.noiseLab!.params.planet.code)).toBe(IMPROVED);
    expect(await shown()).toBe(IMPROVED);
  });

  test("the code's length limit: over 16 KB, or a parameter that does not decode, is refused with a warning and a status line, and the rest of the link applies", async ({
    page,
  }) => {
    const warnings: string[] = [];
    page.on('console', (m) => m.type() === 'warning' && warnings.push(m.text()));
    // 16 KB and one byte, compressed to a short parameter.
    const long = `${DEFAULT_CODE}\n//${'x'.repeat(16 * 1024 - DEFAULT_CODE.length - 2)}`;
    expect(new TextEncoder().encode(long).length).toBe(16 * 1024 + 1);
    const fits = long.slice(0, -1);
    await openApp(
      page,
      `?t=1&planet.basis=custom&planet.octaves=3&cloud.enabled=false#planet.code=${encodeCode(long)}&cloud.code=@@not-base64`,
    );
    expect(
      await page.evaluate(() => [window.noiseLab!.params.planet.octaves, window.noiseLab!.params.planet.code]),
    ).toEqual([3, DEFAULT_CODE]);
    expect(warnings.some((w) => /planet\.code: the link's code holds more than the 16 KB/.test(w))).toBe(true);
    expect(warnings.some((w) => /cloud\.code: the link's code is not URL-safe base64/.test(w))).toBe(true);
    await expect(editor(page).status).toContainText('16 KB');
    // Set directly: the same limit; one byte less is taken.
    expect(await page.evaluate((c) => window.noiseLab!.set('planet.code', c), long)).toBe(false);
    expect(await page.evaluate((c) => window.noiseLab!.set('planet.code', c), fits)).toBe(true);
  });

  test('the GPU gives up (the WebGL context is lost) while the custom basis runs: the app restores it, goes back to the built-in basis, keeps the code and says so; the code runs again only on Run', async ({
    page,
  }) => {
    // Room for the editor's buttons beside the panel.
    await page.setViewportSize({ width: 960, height: 600 });
    await openApp(page, '?t=1&planet.basis=custom&cloud.basis=custom&cloud.quality=low');
    expect(await submit(page, IMPROVED)).toBe(true);
    const { status, run, content } = editor(page);
    await page.evaluate(
      () =>
        ((window as unknown as { lose: WEBGL_lose_context }).lose = window
          .noiseLab!.app.renderer.getContext()
          .getExtension('WEBGL_lose_context')!),
    );
    await page.evaluate(() => (window as unknown as { lose: WEBGL_lose_context }).lose.loseContext());
    // Restored by the app, and drawing again.
    await page.waitForFunction(() => !window.noiseLab!.app.renderer.getContext().isContextLost());
    expect(
      await page.evaluate(() => [window.noiseLab!.params.planet.basis, window.noiseLab!.params.cloud.basis]),
    ).toEqual(['perlin', 'perlin']);
    expect(await page.evaluate(() => window.noiseLab!.params.planet.code)).toBe(IMPROVED);
    await expect(content).toContainText('Ken Perlin');
    await expect(status).toContainText('gave up');
    await expect(status).toHaveAttribute('data-kind', 'warning');
    // It draws again: the planet, lit, on the restored context.
    await render(page);
    const shot = await shoot(page);
    let bright = 0;
    for (let i = 0; i < shot.data.length; i += 4)
      if (shot.data[i]! + shot.data[i + 1]! + shot.data[i + 2]! > 150) bright++;
    expect(bright / (shot.width * shot.height)).toBeGreaterThan(0.01);
    expect(await page.evaluate(() => window.noiseLab!.params.planet.basis)).toBe('perlin');
    // A reload of the same link in this tab does not run it either.
    const link = await page.evaluate(() => window.noiseLab!.link().replace('?t=1&', '?t=1&planet.basis=custom&'));
    expect(link).toContain('planet.basis=custom');
    await page.goto(link.replace(/^https?:\/\/[^/]+/, ''));
    await page.waitForFunction(() => Number(document.querySelector<HTMLCanvasElement>('#scene')?.dataset.frame) > 0);
    expect(
      await page.evaluate(() => [window.noiseLab!.params.planet.basis, window.noiseLab!.params.planet.code]),
    ).toEqual(['perlin', IMPROVED]);
    await page.evaluate(() => window.noiseLab!.editors.open('planet'));
    await expect(status).toContainText('give up earlier');
    await expect(status).toHaveAttribute('data-kind', 'warning');
    // Run: it is the user's call.
    await run.click();
    expect(await page.evaluate(() => window.noiseLab!.params.planet.basis)).toBe('custom');
    await expect(status).toHaveAttribute('data-kind', 'ok');
    // Run also forgets the loss: the same link, reloaded, now runs the code. (A goto to the same
    // URL with a hash would not load the page again.)
    await page.reload();
    await page.waitForFunction(() => Number(document.querySelector<HTMLCanvasElement>('#scene')?.dataset.frame) > 0);
    expect(
      await page.evaluate(() => [window.noiseLab!.params.planet.basis, window.noiseLab!.params.planet.code]),
    ).toEqual(['custom', IMPROVED]);
  });

  test('the cloud computes the custom basis in the march, and bakes it where its Period says it repeats; Copy GLSL carries the code', async ({
    page,
  }) => {
    const w = watch(page);
    await openApp(page, '?t=1&cloud.basis=custom&planet.basis=custom&explorer.z=0.4');
    expect(await page.evaluate(() => window.noiseLab!.app.cloud.baked)).toBe(false);
    await page.evaluate(() => window.noiseLab!.set('cloud.period', 4));
    expect(await page.evaluate(() => window.noiseLab!.app.cloud.baked)).toBe(true);
    // The bake's passes compile with the code too: the baked cloud draws (the frame is not the
    // one without it), and no shader fails.
    await render(page);
    const baked = await shoot(page);
    // The march reads the bake (cloud.baked only reports the controls): the erosion's texture in
    // its place draws another cloud. (A march that computes its noise draws the same frame.)
    await page.evaluate(async () => {
      const u = window.noiseLab!.app.cloud.uniforms;
      (window as unknown as { bake: unknown }).bake = u.uBakedNoise.value;
      u.uBakedNoise.value = u.uBakedErosion.value;
      await window.noiseLab!.renderAt(1);
    });
    const swapped = await shoot(page);
    await page.evaluate(
      () => (window.noiseLab!.app.cloud.uniforms.uBakedNoise.value = (window as unknown as { bake: never }).bake),
    );
    const moved = diffFraction(baked, swapped, 8);
    console.log(`custom cloud, Period 4: ${moved.toFixed(3)} of the frame changed with the bake swapped`);
    // Measured 17% of the frame.
    expect(moved).toBeGreaterThan(0.02);
    await page.evaluate(() => window.noiseLab!.set('cloud.enabled', false));
    await render(page);
    // (About 4.6% of this frame is cloud; a bake that failed leaves none, 0%.)
    expect(diffFraction(baked, await shoot(page), 8)).toBeGreaterThan(0.02);
    expect(w.errors).toEqual([]);
    await page.evaluate(() => window.noiseLab!.set('cloud.enabled', true));
    // Exported GLSL holds the code and compiles alone (export.spec.ts runs it against sample).
    const glsl = await page.evaluate(() => window.noiseLab!.exportGlsl('planet'));
    expect(glsl).toContain(DEFAULT_CODE.trimEnd());
    // The code that runs, not the template: the user's own goes out.
    expect(await submit(page, WHITE)).toBe(true);
    const white = await page.evaluate(() => window.noiseLab!.exportGlsl('planet'));
    expect(white).toContain(WHITE.trimEnd());
    expect(white).not.toContain(DEFAULT_CODE.trimEnd());
  });
});
