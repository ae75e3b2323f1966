import { existsSync, readFileSync } from 'node:fs';
import { expect, test } from 'vitest';

test('every picture and file the README links to is in the repository', () => {
  const readme = readFileSync('README.md', 'utf8');
  const targets = [...readme.matchAll(/\]\(([^)\s]+)\)/g)]
    .map((m) => m[1]!)
    .filter((t) => !/^(https?:|#|mailto:)/.test(t));
  expect(targets.length).toBeGreaterThan(10);
  expect(targets.filter((t) => !existsSync(t.split('#')[0]!))).toEqual([]);
});
