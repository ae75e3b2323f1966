import { describe, expect, it } from 'vitest';
import { LINK_VERSION, parseQuery, toQuery } from '../../src/panel/url';
import { defaults } from '../../src/model/params';
import { AMPLITUDE_AS_IT_CAME } from '../../src/panel/presets';
import { encodeCode } from '../../src/model/codec';
import { PRESETS } from '../../src/panel/presets';
import { STEPS } from '../../src/model/steps';

describe('parseQuery', () => {
  it('sets any schema parameter', () => {
    const s = parseQuery('?v=2&planet.octaves=6&cloud.persistence=0.6&view.wireframe=1&planet.palette=cosine');
    expect(Object.fromEntries(s.values)).toEqual({
      'planet.octaves': 6,
      'cloud.persistence': 0.6,
      'view.wireframe': true,
      'planet.palette': 'cosine',
    });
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
    const s = parseQuery(
      `?planet.octaves=NaN&planet.frequency=${huge}&bogus=1&cloud.density=&planet.palette=%00&${huge}=3&%E0%A4%A=1`,
    );
    expect(s.values.size).toBe(0);
    expect(s.warnings).toHaveLength(7);
    for (const w of s.warnings) expect(w.length).toBeLessThan(200);
  });

  it('lets the last duplicate win', () => {
    expect(parseQuery('?planet.octaves=2&planet.octaves=4').values.get('planet.octaves')).toBe(4);
  });

  it('stops reading after a bounded number of entries', () => {
    const q = `?${Array.from({ length: 1000 }, () => 'planet.octaves=3').join('&')}`;
    const s = parseQuery(q);
    expect(s.warnings.some((w) => /more than/.test(w))).toBe(true);
  });

  it('opens a link made before Amplitude was normalised as it was made: Heights as it comes, and its Amplitude of then', () => {
    // No v, and a planet control: r = 1 + Amplitude × h, the link's Amplitude or the default of then.
    const old = parseQuery('?t=1&planet.basis=worley&planet.worleyReturn=f2');
    expect(old.values.get('planet.heights')).toBe('as it comes');
    expect(old.values.get('planet.amplitude')).toBe(AMPLITUDE_AS_IT_CAME);
    expect(AMPLITUDE_AS_IT_CAME).toBe(0.24);
    expect(parseQuery('?planet.amplitude=0.3&planet.seed=2').values.get('planet.amplitude')).toBe(0.3);
    // Amplitude alone is the planet's surface too.
    expect(parseQuery('?planet.amplitude=0.3').values.get('planet.heights')).toBe('as it comes');
    // Its preset's Amplitude of then, where the link gave none.
    expect(parseQuery('?preset=Rocky%20moon&planet.seed=4').values.get('planet.amplitude')).toBe(0.12);
    expect(parseQuery('?preset=Gas%20giant&planet.seed=4').values.get('planet.amplitude')).toBe(0);
    expect(parseQuery('?preset=Weather&planet.seed=4').values.get('planet.amplitude')).toBe(0.24);
    expect(old.warnings).toEqual([]);
  });

  it("leaves a link alone that sets nothing of the planet's surface, or says its version", () => {
    // The code travels in the hash; alone it does not shape the planet (planet.basis=custom does).
    const code = `#planet.code=${encodeCode('float noise(vec3 p) { return 0.0; }')}`;
    expect(parseQuery('', code).values.has('planet.code')).toBe(true);
    for (const q of [
      '?t=1',
      '?cloud.density=20',
      '?preset=Rocky%20moon',
      '?planet.detail=16&planet.enabled=0&planet.palette=lunar',
      '?v=2&planet.basis=worley',
      code,
    ]) {
      const s = parseQuery(q.startsWith('#') ? '' : q, q.startsWith('#') ? q : '');
      expect(s.values.has('planet.heights'), q).toBe(false);
      expect(s.values.has('planet.amplitude'), q).toBe(false);
    }
    const odd = parseQuery('?v=7&planet.seed=3');
    expect(odd.values.has('planet.heights')).toBe(false);
    expect(odd.warnings.join()).toMatch(/v: "7" is not a link version/);
  });

  it('writes its version into a link that sets the planet, and reads it back as it was', () => {
    const p = defaults();
    p.planet.basis = 'worley';
    p.planet.amplitude = 0.2;
    const q = toQuery(p);
    expect(q.startsWith(`?v=${LINK_VERSION}&`)).toBe(true);
    const back = parseQuery(q);
    expect(Object.fromEntries(back.values)).toEqual({ 'planet.basis': 'worley', 'planet.amplitude': 0.2 });
    // A link that leaves the planet at its defaults needs no version.
    expect(toQuery(defaults())).toBe('');
    const cloud = defaults();
    cloud.cloud.density = 20;
    expect(toQuery(cloud)).toBe('?cloud.density=20');
  });
});

