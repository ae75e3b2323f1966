import { bandedCoverage } from '../../src/model/climate';
import { expect, test, type Page } from '@playwright/test';
import { diffFraction, openApp, shoot } from './helpers';

/** The slice point at the centre of canvas pixel (i, j), counted from the top left. */
async function pointsAt(page: Page, pixels: [number, number][]): Promise<number[]> {
  return page.evaluate((px) => {
    const { explorer } = window.noiseLab!.app;
    const c = document.querySelector<HTMLCanvasElement>('#scene')!;
    return px.flatMap(([i, j]) => explorer.pointAt(i + 0.5, j + 0.5, c.clientWidth)!);
  }, pixels);
}

test.describe('the noise view', () => {
  test("draws exactly the source's noise: each pixel's grey is noiseLab.sample at its point", async ({ page }) => {
    for (const query of [
      'explorer.source=planet&planet.basis=worley&planet.fractal=ridged',
      'explorer.source=cloud&cloud.warp=0.4',
    ]) {
      await openApp(page, `?t=2&view.mode=noise&${query}`);
      const shot = await shoot(page);
      const pixels: [number, number][] = [];
      for (let j = 5; j < shot.height; j += 23) for (let i = 3; i < shot.width; i += 19) pixels.push([i, j]);
      const pts = await pointsAt(page, pixels);
      const source = query.includes('cloud') ? 'cloud' : 'planet';
      const values = await page.evaluate(
        async ([s, p]) => Array.from(await window.noiseLab!.sample(s as 'planet', new Float32Array(p))),
        [source, pts] as const,
      );
      let worst = 0;
      pixels.forEach(([i, j], k) => {
        const expected = Math.min(255, Math.max(0, (0.5 + 0.5 * values[k]!) * 255));
        worst = Math.max(worst, Math.abs(shot.data[(j * shot.width + i) * 4]! - expected));
      });
      // 8-bit rounding only.
      expect(worst, query).toBeLessThanOrEqual(1);
      expect(Math.max(...values) - Math.min(...values)).toBeGreaterThan(0.3);
    }
  });

  test("unrolls a sphere: each pixel is the noise at its point on the layer's sphere; no seam where longitude wraps; beyond the poles, nothing", async ({
    page,
  }) => {
    // The Weather deck's middle radius, 1.035: a turn is 2π · 1.035 units, drawn 160 pixels wide.
    const r = 1.035,
      turn = 160;
    const width = (320 * 2 * Math.PI * r) / turn;
    await openApp(
      page,
      `?t=2&preset=Weather&cloud.bands=0&view.mode=noise&explorer.source=cloud&explorer.surface=sphere&explorer.width=${width}`,
    );
    expect(await page.evaluate(() => window.noiseLab!.app.explorer.surfaceRadius)).toBeCloseTo(r, 12);
    const shot = await shoot(page);
    const pixels: [number, number][] = [];
    for (let j = 2; j < shot.height; j += 9) for (let i = 3; i < shot.width; i += 13) pixels.push([i, j]);
    const points = await page.evaluate((px) => {
      const { explorer } = window.noiseLab!.app;
      const c = document.querySelector<HTMLCanvasElement>('#scene')!;
      return px.map(([i, j]) => ({
        p: explorer.pointAt(i + 0.5, j + 0.5, c.clientWidth),
        uv: explorer.viewAt(i + 0.5, j + 0.5, c.clientWidth),
      }));
    }, pixels);
    const on = points.map(({ p }, k) => [p, pixels[k]!] as const).filter(([p]) => p !== null);
    const off = pixels.filter((_, k) => points[k]!.p === null);
    // The view spans both poles and more: some pixels lie beyond them.
    expect(on.length).toBeGreaterThan(100);
    expect(off.length).toBeGreaterThan(20);
    // Longitude across (u / r from +z toward +x) and latitude up (v / r): the noise compared below
    // is read at these points, so a map with the two swapped in both places would pass it.
    for (const {
      p,
      uv: [u, v],
    } of points) {
      expect(p === null).toBe(Math.abs(v / r) > Math.PI / 2);
      if (!p) continue;
      const lon = u / r,
        lat = v / r;
      [r * Math.cos(lat) * Math.sin(lon), r * Math.sin(lat), r * Math.cos(lat) * Math.cos(lon)].forEach((x, k) =>
        expect(p[k]).toBeCloseTo(x, 9),
      );
    }
    const values = await page.evaluate(
      async (p) => Array.from(await window.noiseLab!.sample('cloud', new Float32Array(p))),
      on.flatMap(([p]) => p!),
    );
    let worst = 0;
    on.forEach(([, [i, j]], k) => {
      const expected = Math.min(255, Math.max(0, (0.5 + 0.5 * values[k]!) * 255));
      worst = Math.max(worst, Math.abs(shot.data[(j * shot.width + i) * 4]! - expected));
    });
    expect(worst).toBeLessThanOrEqual(1);
    expect(Math.max(...values) - Math.min(...values)).toBeGreaterThan(0.3);
    // Beyond the poles the background, one dark grey.
    for (const [i, j] of off)
      expect(Array.from(shot.data.subarray((j * shot.width + i) * 4, (j * shot.width + i) * 4 + 3))).toEqual([
        10, 10, 15,
      ]);
    // No seam where longitude wraps (u = πr, where a flat map's edges would meet): the step
    // between the two columns either side of it is like the steps between neighbours anywhere.
    const wrap = await page.evaluate((edge) => {
      const { explorer } = window.noiseLab!.app;
      const c = document.querySelector<HTMLCanvasElement>('#scene')!;
      for (let i = 0; i < c.clientWidth - 1; i++)
        if (
          explorer.viewAt(i + 0.5, 0, c.clientWidth)[0] < edge &&
          explorer.viewAt(i + 1.5, 0, c.clientWidth)[0] >= edge
        )
          return i;
      return -1;
    }, Math.PI * r);
    expect(wrap).toBeGreaterThan(0);
    const step = (i: number) => {
      let sum = 0;
      for (let j = 70; j < 130; j++)
        sum += Math.abs(shot.data[(j * shot.width + i) * 4]! - shot.data[(j * shot.width + i + 1) * 4]!);
      return sum / 60;
    };
    const steps = Array.from({ length: shot.width - 1 }, (_, i) => step(i)).sort((a, b) => a - b);
    expect(step(wrap)).toBeLessThan(2 * steps[steps.length >> 1]!);

    // With Weather's climate bands the view shows the deck's clouds: white where the noise clears
    // the banded coverage at that latitude (the march's threshold), dimmed where it does not.
    await page.evaluate(() => (window.noiseLab!.set('cloud.bands', 1), window.noiseLab!.renderAt(2)));
    const banded = await shoot(page);
    const { mean, spread, coverage } = await page.evaluate(() => {
      const u = window.noiseLab!.app.cloud.uniforms;
      return {
        mean: u.uNoiseMean.value,
        spread: u.uNoiseSpread.value,
        coverage: window.noiseLab!.params.cloud.coverage as number,
      };
    });
    let clouds = 0,
      clear = 0,
      wrong = 0,
      judged = 0;
    on.forEach(([p, [i, j]], k) => {
      const lat = (Math.asin(p![1]! / r) * 180) / Math.PI;
      const above = 0.5 + (0.5 * (values[k]! - mean)) / spread - (1 - bandedCoverage(coverage, 1, lat));
      if (Math.abs(above) < 0.01) return;
      judged++;
      const grey = Math.min(1, Math.max(0, 0.5 + 0.5 * values[k]!));
      const expected = (above > 0 ? grey + 0.75 * (1 - grey) : 0.45 * grey) * 255;
      if (above > 0) clouds++;
      else clear++;
      if (Math.abs(banded.data[(j * banded.width + i) * 4]! - expected) > 2) wrong++;
    });
    expect(clouds).toBeGreaterThan(0.2 * judged);
    expect(clear).toBeGreaterThan(0.2 * judged);
    expect(wrong).toBe(0);
  });

  test('changes when each control of its source changes, and the cloud’s with time', async ({ page }) => {
    await openApp(page, '?t=2&view.mode=noise&planet.period=4');
    const changes: [string, unknown][] = [
      ['planet.octaves', 3],
      ['planet.persistence', 0.8],
      ['planet.frequency', 2.2],
      ['planet.lacunarity', 2.6],
      ['planet.warp', 0.3],
      ['planet.seed', 4],
      ['planet.fractal', 'turbulence'],
      ['planet.period', 3],
      ['planet.basis', 'value'],
      ['planet.interpolation', 'linear'],
      ['planet.basis', 'worley'],
      ['planet.worleyReturn', 'f2'],
      ['planet.distance', 'chebyshev'],
      ['planet.jitter', 0.5],
      ['planet.basis', 'gabor'],
      ['planet.gaborFrequency', 3],
      ['planet.gaborDirections', 'anisotropic'],
      ['planet.orientation', 60],
      ['planet.bandwidth', 3],
      ['planet.impulses', 3],
      ['planet.basis', 'simplex'],
      ['explorer.z', 0.7],
      ['explorer.width', 9],
      ['explorer.x', 1.5],
      ['explorer.colormap', 'viridis'],
      ['explorer.colormap', 'palette'],
      ['explorer.lattice', true],
      ['explorer.layer', 'hash'],
    ];
    let previous = await shoot(page);
    for (const [path, value] of changes) {
      await page.evaluate(([p, v]) => (window.noiseLab!.set(p as string, v), window.noiseLab!.renderAt(2)), [
        path,
        value,
      ] as const);
      const now = await shoot(page);
      expect(diffFraction(previous, now), `${path} = ${String(value)}`).toBeGreaterThan(0.01);
      previous = now;
    }
    // The cloud's noise drifts with time, as in the cloud; the planet's does not.
    await page.evaluate(
      () => (
        window.noiseLab!.set('explorer.layer', 'noise'),
        window.noiseLab!.set('explorer.source', 'cloud'),
        window.noiseLab!.renderAt(2)
      ),
    );
    const cloud = await shoot(page);
    await page.evaluate(() => window.noiseLab!.renderAt(6));
    expect(diffFraction(cloud, await shoot(page))).toBeGreaterThan(0.01);
    await page.evaluate(() => (window.noiseLab!.set('explorer.source', 'planet'), window.noiseLab!.renderAt(2)));
    const planet = await shoot(page);
    await page.evaluate(() => window.noiseLab!.renderAt(6));
    expect(diffFraction(planet, await shoot(page), 0)).toBe(0);
  });

  test('lattice lines fall where p × frequency is whole', async ({ page }) => {
    await openApp(
      page,
      '?t=0&view.mode=noise&explorer.lattice=true&planet.frequency=1&explorer.width=6.4&explorer.x=0.05&explorer.y=0.05',
    );
    const shot = await shoot(page);
    // 320 px over 6.4 units: 50 px a cell.
    const orange = (i: number, j: number): boolean => {
      const o = (j * shot.width + i) * 4;
      return shot.data[o]! > 200 && shot.data[o + 1]! < 160 && shot.data[o + 2]! < 90;
    };
    const column = (i: number): number =>
      Array.from({ length: shot.height }, (_, j) => orange(i, j)).filter(Boolean).length / shot.height;
    const xs = (
      await pointsAt(
        page,
        Array.from({ length: shot.width }, (_, i) => [i, 100] as [number, number]),
      )
    ).filter((_, k) => k % 3 === 0);
    let lines = 0,
      mids = 0;
    for (let i = 1; i < shot.width - 1; i++) {
      // A whole x between this column's centre and the next: a line there, in one or the other.
      if (Math.floor(xs[i]!) !== Math.floor(xs[i + 1]!)) {
        expect(column(i) + column(i + 1), `line after column ${i}`).toBeGreaterThan(0.9);
        lines++;
      }
      // Half a cell from any line: none.
      if (Math.abs(xs[i]! - Math.floor(xs[i]!) - 0.5) < 0.01) {
        expect(column(i), `mid-cell column ${i}`).toBeLessThan(0.1);
        mids++;
      }
    }
    expect(lines).toBeGreaterThanOrEqual(6);
    expect(mids).toBeGreaterThanOrEqual(5);
  });

  test('drag pans, the wheel zooms about the pointer, and the readout gives the value under the cursor', async ({
    page,
  }) => {
    await openApp(page, '?t=0&view.mode=noise');
    const box = (await page.locator('#scene').boundingBox())!;
    await page.mouse.move(box.x + 100, box.y + 100);
    await page.mouse.down();
    await page.mouse.move(box.x + 180, box.y + 60, { steps: 4 });
    await page.mouse.up();
    const e = await page.evaluate(() => ({ ...window.noiseLab!.params.explorer }));
    // 80 px right and 40 up at 4 units over 320 px: the view's centre moves 1 left and 0.5 down.
    expect(e.x).toBeCloseTo(-1, 2);
    expect(e.y).toBeCloseTo(-0.5, 2);
    const before = await pointsAt(page, [[240, 50]]);
    await page.mouse.move(box.x + 240, box.y + 50);
    await page.mouse.wheel(0, -400);
    await expect.poll(() => page.evaluate(() => window.noiseLab!.params.explorer.width as number)).toBeLessThan(3);
    // The point under the pointer stays put.
    const after = await pointsAt(page, [[240, 50]]);
    expect(after[0]).toBeCloseTo(before[0]!, 2);
    expect(after[1]).toBeCloseTo(before[1]!, 2);
    // pointsAt takes pixel corners and adds ½; the mouse is at (200, 120) itself.
    const p = await pointsAt(page, [[199.5, 119.5]]);
    const expected = await page.evaluate(
      async (q) => (await window.noiseLab!.sample('planet', new Float32Array(q)))[0]!,
      p,
    );
    await page.mouse.move(box.x + 200, box.y + 120);
    // The readout follows the pointer on the next frame (earlier moves left theirs).
    await expect
      .poll(() => page.evaluate(() => Number(document.querySelector<HTMLElement>('#scene')!.dataset.readout)))
      .toBeCloseTo(expected, 4);
    await expect(page.locator('#explorer-info .cursor')).toContainText(`${expected.toFixed(4)}`);
    await expect(page.locator('#explorer-info .cursor')).toContainText(`x ${p[0]!.toFixed(3)}, y ${p[1]!.toFixed(3)}`);
  });

  test('stored noise: its memory and largest error, less error with more texels; without a period it says what is needed', async ({
    page,
  }) => {
    await openApp(page, '?t=0&view.mode=noise&explorer.storage=baked');
    await expect(page.locator('#explorer-info .storage')).toContainText('needs a Period');
    const stored = async (texels: number) => {
      await page.evaluate(
        (t) => (
          window.noiseLab!.set('planet.period', 4),
          window.noiseLab!.set('explorer.texels', t),
          window.noiseLab!.renderAt(0)
        ),
        texels,
      );
      return page.evaluate(() => window.noiseLab!.app.explorer.stored);
    };
    const coarse = await stored(4);
    expect(coarse).toEqual({ texels: 16, bytes: 16 * 16 * 4, maxError: expect.any(Number) });
    const fine = await stored(32);
    expect(fine!.texels).toBe(128);
    expect(coarse!.maxError).toBeGreaterThan(0.05);
    expect(fine!.maxError).toBeLessThan(coarse!.maxError / 4);
    await expect(page.locator('#explorer-info .storage')).toContainText('128×128');
    // The README quotes this box, and the error at 4 texels a cell.
    await expect(page.locator('#explorer-info .storage')).toContainText(
      `largest error against computed ${fine!.maxError.toPrecision(2)}`,
    );
    console.log(
      `stored noise, period 4: largest error ${coarse!.maxError.toPrecision(2)} at 4 texels a cell; "${await page.locator('#explorer-info .storage').textContent()}" at 32`,
    );
    // What is drawn is the stored noise: close to the computed, and not the same.
    const baked = await shoot(page);
    await page.evaluate(() => (window.noiseLab!.set('explorer.storage', 'procedural'), window.noiseLab!.renderAt(0)));
    const computed = await shoot(page);
    expect(diffFraction(baked, computed, 0)).toBeGreaterThan(0.01);
    expect(diffFraction(baked, computed, Math.ceil(fine!.maxError * 128) + 1)).toBe(0);
  });

  test('the analysis panel shows the slice on screen', async ({ page }) => {
    await openApp(page, '?t=0&view.mode=noise&explorer.source=cloud&explorer.width=12');
    const panel = page.locator('#analysis');
    await expect(panel.locator('summary')).toContainText('Noise view (cloud)');
    // Closed (a narrow page), it analyses nothing; opened, the slice on screen.
    expect(await panel.evaluate((el) => el.dataset.requested)).toBeUndefined();
    await panel.evaluate((el: HTMLDetailsElement) => void (el.open = true));
    await expect.poll(() => panel.evaluate((el) => el.dataset.shown ?? '')).toContain('"frequency":1.2');
    expect(await panel.evaluate((el) => el.dataset.requestedExtent)).toBe('12');
  });
});

