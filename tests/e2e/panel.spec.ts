import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { SCHEMA } from '../../src/model/params';
import { differenceMask, openApp, shoot } from './helpers';

for (const [width, height] of [
  [1280, 720],
  [1920, 1080],
] as const) {
  test(`on first load at ${width}×${height} the open panel fits the window: nothing to scroll`, async ({ page }) => {
    await page.setViewportSize({ width, height });
    await openApp(page, '?t=2');
    const fit = await page.evaluate(() => {
      const root = document.querySelector<HTMLElement>('.lil-gui.lil-root')!;
      const scrollers = [root, ...root.querySelectorAll<HTMLElement>('.lil-children')].filter(
        (el) => getComputedStyle(el).overflowY !== 'visible',
      );
      return {
        closed: root.classList.contains('lil-closed'),
        bottom: root.getBoundingClientRect().bottom,
        overflow: Math.max(0, ...scrollers.map((el) => el.scrollHeight - el.clientHeight)),
        open: window.noiseLab!.gui.folders.filter((f) => !f._closed).map((f) => f._title),
      };
    });
    expect(fit.closed).toBe(false);
    expect(fit.open).toEqual(['Planet']);
    expect(fit.bottom).toBeLessThanOrEqual(height);
    expect(fit.overflow).toBe(0);
  });
}

test("every control explains itself: its help is its name's title, and a tap on the name shows it without changing the control", async ({
  browser,
}) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  await openApp(page, '?t=2', { panel: true });
  const titles = await page.evaluate(() =>
    window
      .noiseLab!.gui.controllersRecursive()
      .map((c) => ({ path: c.domElement.dataset.path ?? c.property, title: c.$name.title })),
  );
  const help = new Map<string, string>(SCHEMA.map((s) => [s.path, s.help]));
  for (const { path, title } of titles) {
    expect(title.length, path).toBeGreaterThan(15);
    // A schema entry's title is its help (time's controls add why they rest while ?t= holds time).
    if (help.has(path)) expect(title.startsWith(help.get(path)!), path).toBe(true);
  }
  expect(titles.filter((t) => help.has(t.path))).toHaveLength(SCHEMA.length);

  // A checkbox, a slider and a choice: the tap shows the help and leaves the value alone.
  for (const path of ['planet.enabled', 'planet.octaves', 'planet.basis']) {
    const row = page.locator(`.lil-controller[data-path="${path}"]`);
    const before = await page.evaluate(() => JSON.stringify(window.noiseLab!.params));
    await row.locator('.lil-name').tap();
    const line = row.locator('xpath=following-sibling::*[1]');
    await expect(line, path).toHaveClass('help');
    await expect(line, path).toBeVisible();
    await expect(line, path).toHaveText(help.get(path)!);
    await row.locator('.lil-name').tap();
    await expect(line, path).toBeHidden();
    expect(await page.evaluate(() => JSON.stringify(window.noiseLab!.params)), path).toBe(before);
  }
  await context.close();
});

/** A control as the walk sees it: its schema path (or its property, for Preset and Step), kind and range. */
interface Control {
  id: string;
  kind: 'number' | 'bool' | 'option' | 'text';
  value: unknown;
  min?: number;
  max?: number;
  options?: unknown[];
}

/** The controls shown now, save the buttons and Share & save (actions and text: demo.spec.ts tries them). */
function shownControls(page: Page): Promise<Control[]> {
  return page.evaluate(() =>
    window
      .noiseLab!.gui.controllersRecursive()
      .filter((c) => {
        if (c._hidden || c.parent._hidden || c.parent._title === 'Share & save') return false;
        return typeof (c.object as Record<string, unknown>)[c.property] !== 'function';
      })
      .map((c) => {
        const any = c as unknown as {
          _min?: number;
          _max?: number;
          $select?: HTMLSelectElement;
          $input?: HTMLInputElement;
        };
        const id = c.domElement.dataset.path ?? c.property;
        const value = c.getValue();
        if (any.$select)
          return { id, kind: 'option' as const, value, options: [...any.$select.options].map((o) => o.textContent) };
        if (any._min !== undefined) return { id, kind: 'number' as const, value, min: any._min, max: any._max };
        if (any.$input?.type === 'checkbox') return { id, kind: 'bool' as const, value };
        return { id, kind: 'text' as const, value };
      }),
  );
}

/** Where the walk moves a control: a number to its lower end (its upper, if it is there), a switch over, a choice to each other option. */
function targets(c: Control): unknown[] {
  if (c.kind === 'number') return [c.value === c.min ? c.max : c.min];
  if (c.kind === 'bool') return [!c.value];
  if (c.kind === 'option') return c.options!.filter((o) => o !== c.value);
  throw new Error(`the walk cannot move ${c.id}, a text field`);
}

