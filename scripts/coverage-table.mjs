// docs/verification.md's coverage table, by folder, from the unit tests' V8 coverage
// (coverage/coverage-summary.json, which `npm run coverage` writes first).
import { readFileSync } from 'node:fs';
import { relative } from 'node:path';
import { rewriteReadme } from './bench/readme.mjs';

const summary = JSON.parse(readFileSync('coverage/coverage-summary.json', 'utf8'));
const folders = new Map();
for (const [file, m] of Object.entries(summary)) {
  if (file === 'total') continue;
  const parts = relative(process.cwd(), file).split('/');
  const folder = parts.length > 2 ? `${parts[0]}/${parts[1]}/` : parts.join('/');
  const f = folders.get(folder) ?? { lines: [0, 0], branches: [0, 0], functions: [0, 0] };
  for (const k of ['lines', 'branches', 'functions']) {
    f[k][0] += m[k].covered;
    f[k][1] += m[k].total;
  }
  folders.set(folder, f);
}
const pct = ([covered, total]) => (total === 0 ? '—' : `${((100 * covered) / total).toFixed(1)}%`);
const rows = ['| Folder | Lines | Branches | Functions |', '| --- | ---: | ---: | ---: |'];
for (const [folder, f] of [...folders].sort(([a], [b]) => a.localeCompare(b)))
  rows.push(`| \`${folder}\` | ${pct(f.lines)} | ${pct(f.branches)} | ${pct(f.functions)} |`);
const t = summary.total;
rows.push(`| all | ${t.lines.pct}% | ${t.branches.pct}% | ${t.functions.pct}% |`);
const date = new Date().toISOString().slice(0, 10);
rewriteReadme(
  { coverage: `Last run ${date}: \`npm run coverage\`.\n\n${rows.join('\n')}` },
  'docs/verification.md',
  '',
);
