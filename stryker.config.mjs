// Mutation testing of the pure modules: `npm run mutate` (incremental: a run tests only what
// changed since reports/stryker-incremental.json). docs/verification.md has the scores;
// scripts/mutation-scores.mjs writes them there from the report.
/** @type {import('@stryker-mutator/api/core').PartialStrykerOptions} */
export default {
  testRunner: 'vitest',
  plugins: ['@stryker-mutator/vitest-runner'],
  vitest: { configFile: 'vitest.stryker.config.ts' },
  checkers: [],
  coverageAnalysis: 'perTest',
  concurrency: 2,
  mutate: [
    // The noise twins.
    'src/noise/*.ts',
    '!src/noise/glsl.ts',
    '!src/noise/index.ts',
    '!src/noise/code-paths.ts',
    // The analysis: the sampling plan, the measures, the report, the spectrum.
    'src/analysis/{sampling-plan,measures,histograms,range,continuity,isotropy,band,lattice,tiling,spectrum,report,slice}.ts',
    // The model: the schema, the store, the links, what applies.
    'src/model/params.ts',
    'src/model/store.ts',
    'src/panel/url.ts',
    'src/panel/applies.ts',
    // The cloud's planning: quality, Auto, the cycle, temporal reuse's rules.
    'src/model/quality.ts',
    'src/app/auto.ts',
    'src/cloud/temporal.ts:1-45',
    // The scene's math: framing, the heights, the clock.
    'src/app/framing.ts',
    'src/model/planet-heights.ts',
    'src/model/clock.ts',
    // The cloud metrics the e2e suite and the bench judge frames with.
    'scripts/cloud-metrics.mjs',
  ],
  ignorePatterns: ['dist', 'test-results', 'playwright-report', 'bench', 'docs', 'packages/noise/dist'],
  incremental: true,
  incrementalFile: 'reports/stryker-incremental.json',
  reporters: ['clear-text', 'progress', 'json'],
  jsonReporter: { fileName: 'reports/mutation/mutation.json' },
  thresholds: { high: 90, low: 80, break: null },
  timeoutMS: 20000,
  tempDirName: 'stryker-tmp',
  cleanTempDir: 'always',
};
