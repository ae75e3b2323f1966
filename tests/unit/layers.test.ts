// The layers of src/ (.dependency-cruiser.cjs): the tree as it is passes, and an import planted
// against them fails, so the check in `npm test` is not a rule that nothing can break.
import { execFileSync } from 'node:child_process';
import { cpSync, mkdirSync, mkdtempSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';

const ROOT = resolve(import.meta.dirname, '../..');
const work = mkdtempSync(join(tmpdir(), 'noise-lab-layers-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

interface Violation {
  rule: { name: string };
  from: string;
  to: string;
}

/** A copy of src/ with `planted` files added, cruised with the repository's rules: its violations. */
function violations(planted: Record<string, string>): Violation[] {
  const dir = mkdtempSync(join(work, 'tree-'));
  cpSync(join(ROOT, 'src'), join(dir, 'src'), { recursive: true });
  for (const file of ['tsconfig.json', 'package.json']) cpSync(join(ROOT, file), join(dir, file));
  symlinkSync(join(ROOT, 'node_modules'), join(dir, 'node_modules'), 'dir');
  for (const [path, text] of Object.entries(planted)) {
    mkdirSync(dirname(join(dir, path)), { recursive: true });
    writeFileSync(join(dir, path), text);
  }
  const bin = join(ROOT, 'node_modules/dependency-cruiser/bin/dependency-cruise.mjs');
  const args = [bin, 'src', '--config', join(ROOT, '.dependency-cruiser.cjs'), '--output-type', 'json'];
  let out: string;
  try {
    out = execFileSync(process.execPath, args, { cwd: dir, encoding: 'utf8', maxBuffer: 64 << 20 });
  } catch (err) {
    // It exits non-zero when it finds violations; its report is still on stdout.
    out = (err as { stdout: string }).stdout;
  }
  return (JSON.parse(out) as { summary: { violations: Violation[] } }).summary.violations;
}

const names = (vs: Violation[]): string[] => vs.map((v) => `${v.rule.name}: ${v.from} → ${v.to}`);

describe('the layers of src/', () => {
  it('hold for the tree as it is', () => {
    expect(names(violations({}))).toEqual([]);
  });

  it('refuse an import of a layer above: the noise importing the app', () => {
    const found = names(
      violations({ 'src/noise/planted.ts': "import { NoiseLab } from '../app/app';\nexport const x = NoiseLab;\n" }),
    );
    expect(found).toEqual(['no-upward-from-noise: src/noise/planted.ts → src/app/app.ts']);
  });

  it('refuse the model importing the GPU layer, and the GPU layer importing a renderer', () => {
    const found = names(
      violations({
        'src/model/planted.ts': "export { GpuSampler } from '../gpu/sampler';\n",
        'src/gpu/planted.ts': "export type { Cloud } from '../cloud';\n",
      }),
    );
    expect(found.sort()).toEqual([
      'no-upward-from-gpu: src/gpu/planted.ts → src/cloud/index.ts',
      'no-upward-from-model: src/model/planted.ts → src/gpu/sampler.ts',
    ]);
  });

  it('refuse a renderer importing its sibling, and a UI folder importing its sibling', () => {
    const found = names(
      violations({
        'src/cloud/planted.ts': "export { Planet } from '../planet/planet';\n",
        'src/exports/planted.ts': "export { reportView } from '../analysis/planted-target';\n",
        'src/analysis/planted-target.ts': 'export const reportView = 1;\n',
      }),
    );
    expect(found.sort()).toEqual([
      'no-sibling-from-cloud: src/cloud/planted.ts → src/planet/planet.ts',
      'no-sibling-from-exports: src/exports/planted.ts → src/analysis/planted-target.ts',
    ]);
  });

  it('refuse a folder outside every layer, and an import of the entry', () => {
    const found = names(
      violations({
        'src/util/planted.ts': "export * from '../noise/hash';\n",
        'src/panel/planted.ts': "import '../main';\n",
      }),
    );
    expect(found.sort()).toEqual([
      'no-main-import: src/panel/planted.ts → src/main.ts',
      'no-unlayered-folder: src/util/planted.ts → src/noise/hash.ts',
    ]);
  });
});
