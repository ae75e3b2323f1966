// README.md's tables: each between its <!-- bench:NAME --> and <!-- /bench:NAME --> lines.
import { readFileSync, writeFileSync } from 'node:fs';

/** Replace what lies between each <!-- bench:NAME --> and <!-- /bench:NAME --> in the README with tables[NAME] (null: left as it is). */
export function rewriteReadme(tables, path = 'README.md') {
  let text = readFileSync(path, 'utf8');
  const written = [];
  for (const [name, body] of Object.entries(tables)) {
    if (body === null) continue;
    // Markers on lines of their own, so prose can name them.
    const block = new RegExp(`^(<!-- bench:${name} -->\\n)[^]*?^(<!-- /bench:${name} -->)$`, 'm');
    if (!block.test(text)) {
      console.warn(`${path} has no <!-- bench:${name} --> … <!-- /bench:${name} --> lines: its table is not written`);
      continue;
    }
    text = text.replace(block, (_, open, close) => `${open}\n${body}\n\n${close}`);
    written.push(name);
  }
  writeFileSync(path, text);
  console.log(`rewrote ${path}: ${written.join(', ') || 'nothing'}`);
}
