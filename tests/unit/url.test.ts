import { describe, expect, it } from 'vitest';
import { parseQuery } from '../../src/url';

describe('parseQuery', () => {
  it('sets any schema parameter', () => {
    const s = parseQuery('?planet.octaves=6&cloud.persistence=0.6&view.wireframe=1&planet.palette=cosine');
    expect(Object.fromEntries(s.values)).toEqual({ 'planet.octaves': 6, 'cloud.persistence': 0.6, 'view.wireframe': true, 'planet.palette': 'cosine' });
    expect(s.warnings).toEqual([]);
    expect(s.frozenTime).toBeNull();
  });

  it('freezes time with ?t=', () => {
    expect(parseQuery('?t=2.5').frozenTime).toBe(2.5);
    expect(parseQuery('?t=-1').frozenTime).toBe(-1);
    expect(parseQuery('?t=1e99').frozenTime).toBe(1e6);
    const bad = parseQuery('?t=soon');
    expect(bad.frozenTime).toBeNull();
    expect(bad.warnings[0]).toMatch(/^t:/);
  });

  it('clamps out-of-range values and warns', () => {
    const s = parseQuery('?planet.octaves=50&cloud.persistence=-3');
    expect(s.values.get('planet.octaves')).toBe(10);
    expect(s.values.get('cloud.persistence')).toBe(0);
    expect(s.warnings).toHaveLength(2);
  });

  it('ignores junk with one warning each, and never throws', () => {
    const huge = 'x'.repeat(100_000);
    const s = parseQuery(`?planet.octaves=NaN&planet.frequency=${huge}&bogus=1&cloud.density=&planet.palette=%00&${huge}=3&%E0%A4%A=1`);
    expect(s.values.size).toBe(0);
    expect(s.warnings).toHaveLength(7);
    for (const w of s.warnings) expect(w.length).toBeLessThan(200);
  });

  it('lets the last duplicate win', () => {
    expect(parseQuery('?planet.octaves=2&planet.octaves=4').values.get('planet.octaves')).toBe(4);
  });

  it('stops reading after a bounded number of entries', () => {
    const q = '?' + Array.from({ length: 1000 }, () => 'planet.octaves=3').join('&');
    const s = parseQuery(q);
    expect(s.warnings.some((w) => /more than/.test(w))).toBe(true);
  });
});
