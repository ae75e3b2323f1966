// The report card on the GPU: the panel's Report view following the basis and the
// user's code, and noiseLab.report's JSON. The measures' math is checked on the twins in
// tests/unit/report.test.ts; here, that the GPU's samples reach it and the table follows.
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { TEMPLATES } from '../../src/custom/templates';
import { openApp, watch } from './helpers';
import { axesShare, largestChange } from '../shared/pictures';

test.use({ viewport: { width: 1280, height: 720 } });

const IMPROVED = readFileSync(new URL('./fixtures/improved-noise.glsl', import.meta.url), 'utf8');
/** The fixture with the 3t² − 2t³ fade, and with every gradient (±1, ±1, 0). */
const SMOOTHSTEP = IMPROVED.replace(
  'return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);',
  'return t * t * (3.0 - 2.0 * t);',
);
const FLAT = IMPROVED.replace(
  /float grad\(int hash, float x, float y, float z\) \{[\s\S]*?\n\}/,
  'float grad(int hash, float x, float y, float z) {\n  return ((hash & 1) == 0 ? x: -x) + ((hash & 2) == 0 ? y : -y);\n}',
);
const WHITE = TEMPLATES.find((t) => t.name === 'White noise')!.code;

const report = (page: Page) => page.locator('#analysis .report');
const verdicts = async (page: Page): Promise<Record<string, string>> =>
  JSON.parse((await report(page).getAttribute('data-verdicts')) ?? '{}') as Record<string, string>;

/** A row's picture as a PNG data URI. */
const pictureOf = (page: Page, measure: string): Promise<string> =>
  report(page)
    .locator(`tr[data-measure="${measure}"] + tr canvas.picture`)
    .evaluate((c) => (c as HTMLCanvasElement).toDataURL('image/png'));

/** Wait for the table to show the noise described by `noise` (the report's own words). */
async function shows(page: Page, noise: RegExp): Promise<Record<string, string>> {
  await expect(report(page)).toHaveAttribute('data-shown', noise, { timeout: 30_000 });
  await expect(report(page)).toHaveAttribute('data-state', 'shown');
  return verdicts(page);
}

