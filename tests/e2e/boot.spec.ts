import { expect, test, type Page } from '@playwright/test';
import { hideOverlays, meanLuma, openApp, shoot, watch } from './helpers';
import { PRESETS } from '../../src/panel/presets';

test("boots with no console error, on WebGL2, with every request on the page's origin", async ({ page }) => {
  const w = watch(page);
  await openApp(page, '?t=1');
  expect(await page.evaluate(() => window.noiseLab!.app.renderer.getContext() instanceof WebGL2RenderingContext)).toBe(
    true,
  );
  const favicon = await page.evaluate(async () => {
    const href = document.querySelector<HTMLLinkElement>('link[rel="icon"]')!.href;
    const r = await fetch(href);
    return { ok: r.ok, type: r.headers.get('content-type') ?? '' };
  });
  expect(favicon.ok).toBe(true);
  expect(favicon.type).toContain('svg');
  expect(meanLuma(await shoot(page))).toBeGreaterThan(10);
  expect(w.errors).toEqual([]);
  expect(w.foreignRequests).toEqual([]);
});

/** The canvas alone, its overlays hidden; the frame at the frozen time is already drawn. */
async function canvasShot(page: Page): Promise<Buffer> {
  await hideOverlays(page);
  try {
    return await page.locator('#scene').screenshot();
  } finally {
    await hideOverlays(page, false);
  }
}

// The baselines. After a deliberate visual change: `npx playwright test boot --update-snapshots`,
// then look at each picture in tests/e2e/__screenshots__ before committing it.
const BASELINES: readonly (readonly [string, string])[] = [
  ['default-t2.png', '?t=2&cloud.quality=high'],
  ...['terrain', 'cosine', 'gas giant', 'lunar'].map(
    (p) =>
      [
        `palette-${p.replace(' ', '-')}.png`,
        `?t=2&cloud.enabled=false&planet.palette=${encodeURIComponent(p)}`,
      ] as const,
  ),
  ...PRESETS.map(
    (p) =>
      [
        `preset-${p.name.toLowerCase().replace(' ', '-')}.png`,
        `?t=2&cloud.quality=high&preset=${encodeURIComponent(p.name)}`,
      ] as const,
  ),
];

test('frozen frames match their baselines: the default at High, each palette and each preset', async ({ page }) => {
  for (const [name, query] of BASELINES) {
    await openApp(page, query);
    expect(await canvasShot(page), query).toMatchSnapshot(name);
  }
});

test('the baseline comparison fails on changes a user would notice', async ({ page }) => {
  const noticed: readonly (readonly [string, string, string])[] = [
    ['Low instead of High', 'default-t2.png', '?t=2&cloud.quality=low'],
    ['Medium instead of High', 'default-t2.png', '?t=2&cloud.quality=medium'],
    ['one planet octave less', 'default-t2.png', '?t=2&cloud.quality=high&planet.octaves=5'],
    ['one cloud octave less', 'default-t2.png', '?t=2&cloud.quality=high&cloud.octaves=4'],
    ['another palette', 'palette-cosine.png', '?t=2&cloud.enabled=false&planet.palette=lunar'],
    [
      'one octave less, cosine palette',
      'palette-cosine.png',
      '?t=2&cloud.enabled=false&planet.palette=cosine&planet.octaves=5',
    ],
  ];
  for (const [change, baseline, query] of noticed) {
    await openApp(page, query);
    expect(await canvasShot(page), change).not.toMatchSnapshot(baseline);
  }
});

test('bad URL parameters warn, and the page still renders', async ({ page }) => {
  const w = watch(page);
  const warnings: string[] = [];
  page.on('console', (m) => m.type() === 'warning' && warnings.push(m.text()));
  const huge = '9'.repeat(5000);
  await openApp(
    page,
    `?t=1&planet.octaves=NaN&planet.persistence=7&cloud.frequency=${huge}&cloud.density=-1e999&planet.palette=<script>&nope=1&view.wireframe=maybe`,
  );
  const p = await page.evaluate(() => window.noiseLab!.params);
  expect(p.planet.octaves).toBe(6); // ignored
  expect(p.planet.persistence).toBe(1); // clamped
  expect(p.planet.palette).toBe('terrain');
  expect(warnings.filter((t) => t.includes('[noise-lab]')).length).toBe(7);
  expect(meanLuma(await shoot(page))).toBeGreaterThan(10);
  expect(w.errors).toEqual([]);
});
