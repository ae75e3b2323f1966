import { expect, test, type Page } from '@playwright/test';
import { controller, diffFraction, folder, frameCount, nextFrame, openApp, shoot } from './helpers';

/** A basis's own options, by basis: each shows only while its basis is chosen. */
const OWN: Record<string, string[]> = {
  value: ['Interpolation'],
  worley: ['Cells: f1 near, f2 next', 'Cells: distance', 'Cells: jitter'],
  gabor: ['Gabor: directions', 'Gabor: F0 (cycles a cell)', 'Gabor: bandwidth', 'Gabor: impulses a cell'],
};
const noise = (basis = 'perlin'): string[] => [
  'Basis',
  ...(OWN[basis] ?? []),
  'Fractal',
  'Octaves',
  'Persistence',
  'Frequency',
  'Lacunarity',
  'Warp',
  'Seed',
  ...(basis === 'simplex' ? [] : ['Period (cells, 0 off)']),
];
const shown = (page: Page, title: string): Promise<string[]> =>
  folder(page, title).locator('.lil-controller:visible .lil-name').allTextContents();

test("the panel shows the controls that apply: a basis's own options only while it is chosen", async ({ page }) => {
  await openApp(page, '?t=1', { panel: true });
  const expected: Record<string, string[]> = {
    Planet: ['Show planet', 'Detail', ...noise(), 'Amplitude', 'Heights', 'Sea level', 'Palette'],
    Cloud: [
      'Show cloud',
      'Shape',
      'Quality',
      'Temporal reuse',
      'Reuse cycle',
      'Noise source',
      ...noise(),
      'Density',
      'Coverage',
      'Profile (stratus–cumulus)',
      'Erosion',
      'Erosion frequency',
      'Forward scatter',
      'Sunlight',
      'Scattering octaves',
      'Powder',
    ],
    Light: ['Azimuth', 'Elevation'],
    Animation: ['Speed', 'Loop (s, 0 off)', 'Pause'],
    View: ['Show', 'Wireframe', 'Auto-rotate', 'Frame time', 'Reset'],
    // The slice's controls belong to the noise view; Tile needs a Period.
    'Noise view': ['Step'],
    Export: [
      'Size (px)',
      'Bits',
      'Mesh detail',
      'Mesh colour',
      'Map layout',
      'Save noise PNG',
      'Copy GLSL',
      'Export planet (.glb)',
      'Save planet maps',
    ],
  };
  for (const [title, names] of Object.entries(expected)) expect(await shown(page, title), title).toEqual(names);

  for (const basis of ['value', 'worley', 'gabor', 'simplex', 'perlin']) {
    await page.evaluate((b) => window.noiseLab!.set('planet.basis', b), basis);
    expect(await shown(page, 'Planet'), basis).toEqual([
      'Show planet',
      'Detail',
      ...noise(basis),
      'Amplitude',
      'Heights',
      'Sea level',
      'Palette',
    ]);
  }
  // Gabor's orientation is for kernels that share one; the sea is the terrain palette's.
  await page.evaluate(() =>
    ['planet.basis=gabor', 'planet.gaborDirections=anisotropic', 'planet.palette=lunar'].forEach((kv) =>
      window.noiseLab!.set(kv.split('=')[0]!, kv.split('=')[1]!),
    ),
  );
  expect(await shown(page, 'Planet')).toEqual([
    'Show planet',
    'Detail',
    'Basis',
    'Gabor: directions',
    'Gabor: F0 (cycles a cell)',
    'Gabor: orientation (°)',
    'Gabor: bandwidth',
    'Gabor: impulses a cell',
    ...noise().slice(1),
    'Amplitude',
    'Heights',
    'Palette',
  ]);
  // Simplex does not tile, so the cloud cannot bake it: Noise source goes, and the cloud computes it.
  await page.evaluate(() => window.noiseLab!.set('cloud.basis', 'simplex'));
  await expect(controller(page, 'Cloud', 'Noise source')).toBeHidden();
  expect(await page.evaluate(() => window.noiseLab!.app.cloud.baked)).toBe(false);
  await page.evaluate(() => window.noiseLab!.set('cloud.basis', 'perlin'));
  await expect(controller(page, 'Cloud', 'Noise source')).toBeVisible();
  expect(await page.evaluate(() => window.noiseLab!.app.cloud.baked)).toBe(true);
  // The layer brings its radii and its climate bands, just after Shape.
  await page.evaluate(() => window.noiseLab!.set('cloud.shape', 'layer'));
  expect((await shown(page, 'Cloud')).slice(0, 6)).toEqual([
    'Show cloud',
    'Shape',
    'Layer base (radii)',
    'Layer top (radii)',
    'Climate bands',
    'Quality',
  ]);
  // An object turned off keeps only its switch; the noise view shows its source's noise controls.
  await page.evaluate(() => window.noiseLab!.set('cloud.enabled', false));
  expect(await shown(page, 'Cloud')).toEqual(['Show cloud']);
  await page.evaluate(() =>
    ['view.mode=noise', 'explorer.source=cloud'].forEach((kv) =>
      window.noiseLab!.set(kv.split('=')[0]!, kv.split('=')[1]!),
    ),
  );
  expect(await shown(page, 'Cloud')).toEqual(noise());
  expect(await shown(page, 'Planet')).toEqual([]);
  await expect(folder(page, 'Light')).toBeHidden();
  expect(await shown(page, 'Noise view')).toEqual([
    'Step',
    'Noise of',
    'Layer',
    'Surface',
    'Centre x',
    'Centre y',
    'Slice z',
    'Width (units)',
    'Lattice lines',
    'Colours',
  ]);
  // Storing the slice needs its source's period; storing it brings the texels' count.
  await page.evaluate(() =>
    ['cloud.period=4', 'explorer.storage=baked'].forEach((kv) =>
      window.noiseLab!.set(kv.split('=')[0]!, kv.split('=')[1]!),
    ),
  );
  expect((await shown(page, 'Noise view')).slice(-2)).toEqual(['Storage', 'Texels a cell']);
  // A sphere's surface has no depth, no lattice lines and nothing stored.
  await page.evaluate(() => window.noiseLab!.set('explorer.surface', 'sphere'));
  expect(await shown(page, 'Noise view')).toEqual([
    'Step',
    'Noise of',
    'Layer',
    'Surface',
    'Centre x',
    'Centre y',
    'Width (units)',
    'Colours',
  ]);
  await page.evaluate(() => window.noiseLab!.set('explorer.surface', 'plane'));

  // A step's text describes the noise view: back in the scene, the step and its text go.
  await controller(page, 'Noise view', 'Step').locator('select').selectOption('Perlin noise');
  await expect(page.locator('#explorer-info .step')).toContainText('Perlin noise.');
  await page.evaluate(() => window.noiseLab!.set('view.mode', 'scene'));
  await expect(controller(page, 'Noise view', 'Step').locator('select')).toHaveValue('');
  expect(
    await page.evaluate(() => [
      document.querySelector<HTMLElement>('#explorer-info .step')!.textContent,
      document.body.dataset.step ?? null,
    ]),
  ).toEqual(['', null]);

  // lil-gui's save/load round-trips, which needs unique names.
  const [kept, restored] = await page.evaluate(() => {
    const gui = window.noiseLab!.gui;
    const kept = window.noiseLab!.params.planet.octaves as number;
    const saved = gui.save();
    window.noiseLab!.set('planet.octaves', kept === 2 ? 3 : 2);
    gui.load(saved);
    return [kept, window.noiseLab!.params.planet.octaves];
  });
  expect(restored).toBe(kept);
});