test("the Report view measures the planet's noise, follows its basis, and copies the table as Markdown", async ({
  page,
}) => {
  expect(SMOOTHSTEP).not.toBe(IMPROVED);
  const w = watch(page);
  const asked: string[] = [];
  page.on('request', (r) => asked.push(new URL(r.url()).pathname));
  const reportChunk = (): boolean => asked.some((p) => /\/assets\/report-[\w-]+\.js$/.test(p));
  await openApp(page, '?t=1&cloud.enabled=false&planet.detail=16');
  // The report's code is its own chunk: the panel's is fetched after the first frame, the report's only when asked for.
  await expect(page.locator('#analysis .view-report')).toBeVisible();
  expect(reportChunk()).toBe(false);
  await page.locator('#analysis .view-report').click();
  await expect.poll(reportChunk).toBe(true);
  const perlin = await shows(page, /perlin; fbm, 6 octaves/);
  expect(perlin).toMatchObject({
    Continuity: 'C2',
    Isotropy: 'isotropic',
    Band: 'band-limited',
    Lattice: 'zero at the lattice',
    Range: 'inside',
    Tiling: '—',
  });
  await expect(page.locator('#analysis canvas.spectrum')).toBeHidden();
  await expect(report(page).locator('tbody tr[data-measure]')).toHaveCount(8);
  // Each row's step opens that step of the lecture.
  await expect(report(page).locator('tr[data-measure="Continuity"] a')).toHaveAttribute(
    'href',
    /\?step=Value%20noise%2C%20quintic$/,
  );
  // A picture under each row that has one (no Period: no Tiling's; Cost has none), each drawn.
  const drawn = await report(page)
    .locator('canvas.picture')
    .evaluateAll((cs) =>
      cs.map((c) => {
        const d = (c as HTMLCanvasElement)
          .getContext('2d')!
          .getImageData(0, 0, (c as HTMLCanvasElement).width, (c as HTMLCanvasElement).height).data;
        let lit = 0;
        for (let i = 3; i < d.length; i += 4) lit += d[i]! > 0 ? 1 : 0;
        return [c.closest('tr')!.previousElementSibling!.getAttribute('data-measure'), lit / (d.length / 4)] as const;
      }),
    );
  expect(drawn.map(([m]) => m)).toEqual(['Range', 'Continuity', 'Isotropy', 'Band', 'Lattice', 'Precision']);
  for (const [m, lit] of drawn) expect(lit, `${m}'s picture drawn`).toBeGreaterThan(0.02);
  const perlinContinuity = await pictureOf(page, 'Continuity');

  await page.evaluate(
    () => (window.noiseLab!.set('planet.basis', 'value'), window.noiseLab!.set('planet.interpolation', 'linear')),
  );
  const linear = await shows(page, /value \(linear\)/);
  expect(linear).toMatchObject({ Continuity: 'C0', Lattice: 'peaks at the lattice' });
  // The pictures are the noise's own, not Improved Noise's beside it: Continuity's changes with
  // the basis, and the Lattice's two histograms differ (bar by bar, right of their labels).
  expect(await pictureOf(page, 'Continuity')).not.toBe(perlinContinuity);
  const halves = await report(page)
    .locator('tr[data-measure="Lattice"] + tr canvas.picture')
    .evaluate((c) => {
      const canvas = c as HTMLCanvasElement;
      const d = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
      const lit = (x: number, y0: number, y1: number): number => {
        let n = 0;
        for (let y = y0; y < y1; y++) n += d[4 * (y * canvas.width + x) + 3]! > 0 ? 1 : 0;
        return n;
      };
      const columns = Array.from(
        { length: Math.floor(canvas.width * 0.4) },
        (_, i) => Math.floor(canvas.width * 0.58) + i,
      );
      return [
        columns.map((x) => lit(x, 0, canvas.height / 2)),
        columns.map((x) => lit(x, canvas.height / 2, canvas.height)),
      ];
    });
  expect(halves[0]).not.toEqual(halves[1]);
  await page.evaluate(() => window.noiseLab!.set('planet.interpolation', 'cosine'));
  expect((await shows(page, /value \(cosine\)/)).Continuity).toBe('C1');
  await expect(report(page).locator('tr[data-measure="Continuity"]')).toHaveClass('misses');

  await report(page).locator('.copy-report').click();
  const md = (await report(page).getAttribute('data-markdown')) ?? '';
  expect(md).toContain("Report card: the planet's noise, value (cosine); fbm, 6 octaves");
  expect(md).toMatch(/\| Continuity \| .* \| ✗ C1 \| C2 \|/);
  expect(md.split('\n').filter((l) => l.startsWith('| '))).toHaveLength(10);
  // The pictures go with it, as data-URI PNGs in their rows' last column.
  const art = md
    .split('\n')
    .filter((l) => l.startsWith('| '))
    .slice(2)
    .map((l) => /\| !\[(\w+)\]\(data:image\/png;base64,[A-Za-z0-9+/=]{400,}\) \|$/.exec(l)?.[1] ?? null);
  expect(art).toEqual(['Range', 'Continuity', 'Isotropy', 'Band', 'Lattice', null, 'Precision', null]);
  // Each row carries its own picture, as the view draws it.
  const uris = [...md.matchAll(/!\[(\w+)\]\((data:image\/png;base64,[A-Za-z0-9+/=]+)\)/g)].map(
    (m) => [m[1]!, m[2]!] as const,
  );
  expect(new Set(uris.map(([, u]) => u)).size).toBe(6);
  for (const [m, uri] of uris) expect(uri, m).toBe(await pictureOf(page, m));

  // Collapsed, it waits; opened again, it measures what changed meanwhile. The change comes in the
  // same task as the collapse, before the details' toggle event (a task later) hides the view.
  const toggled = await page.evaluate(() => {
    const details = document.querySelector('#analysis summary')!.parentElement as HTMLDetailsElement;
    let fired = false;
    details.addEventListener('toggle', () => (fired = true), { once: true });
    details.open = false;
    window.noiseLab!.set('planet.interpolation', 'quintic');
    return fired;
  });
  expect(toggled, 'the change came before the toggle event').toBe(false);
  await page.waitForTimeout(1000);
  await expect(report(page)).toHaveAttribute('data-state', 'shown');
  await expect(report(page)).toHaveAttribute('data-shown', /value \(cosine\)/);
  await page.locator('#analysis summary').click();
  expect((await shows(page, /value \(quintic\)/)).Continuity).toBe('C2');

  // Back to the spectrum: the table stops, the spectrum shows.
  await page.locator('#analysis .view-spectrum').click();
  await expect(page.locator('#analysis canvas.spectrum')).toBeVisible();
  await expect(report(page)).toBeHidden();
  expect(w.errors).toEqual([]);
});