describe("parseQuery's view, preset and step", () => {
  it('reads a camera as three numbers x,y,z, and refuses anything else with one warning', () => {
    expect(parseQuery('?cam=1,2,3.5').camera).toEqual([1, 2, 3.5]);
    expect(parseQuery('?cam= 0 , -4 ,0').camera).toEqual([0, -4, 0]);
    for (const raw of ['1,2', '1,2,3,4', '1,,3', '1,2,', 'a,b,c', '0,0,0', '1,2,Infinity', `1,2,${'3'.repeat(94)}`]) {
      const s = parseQuery(`?cam=${raw}`);
      expect(s.camera, raw).toBeNull();
      expect(s.warnings, raw).toEqual([
        `cam: ${JSON.stringify(raw.slice(0, 64))} is not three numbers x,y,z; keeping the default view`,
      ]);
    }
    // 96 characters is still a camera.
    expect(parseQuery(`?cam=1,2,${'3'.repeat(92)}`).camera).toHaveLength(3);
  });

  it('reads a time of up to 32 characters, and names what it refused', () => {
    expect(parseQuery(`?t=${'0'.repeat(31)}5`).frozenTime).toBe(5);
    const long = parseQuery(`?t=${'0'.repeat(32)}5`);
    expect(long.frozenTime).toBeNull();
    expect(long.warnings).toEqual([`t: "${'0'.repeat(32)}" is not a time in seconds; time runs live`]);
    expect(parseQuery('?t=').warnings).toEqual(['t: "" is not a time in seconds; time runs live']);
    expect(parseQuery('?t=%20').frozenTime).toBeNull();
  });

  it('finds a preset or a step by name, and otherwise lists the names there are', () => {
    expect(parseQuery('?preset=Rocky%20moon').preset?.name).toBe('Rocky moon');
    expect(parseQuery(`?step=${encodeURIComponent(STEPS[1]!.name)}`).step).toBe(STEPS[1]);
    const bad = parseQuery('?preset=Mars&step=Magic');
    expect([bad.preset, bad.step]).toEqual([null, null]);
    expect(bad.warnings).toEqual([
      `preset: "Mars" is not one of ${PRESETS.map((p) => p.name).join(', ')}; ignored`,
      `step: "Magic" is not one of ${STEPS.map((s) => s.name).join(', ')}; ignored`,
    ]);
    expect(bad.warnings[0]).toContain('Blue marble, Weather, Rocky moon');
    expect(bad.warnings[1]).toContain('White noise');
    // A preset or step is only that: it sets no value by its name.
    expect(bad.values.size).toBe(0);
  });

  it('reads the short form ?stats, the hash with or without its #, and names an unknown key', () => {
    expect(parseQuery('?stats=1').values.get('view.stats')).toBe(true);
    expect(parseQuery('', '#planet.octaves=3').values.get('planet.octaves')).toBe(3);
    expect(parseQuery('', 'planet.octaves=3').values.get('planet.octaves')).toBe(3);
    expect(parseQuery('?bogus=1').warnings).toEqual(['unknown URL parameter "bogus"; ignored']);
  });

  it('reads 256 entries and warns at the 257th', () => {
    const q = (n: number) => `?${Array.from({ length: n }, (_, i) => `planet.octaves=${1 + (i % 10)}`).join('&')}`;
    expect(parseQuery(q(256)).warnings).toEqual([]);
    expect(parseQuery(q(256)).values.get('planet.octaves')).toBe(6);
    expect(parseQuery(q(257)).warnings).toEqual(['URL has more than 256 parameters; ignoring the rest']);
  });
});

describe("toQuery's view", () => {
  it('writes the frozen time and the camera to a millimetre, before the values, and reads them back', () => {
    const q = toQuery(defaults(), { t: 0, camera: [1.23456, -2, 3.0004] });
    expect(q).toBe('?t=0&cam=1.235%2C-2%2C3');
    const back = parseQuery(q);
    expect([back.frozenTime, back.camera]).toEqual([0, [1.235, -2, 3]]);
    expect(toQuery(defaults(), { t: null })).toBe('');
    expect(toQuery(defaults(), { t: 2.5 })).toBe('?t=2.5');
  });
});