async function setThroughGui(page: Page, folderTitle: string, name: string, value: string): Promise<void> {
  const before = await frameCount(page);
  const c = controller(page, folderTitle, name);
  if ((await c.locator('select').count()) > 0) {
    await c.locator('select').selectOption(value);
  } else {
    await c.locator('input').fill(value);
    await c.locator('input').press('Enter');
  }
  await nextFrame(page, before);
}

/** Set each control in turn through the GUI; each must change the frozen picture. */
async function expectEachChangeShows(
  page: Page,
  folderTitle: string,
  changes: readonly (readonly [string, string])[],
): Promise<void> {
  let previous = await shoot(page);
  for (const [name, value] of changes) {
    await setThroughGui(page, folderTitle, name, value);
    const now = await shoot(page);
    expect(diffFraction(previous, now), `${folderTitle} ${name}`).toBeGreaterThan(0.01);
    previous = now;
  }
}

for (const [folderTitle, isolate] of [
  ['Planet', 'cloud.enabled=false'],
  ['Cloud', 'planet.enabled=false'],
] as const) {
  test(`${folderTitle}: Octaves, Persistence and Frequency each change the frozen picture`, async ({ page }) => {
    await openApp(page, `?t=1&${isolate}`, { panel: true });
    const changes: [string, string][] = [
      ['Octaves', '2'],
      ['Persistence', '0.85'],
      ['Frequency', '3.1'],
    ];
    const programs = await page.evaluate(() => window.noiseLab!.app.renderer.info.programs!.length);
    await expectEachChangeShows(page, folderTitle, changes);
    // Every change was a uniform: no program was compiled for it.
    expect(await page.evaluate(() => window.noiseLab!.app.renderer.info.programs!.length)).toBe(programs);
    const key = folderTitle.toLowerCase() as 'planet' | 'cloud';
    const p = await page.evaluate((k) => window.noiseLab!.params[k], key);
    expect([p.octaves, p.persistence, p.frequency]).toEqual([2, 0.85, 3.1]);
  });
}

test('noiseLab.set validates, and the panel follows it', async ({ page }) => {
  await openApp(page, '?t=1', { panel: true });
  expect(await page.evaluate(() => window.noiseLab!.set('cloud.octaves', 3))).toBe(true);
  await expect(controller(page, 'Cloud', 'Octaves').locator('input')).toHaveValue('3');
  expect(await page.evaluate(() => window.noiseLab!.set('cloud.octaves', 'lots'))).toBe(false);
  expect(await page.evaluate(() => window.noiseLab!.set('cloud.octaves', 400))).toBe(true);
  await expect(controller(page, 'Cloud', 'Octaves').locator('input')).toHaveValue('10');

  await controller(page, 'View', 'Reset').locator('button').click();
  await expect(controller(page, 'Cloud', 'Octaves').locator('input')).toHaveValue('5');
});

test('wireframe and detail reach the planet', async ({ page }) => {
  await openApp(page, '?t=1&cloud.enabled=false&planet.detail=8', { panel: true });
  const solid = await shoot(page);
  await controller(page, 'View', 'Wireframe').locator('input').check();
  await page.waitForTimeout(100);
  const wire = await shoot(page);
  expect(diffFraction(solid, wire)).toBeGreaterThan(0.05);
  const triangles = () => page.evaluate(() => window.noiseLab!.app.planet.mesh.geometry.index!.count / 3);
  expect(await triangles()).toBe(20 * 9 * 9);
  await page.evaluate(() => window.noiseLab!.set('planet.detail', 16));
  expect(await triangles()).toBe(20 * 17 * 17);
});