test("the table follows the user's code: the 3t² − 2t³ fade is C1 and gradients (±1, ±1, 0) lean on the axes; the console API returns the JSON", async ({
  page,
}) => {
  await openApp(page, '?t=1&cloud.enabled=false&planet.detail=16&planet.basis=custom');
  const submit = (code: string) => page.evaluate((c) => window.noiseLab!.app.custom.submit('planet', c), code);
  expect(await submit(IMPROVED)).toBe(true);
  await page.locator('#analysis .view-report').click();
  const own = await shows(page, /^\{"source":"planet","noise":"custom/);
  expect(own).toMatchObject({ Continuity: 'C2', Isotropy: 'isotropic', Lattice: 'zero at the lattice' });

  expect(await submit(SMOOTHSTEP)).toBe(true);
  await expect.poll(async () => (await verdicts(page)).Continuity, { timeout: 30_000 }).toBe('C1');
  expect(await submit(FLAT)).toBe(true);
  await expect
    .poll(async () => (await verdicts(page)).Isotropy, { timeout: 30_000 })
    .toMatch(/^axis-aligned: z lacks power/);
  expect((await verdicts(page)).Continuity).toBe('C2');

  // The JSON: white noise fails the band and is not even continuous.
  expect(await submit(WHITE)).toBe(true);
  const r = await page.evaluate(async () => {
    const a = await window.noiseLab!.report('planet');
    return { band: a.band, order: a.continuity.verdict, reference: a.reference.band.verdict, rows: a.rows.length };
  });
  expect(r.order).toBe('C-1');
  expect(r.band.verdict).toBe('broadband');
  expect(r.band.high).toBeGreaterThan(0.7);
  expect(r.reference).toBe('band-limited');
  expect(r.rows).toBe(8);
  await expect(page.evaluate(() => window.noiseLab!.report('sky' as 'planet'))).rejects.toThrow(/'planet' or 'cloud'/);
});

test("each picture shows its measure, from the GPU's samples: linear value noise's f′ steps at the wall it marks, Improved Noise's has no step; the spectrum's power on the axes is the row's figure", async ({
  page,
}) => {
  await openApp(page, '?t=1&cloud.enabled=false&planet.detail=16&planet.octaves=1');
  // The plots come back from the page; what they show is counted here, apart from the drawing code.
  const pictured = async (basis: string, interpolation: string) => {
    const r = await page.evaluate(
      async ([b, i]) => {
        window.noiseLab!.set('planet.basis', b!);
        window.noiseLab!.set('planet.interpolation', i!);
        const report = await window.noiseLab!.report('planet');
        return {
          continuity: report.continuity.plot,
          isotropy: report.isotropy.plot,
          figure: report.isotropy.axes,
          row: report.rows.find((x) => x.measure === 'Isotropy')!.figure,
        };
      },
      [basis, interpolation],
    );
    const p = r.continuity;
    return {
      largest: largestChange(p.x1, p.f1),
      step1: p.step1,
      step2: p.step2,
      axes: axesShare(r.isotropy),
      figure: r.figure,
      row: r.row,
    };
  };
  const linear = await pictured('value', 'linear');
  expect(linear.step1).toBe(0);
  expect(linear.largest).toBe(0);
  const perlin = await pictured('perlin', 'quintic');
  expect([perlin.step1, perlin.step2]).toEqual([null, null]);
  for (const x of [linear, perlin]) {
    expect(x.axes).toBeCloseTo(x.figure, 3);
    expect(x.row).toContain(`axes ${(100 * x.axes).toFixed(1)}%`);
  }
});

test('a Period: the report finds the noise tiles, on the GPU to float32', async ({ page }) => {
  await openApp(page, '?t=1&cloud.enabled=false&planet.detail=16&planet.period=8');
  const t = await page.evaluate(async () => (await window.noiseLab!.report('planet')).tiling);
  expect(t).not.toBeNull();
  expect(t!.verdict).toBe('tiles');
  expect(t!.largest).toBeLessThan(1e-4);
  // Planet frequency 1.4 by default: the period in units is 8 / 1.4.
  expect(t!.period).toBeCloseTo(8 / 1.4, 5);
  // The cloud's lattice always wraps (its bake), but without its own Period its fractal does not tile.
  const cloud = await page.evaluate(async () => {
    const r = await window.noiseLab!.report('cloud');
    return { noise: r.noise, tiling: r.tiling, source: r.source };
  });
  expect(cloud).toEqual({
    noise: expect.not.stringMatching(/period/) as unknown as string,
    tiling: null,
    source: 'cloud',
  });
});

test('in the scene as it opens, moving, a report takes under 0.5 s, the page runs meanwhile, and reports back to back let a frame through each', async ({
  page,
}) => {
  // Low: the level Auto settles on here, held, so that no change of level (a shader compiled on
  // the page, 150 ms) falls among the measures.
  await openApp(page, '?cloud.quality=low');
  // The first loads the worker and compiles Improved Noise's timing program.
  await page.evaluate(() => window.noiseLab!.report('planet'));
  const r = await page.evaluate(async () => {
    const frame = (): number => Number(document.querySelector<HTMLCanvasElement>('#scene')!.dataset.frame);
    // The longest the page's event loop waits, from a timer ticking meanwhile; and, reports back
    // to back, the frames drawn and the longest wait between two.
    let last = performance.now(),
      longest = 0,
      on = true,
      seen = frame(),
      seenAt = last,
      frameGap = 0,
      counting = false;
    const tick = (): void => {
      const now = performance.now();
      longest = Math.max(longest, now - last);
      last = now;
      if (frame() !== seen) {
        if (counting) frameGap = Math.max(frameGap, now - seenAt);
        seen = frame();
        seenAt = now;
      }
      if (on) setTimeout(tick, 0);
    };
    setTimeout(tick, 0);
    const apart: number[] = [],
      pieces: number[] = [];
    for (let i = 0; i < 5; i++) {
      await new Promise((done) => setTimeout(done, 400));
      const report = await window.noiseLab!.report('planet');
      apart.push(report.ms);
      pieces.push(report.phases.longest);
    }
    const f0 = frame();
    counting = true;
    seenAt = performance.now();
    for (let i = 0; i < 6; i++) pieces.push((await window.noiseLab!.report('planet')).phases.longest);
    on = false;
    return { apart, pieces, longest, frames: frame() - f0, frameGap };
  });
  // 0.5 s: the figure, for this machine (about 0.2 s here: the frame in flight, then the
  // sampling and timing, then the worker). Sampled while frames went on, each wait on the GPU
  // took a frame of the cloud, and a report 1.5 s.
  expect([...r.apart].sort((a, b) => a - b)[2]).toBeLessThan(500);
  // Pieces of about 20 ms (30 at most here), the page running between them. All at once the GPU's
  // part held the page 150 ms; sampling while frames went on, each wait on the GPU 300.
  expect(Math.max(...r.pieces)).toBeLessThan(60);
  // The page itself: a garbage collection may take 150 ms here, a report held whole 300–400. The
  // limit sits between, with room for this machine's spread (a run that changed nothing read 256).
  expect(r.longest).toBeLessThan(290);
  // Back to back, a frame before each report but the first of a run (6 here for 6), and no wait
  // between two frames past 0.5 s (335–384 ms here; without the turn before each, up to 740).
  expect(r.frames).toBeGreaterThanOrEqual(5);
  expect(r.frameGap).toBeLessThan(500);
});

test('the cost: Improved Noise typed in as code about 1 × the built-in, Worley several times it, Gabor tens of times', async ({
  page,
}) => {
  await openApp(page, '?t=1&cloud.enabled=false&planet.detail=16');
  const cost = (basis: string): Promise<{ ratio: number; ns: number; reference: number; row: string }> =>
    page.evaluate(async (b) => {
      window.noiseLab!.set('planet.basis', b);
      const r = await window.noiseLab!.report('planet');
      return {
        ratio: r.cost.ratio,
        ns: r.cost.nsPerSample,
        reference: r.cost.reference,
        row: r.rows.find((x) => x.measure === 'Cost')!.verdict,
      };
    }, basis);
  // The built-in is Improved Noise: timed once, 1 × by definition.
  const perlin = await cost('perlin');
  expect(perlin.ns).toBeGreaterThan(0);
  expect(perlin.reference).toBe(perlin.ns);
  expect(perlin.row).toBe('1.00 × Improved Noise');
  // The same noise as the user's code, against the built-in beside it: each run's fastest of four
  // rounds, each first in every other, comes out within a tenth here (1.03–1.10).
  expect(await page.evaluate((c) => window.noiseLab!.app.custom.submit('planet', c), IMPROVED)).toBe(true);
  const own = await cost('custom');
  expect(own.ratio).toBeGreaterThan(0.8);
  expect(own.ratio).toBeLessThan(1.25);
  // As the bench's table orders them: Worley (27 cells) several times Perlin, Gabor (27 cells of
  // kernels) tens of times (about 5 × and 50–70 × under this fractal here).
  expect((await cost('worley')).ratio).toBeGreaterThan(2.5);
  const gabor = await cost('gabor');
  expect(gabor.ratio).toBeGreaterThan(8);
  expect(gabor.row).toMatch(/^\d+\.\d\d × Improved Noise$/);
});

test("the pictures read as pictures: Continuity's step tick sits at its step, Range's red only beyond the documented range, Isotropy's axes cross at its centre", async ({
  page,
}) => {
  await openApp(page, '?t=1&cloud.enabled=false&planet.detail=16&planet.octaves=1');
  await page.locator('#analysis .view-report').click();
  /** A row's picture, read: its size in CSS px, and the CSS positions of the pixels near a colour. */
  const read = (measure: string, colour: readonly [number, number, number]) =>
    report(page)
      .locator(`tr[data-measure="${measure}"] + tr canvas.picture`)
      .evaluate((c, rgb) => {
        const canvas = c as HTMLCanvasElement;
        const scale = canvas.width / canvas.clientWidth;
        const d = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
        const at: [number, number][] = [];
        for (let i = 0; i < d.length; i += 4) {
          // Opaque enough to be the colour drawn, not a blend at an edge.
          if (d[i + 3]! < 200) continue;
          if (Math.abs(d[i]! - rgb[0]) + Math.abs(d[i + 1]! - rgb[1]) + Math.abs(d[i + 2]! - rgb[2]) > 60) continue;
          const k = i / 4;
          at.push([((k % canvas.width) + 0.5) / scale, (Math.floor(k / canvas.width) + 0.5) / scale]);
        }
        return { width: canvas.width / scale, height: canvas.height / scale, at };
      }, colour);
  const RED = [0xff, 0x7a, 0x7a] as const,
    AMBER = [0xff, 0xcc, 0x66] as const;
  const plots = () =>
    page.evaluate(async () => {
      const r = await window.noiseLab!.report('planet');
      return {
        continuity: r.continuity.plot,
        documented: r.range.documented,
        range: r.range.plot,
        n: r.isotropy.plot.n,
      };
    });

  // Linear value noise: f′ steps at the wall; the tick is drawn there, on f′'s half, 3 px wide.
  await page.evaluate(
    () => (window.noiseLab!.set('planet.basis', 'value'), window.noiseLab!.set('planet.interpolation', 'linear')),
  );
  await shows(page, /value \(linear\)/);
  const linear = await plots();
  const continuity = await read('Continuity', RED);
  const p = linear.continuity;
  expect(p.step1).not.toBeNull();
  const stepX = 2 + ((p.step1! - p.x1[0]!) / (p.x1.at(-1)! - p.x1[0]!)) * (continuity.width - 4);
  // f′ in the top half (f″'s own tick, below, marks its step).
  const tick = continuity.at.filter(([, y]) => y < continuity.height / 2);
  expect(tick.length).toBeGreaterThan(20);
  for (const [x] of tick) expect(Math.abs(x - stepX)).toBeLessThanOrEqual(3);

  // Isotropy: the axes (amber) through frequency 0 cross at the square's centre.
  const iso = await read('Isotropy', AMBER);
  const side = iso.height;
  const inSquare = iso.at.filter(([x, y]) => x < side && y < side);
  const busiest = (axis: 0 | 1): number => {
    const count = new Map<number, number>();
    for (const q of inSquare) count.set(Math.floor(q[axis]), (count.get(Math.floor(q[axis])) ?? 0) + 1);
    return [...count.entries()].sort((a, b) => b[1] - a[1])[0]![0] + 0.5;
  };
  const c = ((linear.n / 2 - 0.5) / linear.n) * side;
  expect(Math.abs(busiest(0) - c)).toBeLessThanOrEqual(1);
  expect(Math.abs(busiest(1) - c)).toBeLessThanOrEqual(1);
  expect(Math.abs(c - side / 2)).toBeLessThanOrEqual(side / linear.n);

  // Perlin: no step, so no tick.
  await page.evaluate(() => window.noiseLab!.set('planet.basis', 'perlin'));
  await shows(page, /perlin; fbm, 1 octave/);
  expect((await read('Continuity', RED)).at).toEqual([]);

  // A noise past its documented range: red bars beyond the range's lines, and none between them.
  await page.evaluate(() => {
    window.noiseLab!.set('planet.basis', 'custom');
    window.noiseLab!.set('planet.code', 'float userNoise(vec3 p) { return 1.6 * sin(3.1 * p.x + 1.7 * p.y); }');
  });
  await shows(page, /custom/);
  const past = await plots();
  const bars = await read('Range', RED);
  const [lo, hi] = past.documented;
  const toX = (v: number): number => 2 + ((v - past.range.lo) / (past.range.hi - past.range.lo)) * (bars.width - 4);
  const below = bars.at.filter(([, y]) => y < bars.height - 12);
  expect(below.length).toBeGreaterThan(10);
  for (const [x] of below) expect(x < toX(lo) + 1 || x > toX(hi) - 1, `red at x ${x.toFixed(1)}`).toBe(true);
});

test('the Precision row: float32 breaks Improved Noise where its spacing, 2⁻²³|p|, reaches 10⁻³ (within 4×), a fractal earlier; wrapped by a period it holds to 10⁶; the picture plots it', async ({
  page,
}) => {
  test.setTimeout(180_000);
  await openApp(page, '?t=1&cloud.enabled=false&planet.detail=8&planet.octaves=1&planet.frequency=1');
  const precisionOf = () =>
    page.evaluate(async () => {
      const a = await window.noiseLab!.report('planet');
      return { p: a.precision!, row: a.rows.find((x) => x.measure === 'Precision')! };
    });
  const one = await precisionOf();
  console.log(`Perlin, one octave: holds to ${one.p.holds}, ${one.p.at1e4} at 10⁴; ${one.row.figure}`);
  const spacing = 1e-3 * 2 ** 23;
  expect(one.p.predicted).toBeCloseTo(spacing, 3);
  expect(one.p.holds).toBeGreaterThan(spacing / 4);
  expect(one.p.holds).toBeLessThan(spacing * 4);
  expect(one.p.at1e4).toBeGreaterThan(2e-4);
  expect(one.p.wrapped).toBeNull();
  expect(one.row.meets).toBe(true);
  expect(one.row.verdict).toMatch(/^breaks past \d\.\d × 10[³⁴]$/);
  // Six octaves at 1.4 cells a unit break earlier: the top octave sees p × 45.
  await page.evaluate(() => (window.noiseLab!.set('planet.octaves', 6), window.noiseLab!.set('planet.frequency', 1.4)));
  const six = await precisionOf();
  console.log(`Perlin fBm: holds to ${six.p.holds}, predicted ${six.p.predicted}`);
  expect(six.p.holds).toBeLessThan(one.p.holds / 2);
  expect(six.row.meets).toBe(true);
  // A period: the points wrapped by it keep the noise to 10⁶, where the unwrapped ones broke long before.
  await page.evaluate(() => window.noiseLab!.set('planet.period', 8));
  const tiled = await precisionOf();
  console.log(`Perlin fBm, period 8: holds to ${tiled.p.holds}, wrapped to ${tiled.p.holdsWrapped}`);
  expect(tiled.p.holdsWrapped).toBe(1e6);
  expect(Math.max(...tiled.p.wrapped!)).toBeLessThan(1e-4);
  expect(tiled.row.figure).toMatch(/wrapped by the period, under 10⁻³ out to 10⁶/);
  // The view: the row, and its picture drawn.
  await page.locator('#analysis .view-report').click();
  expect((await shows(page, /perlin; fbm, 6 octaves, period 8/)).Precision).toMatch(/^breaks past /);
  const lit = await report(page)
    .locator('tr[data-measure="Precision"] + tr canvas.picture')
    .evaluate((c) => {
      const canvas = c as HTMLCanvasElement;
      const d = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
      let n = 0;
      for (let i = 3; i < d.length; i += 4) n += d[i]! > 0 ? 1 : 0;
      return n / (d.length / 4);
    });
  expect(lit).toBeGreaterThan(0.01);
});
