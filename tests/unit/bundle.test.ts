// The first load's budget (issue 29): the entry chunk the page loads first, gzipped as the issue
// measures it (gzip -9), and what it leaves to later chunks. Builds the app in memory.
import { gzipSync } from 'node:zlib';
import { build, type Rollup } from 'vite';
import { describe, expect, it } from 'vitest';

/** The main chunk's budget, gzipped: 200 KiB. */
const MAIN_BUDGET = 200 * 1024;

async function bundle(): Promise<Rollup.OutputChunk[]> {
  const result = await build({ logLevel: 'silent', build: { write: false } });
  const outputs = (Array.isArray(result) ? result : [result]) as Rollup.RollupOutput[];
  return outputs.flatMap((o) => o.output.filter((c): c is Rollup.OutputChunk => c.type === 'chunk'));
}

/** The chunks the page loads before anything asks for more: the entry and what it imports statically. */
function firstLoad(chunks: Rollup.OutputChunk[]): Rollup.OutputChunk[] {
  const byName = new Map(chunks.map((c) => [c.fileName, c]));
  const entry = chunks.filter((c) => c.isEntry);
  const seen = new Set<Rollup.OutputChunk>();
  const visit = (c: Rollup.OutputChunk): void => {
    if (seen.has(c)) return;
    seen.add(c);
    for (const name of c.imports) visit(byName.get(name)!);
  };
  entry.forEach(visit);
  return [...seen];
}

const holds = (chunks: Rollup.OutputChunk[], pattern: RegExp): boolean => chunks.some((c) => c.moduleIds.some((id) => pattern.test(id)));

describe('the first load', () => {
  it('is one entry chunk within its budget, gzipped; the editor, its templates, the export and the report card are later chunks', async () => {
    const chunks = await bundle();
    const first = firstLoad(chunks);
    const entry = chunks.filter((c) => c.isEntry);
    expect(entry).toHaveLength(1);
    const bytes = first.reduce((n, c) => n + gzipSync(c.code, { level: 9 }).length, 0);
    expect(bytes, `the first load is ${(bytes / 1024).toFixed(1)} KiB gzipped`).toBeLessThanOrEqual(MAIN_BUDGET);
    // What only an open editor, an export, the analysis or its report needs is not in it, but is built.
    for (const later of [/@codemirror\/view/, /\/src\/custom\/editor\.ts$/, /\/src\/custom\/templates\.ts$/, /\/src\/export-image\.ts$/, /\/src\/analysis\/panel\.ts$/, /\/src\/analysis\/report\.ts$/, /\/src\/analysis\/report-view\.ts$/, /\/src\/analysis\/measures\.ts$/]) {
      expect(holds(first, later), `${later} is in the first load`).toBe(false);
      expect(holds(chunks, later), `${later} is built`).toBe(true);
    }
    // A link's code compiles at boot: the custom basis itself is in the first load.
    expect(holds(first, /\/src\/custom\/index\.ts$/)).toBe(true);
  }, 60_000);
});
