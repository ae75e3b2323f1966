import { describe, expect, it } from 'vitest';
import { MAX_CODE_BYTES, decodeCode, encodeCode } from '../../src/model/codec';
import { parseLog, userBlock } from '../../src/gpu/user-code';
import { DEFAULT_CODE, TEMPLATES } from '../../src/custom/templates';
import { SPEC_BY_PATH, coerce, defaults } from '../../src/model/params';
import { parseQuery, toHash, toQuery } from '../../src/panel/url';

describe("the custom basis's code in links", () => {
  it('round-trips every template, and text beyond ASCII, exactly, in URL-safe characters', () => {
    for (const code of [
      ...TEMPLATES.map((t) => t.code),
      '// π ≈ 3.14159 — “quoted”\nfloat userNoise(vec3 p) { return 0.0; }\r\n\t',
    ]) {
      const text = encodeCode(code);
      expect(text).toMatch(/^[A-Za-z0-9_-]+$/);
      expect(decodeCode(text)).toEqual({ ok: true, code });
    }
  });

  it('takes 16 KB of code and refuses one byte more, however well it compresses', () => {
    const at = 'x'.repeat(MAX_CODE_BYTES),
      over = `${at}y`;
    expect(encodeCode(over).length).toBeLessThan(200);
    expect(decodeCode(encodeCode(at))).toEqual({ ok: true, code: at });
    const refused = decodeCode(encodeCode(over));
    expect(refused.ok).toBe(false);
    expect(!refused.ok && refused.why).toMatch(/16 KB/);
    // The schema says the same of a code set directly, in UTF-8 bytes: 'é' is two.
    const spec = SPEC_BY_PATH.get('planet.code')!;
    expect(coerce(spec, at).ok).toBe(true);
    expect(coerce(spec, over).ok).toBe(false);
    expect(coerce(spec, 'é'.repeat(MAX_CODE_BYTES / 2 + 1)).ok).toBe(false);
    expect(coerce(spec, 42).ok).toBe(false);
  });

  it('refuses what does not decode, saying why', () => {
    expect(decodeCode('@@not base64').ok).toBe(false);
    const junk = decodeCode(Buffer.from('not deflate at all').toString('base64url'));
    expect(!junk.ok && junk.why).toMatch(/does not inflate/);
  });

  it('puts a code that is not the default in the hash, not the query, and parses it back from either', () => {
    const p = defaults();
    expect(toHash(p)).toBe('');
    p.planet.code = TEMPLATES[2]!.code;
    p.planet.basis = 'custom';
    const query = toQuery(p),
      hash = toHash(p);
    expect(query).not.toContain('code');
    expect(hash).toMatch(/^#planet\.code=[A-Za-z0-9_-]+$/);
    const parsed = parseQuery(query, hash);
    expect(parsed.values.get('planet.code')).toBe(TEMPLATES[2]!.code);
    expect(parsed.values.get('planet.basis')).toBe('custom');
    expect(parseQuery(`?${hash.slice(1)}`).values.get('planet.code')).toBe(TEMPLATES[2]!.code);
    const bad = parseQuery('?planet.octaves=3', '#cloud.code=%%%');
    expect(bad.values.get('planet.octaves')).toBe(3);
    expect(bad.values.has('cloud.code')).toBe(false);
    expect(bad.warnings.join()).toMatch(/^cloud\.code: the link's code is not URL-safe base64/);
  });
});

describe("the user's lines", () => {
  it("compile as source string 1 from line 1, after the app's code", () => {
    const block = userBlock(DEFAULT_CODE);
    const lines = block.split('\n');
    const at = lines.indexOf('#line 1 1');
    expect(at).toBeGreaterThan(0);
    expect(lines.slice(at + 1, at + 1 + DEFAULT_CODE.split('\n').length).join('\n')).toBe(DEFAULT_CODE);
  });

  it("map the driver's messages to them: string 1 is the user's, string 0 the app's (no line), warnings left out", () => {
    const log =
      "WARNING: 0:12: 'x' : unused\nERROR: 1:3: 'foo' : undeclared identifier\nERROR: 0:900: '' : syntax error\nERROR: 2 compilation errors.  No code generated.\n";
    expect(parseLog(log)).toEqual([
      { line: 3, message: "'foo' : undeclared identifier" },
      { line: null, message: "'' : syntax error" },
    ]);
    expect(parseLog('1:7: bad thing')).toEqual([{ line: 7, message: 'bad thing' }]);
    expect(parseLog('Link error: missing function')).toEqual([{ line: null, message: 'Link error: missing function' }]);
  });
});
