// Mutation testing of the pure modules, in groups (scripts/mutate.mjs runs each group with this
// base and its own incremental file, so a run tests only what changed in that group).
// docs/verification.md has the scores, which scripts/mutate.mjs writes there.

/** The groups: what each mutates, and the score below which its run fails (`thresholds.break`). */
export const GROUPS = {
  noise: {
    title: 'The noise twins',
    // A part a run: each part's results are kept as it ends, so a long group can stop between
    // parts and go on later. Each part runs the twins' tests that read it.
    parts: {
      hash: { mutate: ['src/noise/hash.ts'], tests: ['noise', 'perlin', 'period', 'worley'] },
      perlin: { mutate: ['src/noise/perlin.ts'], tests: ['perlin', 'noise', 'period', 'gradients'] },
      value: { mutate: ['src/noise/value.ts'], tests: ['noise', 'period', 'gradients'] },
      simplex: { mutate: ['src/noise/simplex.ts'], tests: ['simplex', 'noise', 'gradients'] },
      worley: { mutate: ['src/noise/worley.ts'], tests: ['worley', 'noise', 'period', 'gradients'] },
      gabor: {
        mutate: ['src/noise/gabor.ts'],
        tests: ['gabor'],
        // Its spectra take most of gabor.test's time, and every survivor would run them; the
        // Gabor noise rebuilt by hand holds each impulse, and the docs say so.
        skip: 'spectrum|power lies',
      },
      fbm: {
        mutate: ['src/noise/fbm.ts', 'src/noise/stats.ts'],
        tests: ['noise', 'period', 'gradients', 'stats', 'motion', 'perlin'],
      },
    },
    // Its static mutants (the tables and constants, made when a module loads) run every test each:
    // about 240 of them, hours here. They are left out, and the docs say so.
    ignoreStatic: true,
    break: 89,
  },
  analysis: {
    title: "The analysis: the sampling plan, the measures, the report's table, the spectrum, the precision",
    parts: {
      measures: {
        mutate: [
          'src/analysis/{sampling-plan,measures,histograms,range,continuity,isotropy,band,lattice,tiling,report-table,slice}.ts',
        ],
        tests: ['report', 'report-table', 'sampling-plan'],
        // Its two Gabor isotropy tests are 4 of report.test's 6 seconds, and every survivor runs
        // them: 2 hours here. The other isotropy tests hold isotropy.ts; the docs say so.
        skip: 'Gabor',
      },
      spectrum: { mutate: ['src/analysis/spectrum.ts'], tests: ['spectrum'] },
      precision: { mutate: ['src/analysis/precision.ts'], tests: ['precision'] },
    },
    break: 89,
  },
  model: {
    title: 'The model: the schema, the store, the links, what applies',
    mutate: ['src/model/params.ts', 'src/model/store.ts', 'src/panel/url.ts', 'src/panel/applies.ts'],
    tests: ['params', 'url', 'applies', 'steps', 'custom', 'export-glsl', 'auto-driver', 'quality', 'climate'],
    break: 97,
  },
  surface: {
    title: "The planet's surface, maps and texture, as the exports compute them",
    mutate: ['src/model/planet-surface.ts', 'src/model/map-directions.ts', 'src/model/planet-texture.ts'],
    tests: ['planet-surface', 'maps', 'planet-texture'],
    break: 94,
  },
  planning: {
    title: "The cloud's planning: quality, Auto, the cycle, temporal reuse's rules",
    mutate: ['src/model/quality.ts', 'src/app/auto.ts', 'src/app/auto-driver.ts', 'src/cloud/temporal.ts:1-45'],
    break: 85,
  },
  scene: {
    title: "The scene's math: framing, the heights, the clock",
    mutate: ['src/app/framing.ts', 'src/model/planet-heights.ts', 'src/model/clock.ts'],
    break: 61,
  },
  metrics: {
    title: 'The cloud metrics the e2e suite and the bench judge frames with',
    mutate: ['scripts/cloud-metrics.mjs'],
    break: 63,
  },
};

/** @type {import('@stryker-mutator/api/core').PartialStrykerOptions} */
export default {
  testRunner: 'vitest',
  plugins: ['@stryker-mutator/vitest-runner'],
  vitest: { configFile: 'vitest.stryker.config.ts' },
  coverageAnalysis: 'perTest',
  concurrency: 2,
  mutate: Object.values(GROUPS).flatMap((g) => (g.parts ? Object.values(g.parts).flatMap((p) => p.mutate) : g.mutate)),
  ignorePatterns: ['dist', 'test-results', 'playwright-report', 'bench', 'docs', 'packages/noise/dist', 'reports'],
  incremental: true,
  incrementalFile: 'reports/stryker-incremental.json',
  reporters: ['clear-text', 'progress', 'json'],
  jsonReporter: { fileName: 'reports/mutation/mutation.json' },
  thresholds: { high: 90, low: 80 },
  // The instrumented suite's first run, with coverage, takes minutes on two cores.
  dryRunTimeoutMinutes: 45,
  timeoutMS: 20000,
  tempDirName: 'stryker-tmp',
  cleanTempDir: 'always',
};
