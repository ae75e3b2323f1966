// The bench's tables live in bench/README.md, each between its <!-- bench:NAME --> and
// <!-- /bench:NAME --> lines. Other scripts pass their own page and prefix (scripts/report.mjs).
import { readFileSync, writeFileSync } from 'node:fs';

/** The page that holds the bench's tables. */
export const TABLES_PAGE = 'bench/README.md';

/**
 * Replace what lies between each <!-- PREFIXNAME --> and <!-- /PREFIXNAME --> in the page with
 * tables[NAME] (null: left as it is). The bench's blocks are `bench:NAME`; others pass their own prefix.
 */
export function rewriteReadme(tables, path = TABLES_PAGE, prefix = 'bench:') {
  let text = readFileSync(path, 'utf8');
  const written = [];
  for (const [name, body] of Object.entries(tables)) {
    if (body === null) continue;
    // Markers on lines of their own, so prose can name them.
    const block = new RegExp(`^(<!-- ${prefix}${name} -->\\n)[^]*?^(<!-- /${prefix}${name} -->)$`, 'm');
    if (!block.test(text)) {
      console.warn(
        `${path} has no <!-- ${prefix}${name} --> … <!-- /${prefix}${name} --> lines: its table is not written`,
      );
      continue;
    }
    text = text.replace(block, (_, open, close) => `${open}\n${body}\n\n${close}`);
    written.push(name);
  }
  writeFileSync(path, text);
  console.log(`rewrote ${path}: ${written.join(', ') || 'nothing'}`);
}
