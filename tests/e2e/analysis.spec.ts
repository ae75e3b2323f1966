import { expect, test, type Page } from '@playwright/test';
import { linkOfNow } from './helpers';

test.use({ viewport: { width: 800, height: 450 } });

const shown = (page: Page) => page.locator('#analysis');

async function settle(page: Page, persistence: number): Promise<{ slope: number; latency: number }> {
  await page.evaluate((p) => window.noiseLab!.set('planet.persistence', p), persistence);
  await page.waitForFunction(
    (p) => JSON.parse(document.querySelector<HTMLElement>('#analysis')!.dataset.shown ?? '{}').persistence === p,
    persistence,
  );
  return shown(page).evaluate((el) => ({ slope: Number(el.dataset.slope), latency: Number(el.dataset.latencyMs) }));
}

test('the analysis panel plots the spectrum from a worker and follows the sliders', async ({ page }) => {
  await page.goto('?t=1&cloud.enabled=false&planet.detail=16');
  await expect(shown(page)).toHaveAttribute('data-shown', /persistence/);
  expect(page.workers().length).toBeGreaterThanOrEqual(1);
  await expect(shown(page).locator('.slope')).toContainText(/fitted slope −\d\.\d\d · theory −4\.00/);
  await expect(shown(page).locator('.stats')).toContainText(/min −?\d\.\d\d · mean −?\d\.\d\d · max −?\d\.\d\d/);

  const soft = await settle(page, 0.8);
  const rough = await settle(page, 0.35);
  expect(rough.slope).toBeLessThan(soft.slope - 0.5);
  // The theory for persistence 0.35, lacunarity 2: -(2H + 2) with H = log2(1/0.35).
  await expect(shown(page).locator('.slope')).toContainText(`theory −${(2 * Math.log2(1 / 0.35) + 2).toFixed(2)}`);
  expect(Math.max(soft.latency, rough.latency)).toBeLessThanOrEqual(500);

  // Collapsible.
  await shown(page).locator('summary').click();
  await expect(shown(page).locator('canvas.spectrum')).toBeHidden();
});

test("the analysis follows Worley's own controls: the slice it analyses is the planet's noise", async ({ page }) => {
  await page.goto(linkOfNow('?t=1&cloud.enabled=false&planet.detail=16&planet.basis=worley'));
  const requested = () => shown(page).evaluate((el) => JSON.parse(el.dataset.shown ?? '{}') as Record<string, unknown>);
  await expect(shown(page)).toHaveAttribute('data-shown', /worley/);
  const before = await shown(page).locator('.stats').textContent();
  await page.evaluate(
    () => (
      window.noiseLab!.set('planet.worleyReturn', 'f2-f1'),
      window.noiseLab!.set('planet.distance', 'chebyshev'),
      window.noiseLab!.set('planet.jitter', 0.4)
    ),
  );
  await page.waitForFunction(
    () => JSON.parse(document.querySelector<HTMLElement>('#analysis')!.dataset.shown ?? '{}').jitter === 0.4,
  );
  expect(await requested()).toMatchObject({
    basis: 'worley',
    worleyReturn: 'f2-f1',
    distance: 'chebyshev',
    jitter: 0.4,
  });
  // And its histogram changed with it.
  await expect(shown(page).locator('.stats')).not.toHaveText(before!);
});

test('for Gabor noise the panel shows its band: the spectrum peaks at F0 times the frequency', async ({ page }) => {
  for (const f0 of [2, 4]) {
    await page.goto(
      linkOfNow(
        `?t=1&cloud.enabled=false&planet.detail=16&planet.basis=gabor&planet.octaves=1&planet.frequency=2&planet.gaborFrequency=${f0}&planet.bandwidth=1.5&planet.impulses=16`,
      ),
    );
    await expect(shown(page)).toHaveAttribute('data-shown', /gabor/);
    const peak = Number(await shown(page).getAttribute('data-peak'));
    // The slice is 2 units across: rings are half a cycle a unit apart.
    expect(Math.abs(peak - 2 * f0)).toBeLessThanOrEqual(1);
    await expect(shown(page).locator('.slope')).toContainText(`F0 × frequency ${(2 * f0).toFixed(2)}`);
  }
});
