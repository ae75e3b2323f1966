// The report cards of the built-in bases side by side, from noiseLab.report() in the built app
// (`npm run docs:report`): written into docs/report-card.md between its <!-- report --> and
// <!-- /report --> lines.
import { chromium } from '@playwright/test';
import { preview } from 'vite';
import { executablePath, flags } from './bench/browser.mjs';
import { rewriteReadme } from './bench/readme.mjs';

/** The planet's own noise (its defaults: fBm, 6 octaves, frequency 1.4) over each basis. */
const CASES = [
  ['Improved Noise (perlin)', { 'planet.basis': 'perlin' }],
  ['value, linear', { 'planet.basis': 'value', 'planet.interpolation': 'linear' }],
  ['value, cosine', { 'planet.basis': 'value', 'planet.interpolation': 'cosine' }],
  ['value, cubic', { 'planet.basis': 'value', 'planet.interpolation': 'cubic' }],
  ['value, quintic', { 'planet.basis': 'value', 'planet.interpolation': 'quintic' }],
  ['simplex', { 'planet.basis': 'simplex' }],
  ['worley f1', { 'planet.basis': 'worley' }],
  ['gabor, isotropic', { 'planet.basis': 'gabor', 'planet.gaborDirections': 'isotropic' }],
  [
    'gabor, anisotropic 30°',
    { 'planet.basis': 'gabor', 'planet.gaborDirections': 'anisotropic', 'planet.orientation': 30 },
  ],
  ['Improved Noise, period 8', { 'planet.basis': 'perlin', 'planet.period': 8 }],
];

const f = (v, d = 2) => v.toFixed(d).replace('-', '−');
const pct = (v) => `${(100 * v).toFixed(v < 0.01 ? 2 : 1)}%`;

/** One line of the table: each measure's verdict and the figure it rests on. */
function line(name, r) {
  const c = r.continuity,
    i = r.isotropy,
    b = r.band,
    l = r.lattice,
    g = r.range,
    t = r.tiling;
  const cells = [
    `**${name}**`,
    `${g.inside ? 'inside' : `${pct(g.outside)} outside`}: ${f(g.min)} to ${f(g.max)}, std ${f(g.std)}`,
    `**${c.verdict === 'C-1' ? 'discontinuous' : c.verdict}**: f′ jump ${f(c.jump1, 3)}, f″ jump ${f(c.jump2, 3)} ∝ h^${f(c.order2, 1)}`,
    `${i.verdict}${i.detail ? ` (${i.detail})` : ''}, lean ${f(Math.max(...i.anisotropy))}`,
    `${b.verdict}: ${pct(b.high)} above 2× lattice; slope ${f(b.slope)}`,
    `${l.verdict} (× ${f(l.ratio)})`,
    t ? `${t.verdict}: ${t.largest.toExponential(1)}` : '—',
    // The row's own words: where float32 breaks it, and with a period what the wrap keeps.
    r.precision
      ? `${r.rows.find((x) => x.measure === 'Precision').verdict}${r.precision.holdsWrapped === null ? '' : `; wrapped, ${r.precision.holdsWrapped >= 1e6 ? 'holds to 10⁶' : `breaks past ${r.precision.holdsWrapped.toExponential(1)}`}`}`
      : '—',
    `${r.cost.nsPerSample.toFixed(0)} ns (${f(r.cost.ratio)} ×)`,
  ];
  return `| ${cells.join(' | ')} |`;
}

const server = await preview({ preview: { port: 0, host: '127.0.0.1' } });
const browser = await chromium.launch({ executablePath, args: [...flags, '--disable-background-networking'] });
const lines = [];
try {
  const page = await browser.newPage({ viewport: { width: 320, height: 200 } });
  await page.goto(`${server.resolvedUrls.local[0]}?t=1&cloud.enabled=false&planet.detail=16`);
  await page.waitForFunction(() => window.noiseLab && Number(document.querySelector('#scene')?.dataset.frame) > 0);
  for (const [name, values] of CASES) {
    const r = await page.evaluate(async (v) => {
      window.noiseLab.set('planet.period', 0);
      for (const [k, x] of Object.entries(v)) window.noiseLab.set(k, x);
      // The first report of a basis compiles its shaders; of the three after it, the one whose cost
      // ratio is the median (a single cost moves by about a tenth from report to report here).
      await window.noiseLab.report('planet');
      const three = [];
      for (let k = 0; k < 3; k++) three.push(await window.noiseLab.report('planet'));
      return three.sort((a, b) => a.cost.ratio - b.cost.ratio)[1];
    }, values);
    lines.push(line(name, r));
    console.log(`${name}: ${r.noise}, ${r.ms.toFixed(0)} ms`);
  }
} finally {
  await browser.close();
  await server.close();
}

const table = [
  '| Basis | Range | Continuity | Isotropy | Band | Lattice | Tiling | Precision | Cost (× Improved Noise) |',
  '| --- | --- | --- | --- | --- | --- | --- | --- | --- |',
  ...lines,
].join('\n');
// Between its <!-- report --> and <!-- /report --> lines.
rewriteReadme({ report: table }, 'docs/report-card.md', '');
