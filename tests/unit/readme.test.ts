// The docs hold together: every relative link names a file (relative to the page that links), and
// every #anchor names a heading of its page by GitHub's rule. README.md stays short, and no page
// points outside the repository or tells its history by issue number (CHANGELOG.md may).
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, normalize } from 'node:path';
import { describe, expect, it } from 'vitest';

const PAGES = [
  'README.md',
  'CONTRIBUTING.md',
  'CHANGELOG.md',
  'bench/README.md',
  ...readdirSync('docs')
    .filter((f) => f.endsWith('.md'))
    .map((f) => `docs/${f}`),
];

/** The page without its fenced code blocks and inline code, where links are only text. */
function prose(text: string): string {
  return text.replace(/^(```|~~~)[\s\S]*?^\1\s*$/gm, '').replace(/`[^`\n]*`/g, '');
}

/** GitHub's anchor for a heading's text: lowercase, punctuation but `-` and `_` gone, spaces to `-`. */
function slug(heading: string): string {
  return heading
    .replace(/!?\[([^\]]*)\]\([^)]*\)/g, '$1') // a link's text
    .replace(/<[^>]+>/g, '') // HTML tags
    .trim()
    .toLowerCase()
    .replace(/[^\p{L}\p{N}\p{M}\s_-]/gu, '')
    .replace(/ /g, '-');
}

/** Every heading's anchor on a page, repeated ones with -1, -2, … as GitHub numbers them. */
function anchors(text: string): Set<string> {
  const seen = new Map<string, number>();
  const out = new Set<string>();
  const withoutCode = text.replace(/^(```|~~~)[\s\S]*?^\1\s*$/gm, '');
  for (const m of withoutCode.matchAll(/^#{1,6}[ \t]+(.+?)[ \t#]*$/gm)) {
    const base = slug(m[1]!);
    const n = seen.get(base) ?? 0;
    seen.set(base, n + 1);
    out.add(n === 0 ? base : `${base}-${n}`);
  }
  return out;
}

/** Every link target on a page: Markdown links and images, and HTML src and href attributes. */
function links(text: string): string[] {
  const body = prose(text);
  return [
    ...[...body.matchAll(/\]\(\s*<?([^)\s>]+)>?(?:\s+"[^"]*")?\s*\)/g)].map((m) => m[1]!),
    ...[...body.matchAll(/\b(?:src|href)="([^"]+)"/g)].map((m) => m[1]!),
  ];
}

const external = (target: string) => /^[a-z][a-z0-9+.-]*:/i.test(target);

/** What is wrong with each link of a page: a file that is not there, or an anchor with no heading. */
function brokenLinks(page: string, text: string, read = (p: string) => readFileSync(p, 'utf8')): string[] {
  const broken: string[] = [];
  for (const target of links(text)) {
    if (external(target)) continue;
    const [path, anchor] = target.split('#') as [string, string | undefined];
    const file = path === '' ? page : normalize(join(dirname(page), decodeURI(path)));
    if (!existsSync(file)) {
      broken.push(`${target}: no file ${file}`);
      continue;
    }
    if (anchor === undefined || !file.endsWith('.md') || statSync(file).isDirectory()) continue;
    const own = file === page ? text : read(file);
    if (!anchors(own).has(decodeURIComponent(anchor))) broken.push(`${target}: no heading #${anchor} in ${file}`);
  }
  return broken;
}

describe('the docs', () => {
  it('has every page', () => {
    for (const page of ['docs/tour.md', 'docs/verification.md', 'bench/README.md', 'CONTRIBUTING.md'])
      expect(PAGES).toContain(page);
  });

  for (const page of PAGES) {
    it(`${page}: every relative link names a file, and every #anchor a heading of its page`, () => {
      const text = readFileSync(page, 'utf8');
      if (page === 'README.md') expect(links(text).filter((t) => !external(t)).length).toBeGreaterThan(10);
      expect(brokenLinks(page, text)).toEqual([]);
    });

    it(`${page}: points nowhere outside the repository`, () => {
      const text = readFileSync(page, 'utf8');
      expect(text).not.toMatch(/\.\.\/shared\b/);
      expect(text).not.toMatch(/\/(?:work|home|tmp|Users)\/[\w.-]+\//);
      // History by issue number lives in the changelog.
      if (page !== 'CHANGELOG.md') expect(text).not.toMatch(/\bissues?[ -]\d+/i);
    });
  }

  it('README.md is at most 150 lines', () => {
    expect(readFileSync('README.md', 'utf8').trimEnd().split('\n').length).toBeLessThanOrEqual(150);
  });
});

describe("the link check's own rules", () => {
  it("slugs a heading as GitHub does: lowercase, punctuation gone but '-', spaces to '-'", () => {
    expect(slug('The phone’s sheet')).toBe('the-phones-sheet');
    expect(slug('1. Write it')).toBe('1-write-it');
    expect(slug('Mouse, keys and touch')).toBe('mouse-keys-and-touch');
    expect(slug('The `noiseLab` API')).toBe('the-noiselab-api');
    expect(slug('Quality & performance')).toBe('quality--performance');
  });

  it('numbers repeated headings -1, -2', () => {
    expect([...anchors('# A\n## Notes\n## Notes\n```\n# not a heading\n```\n## Notes\n')]).toEqual([
      'a',
      'notes',
      'notes-1',
      'notes-2',
    ]);
  });

  it('finds a broken file, a broken anchor and a broken in-page anchor, and passes good ones', () => {
    const page = 'docs/tour.md';
    expect(brokenLinks(page, '[x](no-such-page.md)')).toHaveLength(1);
    expect(brokenLinks(page, '[x](noise.md#no-such-heading)')).toHaveLength(1);
    expect(brokenLinks(page, '# Title\n[x](#no-such-heading)')).toHaveLength(1);
    expect(brokenLinks(page, '<img src="../bench/none.png">')).toHaveLength(1);
    expect(brokenLinks(page, '# Title\n[x](#title) [y](noise.md#pictures) ![z](screenshot.png)')).toEqual([]);
    expect(brokenLinks(page, '`[x](nowhere.md)` and\n```\n[y](nowhere.md)\n```\n')).toEqual([]);
  });
});