test.describe('the lecture, step by step', () => {
  test('?step= opens a step by its name, any case: it sets the controls and says what changed', async ({ page }) => {
    await openApp(page, '?t=0&step=VALUE%20NOISE,%20CUBIC');
    const p = await page.evaluate(() => ({
      mode: window.noiseLab!.params.view.mode,
      basis: window.noiseLab!.params.planet.basis,
      interpolation: window.noiseLab!.params.planet.interpolation,
      octaves: window.noiseLab!.params.planet.octaves,
    }));
    expect(p).toEqual({ mode: 'noise', basis: 'value', interpolation: 'cubic', octaves: 1 });
    await expect(page.locator('#explorer-info .step')).toContainText(
      'Value noise, cubic. The cubic reads four lattice values',
    );
  });

  test('the Step dropdown walks every step in order, each a different picture', async ({ page }) => {
    await openApp(page, '?t=0', { panel: true });
    const names = await page.locator('.lil-controller', { hasText: 'Step' }).locator('option').allTextContents();
    expect(names.slice(0, 3)).toEqual(['White noise', 'Value noise, linear', 'Value noise, cosine']);
    expect(names).toContain('Gabor');
    let previous = await shoot(page);
    for (const name of names) {
      await page.evaluate(
        (n) => (
          window.noiseLab!.app.store.set('view.mode', 'noise'),
          window
            .noiseLab!.gui.controllersRecursive()
            .find((c) => c.property === 'step')!
            .setValue(n),
          window.noiseLab!.renderAt(0)
        ),
        name,
      );
      const now = await shoot(page);
      // Any change counts: a sixth octave is a level or two of grey at this size.
      expect(diffFraction(previous, now, 0), name).toBeGreaterThan(0.01);
      previous = now;
      await expect(page.locator('#explorer-info .step')).toContainText(name);
    }
  });
});