/** Set a control as the panel does (its slow ones apply on release), and draw the frozen frame. */
async function move(page: Page, id: string, value: unknown): Promise<void> {
  await page.evaluate(
    async ([target, v]) => {
      const c = window
        .noiseLab!.gui.controllersRecursive()
        .find((x) => (x.domElement.dataset.path ?? x.property) === target)!;
      c.setValue(v);
      (c as unknown as { _callOnFinishChange(): void })._callOnFinishChange();
      await window.noiseLab!.renderAt(2);
    },
    [id, value] as const,
  );
}

/** Every parameter, and the Preset and Step pickers' choices. */
function snapshot(page: Page): Promise<string> {
  return page.evaluate(() =>
    JSON.stringify({
      params: window.noiseLab!.params,
      pickers: window
        .noiseLab!.gui.controllers.concat(window.noiseLab!.gui.folders.flatMap((f) => f.controllers))
        .filter((c) => c.property === 'preset' || c.property === 'step')
        .map((c) => c.getValue()),
    }),
  );
}

/** Back to the saved state; the next move draws it (SwiftShader draws a state the same way every time). */
async function restore(page: Page, saved: string): Promise<void> {
  await page.evaluate((json) => {
    const { params, pickers } = JSON.parse(json) as {
      params: Record<string, Record<string, unknown>>;
      pickers: unknown[];
    };
    for (const [group, values] of Object.entries(params))
      for (const [key, v] of Object.entries(values)) window.noiseLab!.set(`${group}.${key}`, v);
    const gui = window.noiseLab!.gui;
    gui.controllers
      .concat(gui.folders.flatMap((f) => f.controllers))
      .filter((c) => c.property === 'preset' || c.property === 'step')
      .forEach((c, i) => {
        (c.object as Record<string, unknown>)[c.property] = pickers[i];
        c.updateDisplay();
      });
  }, saved);
}

/** What a control can change: the canvas, the frame-time overlay, or (the Export folder's) the exported PNG, mesh or maps. */
type Effect = 'canvas' | 'stats' | 'export' | 'mesh' | 'maps';
const EXPORTS_OF: Record<string, Effect> = {
  'export.detail': 'mesh',
  'export.colour': 'mesh',
  'export.layout': 'maps',
};
const effectOf = (id: string): Effect =>
  EXPORTS_OF[id] ?? (id.startsWith('export.') ? 'export' : id === 'view.stats' ? 'stats' : 'canvas');

/** The effect now; the canvas as last drawn. */
async function effect(page: Page, kind: Effect): Promise<PNG | string> {
  if (kind === 'export' || kind === 'mesh' || kind === 'maps') {
    return page.evaluate(async (k) => {
      const lab = window.noiseLab!;
      const blob =
        k === 'mesh' ? await lab.exportPlanet() : k === 'maps' ? await lab.exportMaps() : await lab.exportImage({});
      const bytes = new Uint8Array(await blob.arrayBuffer());
      let h = 0;
      for (const b of bytes) h = (Math.imul(h, 31) + b) | 0;
      return `${bytes.length}:${h}`;
    }, kind);
  }
  if (kind === 'stats') {
    // The meter is fetched the first time it is turned on: wait (a few seconds at most) until it shows what the control says.
    await page
      .waitForFunction(
        () =>
          (document.querySelector<HTMLElement>('#stats')?.checkVisibility() ?? false) ===
          window.noiseLab!.params.view.stats,
        null,
        { timeout: 5000 },
      )
      .catch(() => {});
    return page.evaluate(() => String(document.querySelector<HTMLElement>('#stats')?.checkVisibility() ?? false));
  }
  return shoot(page);
}

const changed = (a: PNG | string, b: PNG | string): number =>
  typeof a === 'string' || typeof b === 'string'
    ? Number(a !== b) * 1e9
    : differenceMask(a, b).reduce((n, m) => n + m, 0);

const SWITCHES_VIEW = new Set(['view.mode', 'step']);

/**
 * Move every shown control to its other end, or to each option, and check that what it controls
 * changes, or that the control says why it cannot (its `data-inert`, also in its title). Controls
 * that a move brings into view (a basis's own options) are walked there, before the move is undone.
 */
