// Mutation testing by group (stryker.config.mjs's GROUPS): `npm run mutate [-- GROUP ...]`.
// Each group runs incrementally from its own file in reports/stryker/, committed, so a later run
// tests only the mutants whose code or tests changed. Then every group's score, from those
// files, goes into docs/verification.md's mutation table. `--table-only` only rewrites the table.
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { Stryker } from '@stryker-mutator/core';
import base, { GROUPS } from '../stryker.config.mjs';
import { rewriteReadme } from './bench/readme.mjs';

const args = process.argv.slice(2);
const tableOnly = args.includes('--table-only');
const asked = args[0] === '--one' ? [] : args.filter((a) => !a.startsWith('--'));
for (const name of asked)
  if (!(name in GROUPS)) throw new Error(`mutate: no group ${name}; the groups: ${Object.keys(GROUPS).join(', ')}`);
const names = asked.length > 0 ? asked : Object.keys(GROUPS);
const incrementalFile = (name) => `reports/stryker/${name}.json`;
/** The day each group last ran. */
const RUNS = 'reports/stryker/runs.json';

/** A report's counts by status, and its score: detected (killed or timed out) over the valid mutants. */
function score(report) {
  const counts = { Killed: 0, Timeout: 0, Survived: 0, NoCoverage: 0, Ignored: 0, CompileError: 0, RuntimeError: 0 };
  for (const file of Object.values(report.files))
    for (const m of file.mutants) counts[m.status] = (counts[m.status] ?? 0) + 1;
  const detected = counts.Killed + counts.Timeout;
  const valid = detected + counts.Survived + counts.NoCoverage;
  return { counts, valid, score: valid === 0 ? null : (100 * detected) / valid };
}

const failed = [];
if (args[0] === '--one') {
  // One group in this process: Stryker reads its config module once a process, and a second run
  // in the same one finds it changed by the first.
  const name = args[1];
  const group = GROUPS[name];
  console.log(`mutate: ${name} (${group.title})`);
  if (group.tests) process.env.MUTATE_TESTS = JSON.stringify(group.tests);
  await new Stryker({
    ...base,
    mutate: group.mutate,
    ignoreStatic: group.ignoreStatic ?? false,
    incrementalFile: incrementalFile(name),
    jsonReporter: { fileName: `reports/mutation/${name}.json` },
  }).runMutationTest();
  const runs = existsSync(RUNS) ? JSON.parse(readFileSync(RUNS, 'utf8')) : {};
  runs[name] = new Date().toISOString().slice(0, 10);
  writeFileSync(RUNS, `${JSON.stringify(runs, null, 2)}\n`);
  process.exit(0);
}
if (!tableOnly) {
  for (const name of names) {
    const run = spawnSync(process.execPath, [fileURLToPath(import.meta.url), '--one', name], { stdio: 'inherit' });
    if (run.status !== 0) failed.push(`${name}: the run failed (exit ${run.status})`);
    else if (existsSync(incrementalFile(name))) {
      const s = score(JSON.parse(readFileSync(incrementalFile(name), 'utf8')));
      if (s.score !== null && s.score < GROUPS[name].break)
        failed.push(`${name}: ${s.score.toFixed(1)}% < ${GROUPS[name].break}%`);
    }
  }
}

// The table: every group with a result file, in GROUPS' order.
const runs = existsSync(RUNS) ? JSON.parse(readFileSync(RUNS, 'utf8')) : {};
const rows = [
  '| Group | Run | Mutants | Killed | Timed out | Survived | No coverage | Score | Break at |',
  '| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |',
];
for (const [name, group] of Object.entries(GROUPS)) {
  if (!existsSync(incrementalFile(name))) {
    rows.push(`| ${group.title} | not yet | | | | | | | ${group.break}% |`);
    continue;
  }
  const { counts, valid, score: s } = score(JSON.parse(readFileSync(incrementalFile(name), 'utf8')));
  rows.push(
    `| ${group.title} | ${runs[name] ?? '—'} | ${valid} | ${counts.Killed} | ${counts.Timeout} | ${counts.Survived} | ${counts.NoCoverage} | ${s === null ? '—' : `${s.toFixed(1)}%`} | ${group.break}% |`,
  );
}
const how = 'Each group as `npm run mutate -- GROUP` last ran it (GROUP: '.concat(
  Object.keys(GROUPS).join(', '),
  '), its score the detected mutants (killed or timed out) over those that ran or had no test.\n\n',
);
rewriteReadme({ mutation: `${how}${rows.join('\n')}` }, 'docs/verification.md', '');
if (failed.length > 0) {
  console.error(`mutate: below the break threshold: ${failed.join('; ')}`);
  process.exitCode = 1;
}