test('a pinch zooms the noise view about the fingers’ midpoint', async ({ page }) => {
  await openApp(page, '?t=0&view.mode=noise');
  // Off the view's centre, so a zoom about the centre would move the point under the fingers.
  const mid = { x: 80, y: 60 };
  const result = await page.evaluate(({ x, y }) => {
    const { app, params } = window.noiseLab!;
    const c = document.querySelector<HTMLCanvasElement>('#scene')!;
    const r = c.getBoundingClientRect();
    const under = () => app.explorer.viewAt(x, y, r.width);
    const before = under();
    const fire = (type: string, id: number, px: number): void =>
      void c.dispatchEvent(
        new PointerEvent(type, {
          pointerId: id,
          clientX: r.left + px,
          clientY: r.top + y,
          bubbles: true,
          pointerType: 'touch',
        }),
      );
    fire('pointerdown', 1, x - 20);
    fire('pointerdown', 2, x + 20);
    // The fingers spread from 40 px apart to 160: four times closer in. One finger moves per
    // event, so the midpoint wobbles by half a step; which one leads alternates, so it cancels.
    for (let k = 1; k <= 30; k++) {
      const ids = k % 2 ? [1, 2] : [2, 1];
      for (const id of ids) fire('pointermove', id, id === 1 ? x - 20 - 2 * k : x + 20 + 2 * k);
    }
    fire('pointerup', 1, x - 80);
    fire('pointerup', 2, x + 80);
    return {
      width: params.explorer.width as number,
      before,
      after: under(),
      perPixel: (params.explorer.width as number) / r.width,
    };
  }, mid);
  expect(result.width).toBeCloseTo(1, 1);
  // The noise under the midpoint stays there, within a pixel of the zoomed view: the store snaps
  // the centre to 0.001 units (0.3 px measured); one about the view centre moved it 237 and 119 px.
  const off = [0, 1].map((k) => Math.abs(result.after[k]! - result.before[k]!) / result.perPixel);
  console.log(`pinch: the point under the midpoint moved ${off[0]!.toFixed(2)}, ${off[1]!.toFixed(2)} px`);
  expect(off[0]).toBeLessThan(1);
  expect(off[1]).toBeLessThan(1);
});