async function walk(
  page: Page,
  done: Set<string>,
  log: string[],
  before: ReadonlySet<string> = new Set(),
): Promise<void> {
  const shown = await shownControls(page);
  const ids = new Set(shown.map((c) => c.id));
  // This state's picture, drawn last; every move below comes back to this state.
  const unmovedEffects = new Map<Effect, PNG | string>([['canvas', await effect(page, 'canvas')]]);
  const unmovedOf = async (kind: Effect): Promise<PNG | string> => {
    if (!unmovedEffects.has(kind)) unmovedEffects.set(kind, await effect(page, kind));
    return unmovedEffects.get(kind)!;
  };
  for (const c of shown) {
    if (done.has(c.id) || before.has(c.id)) continue;
    done.add(c.id);
    const kind = effectOf(c.id);
    const unmoved = await unmovedOf(kind);
    const inert = await page.evaluate(
      (path) => document.querySelector<HTMLElement>(`.lil-controller[data-path="${path}"]`)?.dataset.inert ?? '',
      c.id,
    );
    for (const target of targets(c)) {
      const started = Date.now();
      const saved = await snapshot(page);
      await move(page, c.id, target);
      let n = changed(unmoved, await effect(page, kind));
      let moved = target;
      // A slider whose two ends draw alike (an angle over a half turn) is tried at its middle too.
      if (n === 0 && c.kind === 'number') {
        moved = Number(((c.min! + c.max!) / 2).toFixed(3));
        await move(page, c.id, moved);
        n = changed(unmoved, await effect(page, kind));
      }
      log.push(
        `${c.id} → ${String(moved)}: ${n >= 1e9 ? 'changed' : `${n} px`}${inert ? ' (inert)' : ''} ${Date.now() - started} ms`,
      );
      if (inert) expect(n, `${c.id} says it changes nothing now, yet moving it changed the picture`).toBe(0);
      else
        expect(
          n,
          `${c.id} → ${String(moved)} changed nothing, and the control does not say why`,
        ).toBeGreaterThanOrEqual(20);
      // What a switch of view brings (the slice's controls) the noise-view walk covers.
      if (!SWITCHES_VIEW.has(c.id)) await walk(page, done, log, ids);
      await restore(page, saved);
    }
  }
}

// Low quality and computed noise keep each of the walk's frames cheap (no re-bake for each of the
// cloud's bases); Quality and Noise source are walked through the others.
// A 256-pixel export keeps the Export folder's checks quick; Size is walked down to 64.
const WALK = '?t=2&cloud.quality=low&cloud.noiseSource=procedural&export.size=256';

test('no dead controls: in the scene and in the noise view, every shown control, moved to its other end or to each option, changes the picture or says why not', async ({
  page,
}) => {
  test.setTimeout(600_000);
  const ids = async (): Promise<string[]> => (await shownControls(page)).map((c) => c.id).sort();
  // The defaults show the same controls as the walk's cheaper start.
  await openApp(page, '?t=2', { panel: true });
  const atDefaults = await ids();
  const log: string[] = [];
  const scene = new Set<string>();
  await openApp(page, WALK, { panel: true });
  expect(await ids()).toEqual(atDefaults);
  await page.evaluate(() => window.noiseLab!.renderAt(2));
  await walk(page, scene, log).finally(() => console.log(log.join('\n')));
  // Time's controls say why they rest, and only they (the reuse cycle at each of its options).
  expect(log.filter((l) => l.includes('(inert)')).map((l) => l.split(' ')[0])).toEqual([
    'cloud.temporal',
    'cloud.cycle',
    'cloud.cycle',
    'cloud.cycle',
    'animation.speed',
    'animation.paused',
    'view.autoRotate',
  ]);

  const sliceLog: string[] = [];
  // Presets are looks for the scene (walked there); some leave the slice's noise as it is.
  const slice = new Set<string>(['preset']);
  await openApp(page, `${WALK}&view.mode=noise`, { panel: true });
  await page.evaluate(() => window.noiseLab!.renderAt(2));
  await walk(page, slice, sliceLog).finally(() => console.log(sliceLog.join('\n')));
  expect(slice).not.toContain('light.azimuth');
  expect(slice).not.toContain('cloud.density');
  // Compare with is each source's own: the cloud's shows with the cloud's noise in the difference
  // layer, a state two moves away. Walk it there, the rest being walked already.
  await openApp(page, `${WALK}&view.mode=noise&explorer.source=cloud&explorer.layer=difference`, { panel: true });
  await page.evaluate(() => window.noiseLab!.renderAt(2));
  const shownThere = await ids();
  expect(shownThere).toContain('cloud.compare');
  const cloudCompare = new Set(shownThere.filter((id) => id !== 'cloud.compare'));
  await walk(page, cloudCompare, sliceLog).finally(() =>
    console.log(sliceLog.filter((l) => l.startsWith('cloud.compare')).join('\n')),
  );
  if (cloudCompare.has('cloud.compare')) slice.add('cloud.compare');

  // Together they moved every control of the schema, the Step, the Preset, and each option of each choice.
  // (A code is not a panel row: its button opens the editor, and custom.spec.ts checks that the code draws.)
  for (const spec of SCHEMA.filter((s) => s.kind !== 'code'))
    expect(scene.has(spec.path) || slice.has(spec.path), spec.path).toBe(true);
  for (const id of ['preset', 'step']) expect(scene.has(id) || slice.has(id), id).toBe(true);
  const moves = (id: string): number => [...log, ...sliceLog].filter((l) => l.startsWith(`${id} → `)).length;
  for (const spec of SCHEMA.filter((s) => s.kind === 'enum'))
    expect(moves(spec.path), spec.path).toBeGreaterThanOrEqual(
      (spec as { options: readonly string[] }).options.length - 1,
    );
});
