// Each basis's cost per sample (src/gpu/sampler.ts time()), all in one page, and its table.
const BASES = ['perlin', 'value', 'simplex', 'worley', 'gabor'];

/**
 * Each basis's GPU cost per sample, in ns: one octave of it through the sampler's shader, timed at
 * 1 and 5 evaluations a point; the slope leaves out the fixed costs. Seven rounds over all the
 * bases in turn, and each run's fastest over them: what else the machine does only ever adds to a
 * run (the report card's cost, src/analysis/report.ts, is taken the same way). The spread is the
 * rounds' own slopes. It waits for the analysis worker's first job, which would share the CPU.
 */
export async function basisCosts(page) {
  await page.waitForFunction(() => document.querySelector('#analysis')?.dataset.shown !== undefined, null, {
    timeout: 120_000,
  });
  return page.evaluate((bases) => {
    const sampler = window.noiseLab.app.sampler;
    const count = 1 << 15,
      lo = 1,
      hi = 5;
    const slope = (a, b) => ((b - a) / ((hi - lo) * count)) * 1e6;
    const seen = Object.fromEntries(bases.map((b) => [b, []]));
    const fastest = Object.fromEntries(bases.map((b) => [b, [Infinity, Infinity]]));
    for (const basis of bases) sampler.time('fbm', { basis, octaves: 1 }, count, hi);
    for (let round = 0; round < 7; round++) {
      for (const basis of bases) {
        const t = [lo, hi].map((repeat) => sampler.time('fbm', { basis, octaves: 1 }, count, repeat));
        fastest[basis] = fastest[basis].map((f, k) => Math.min(f, t[k]));
        seen[basis].push(slope(t[0], t[1]));
      }
    }
    return bases.map((basis) => {
      const rounds = seen[basis].sort((x, y) => x - y);
      return { basis, nsPerSample: slope(...fastest[basis]), spread: [rounds[0], rounds[6]] };
    });
  }, BASES);
}

export function basesTable(results) {
  const perlin = results.bases[0].nsPerSample;
  return [
    '| Basis | Cost a sample | Against Perlin | Spread over 7 rounds |',
    '| --- | ---: | ---: | ---: |',
    ...results.bases.map(
      (b) =>
        `| ${b.basis} | ${b.nsPerSample.toFixed(0)} ns | ${(b.nsPerSample / perlin).toFixed(2)} × | ${b.spread[0].toFixed(0)}–${b.spread[1].toFixed(0)} ns |`,
    ),
  ].join('\n');
}
