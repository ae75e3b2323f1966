import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  SCHEMA,
  SPEC_BY_PATH,
  coerce,
  defaults,
  NOISE_INPUTS,
  NOISE_PATHS,
  fbmOf,
  groupOf,
  keyOf,
  tilePeriod,
  type NumberSpec,
} from '../../src/model/params';
import { ParamStore } from '../../src/model/store';
import { MULTI_SCATTER, sunDirection } from '../../src/model/light';

const spec = (path: string) => SPEC_BY_PATH.get(path)!;

describe('parameter schema', () => {
  it('has unique paths, and names unique within each GUI folder', () => {
    expect(new Set(SCHEMA.map((s) => s.path)).size).toBe(SCHEMA.length);
    for (const group of ['planet', 'cloud', 'light', 'animation', 'view']) {
      const names = SCHEMA.filter((s) => groupOf(s) === group).map((s) => s.name);
      expect(new Set(names).size, group).toBe(names.length);
    }
  });

  it('keeps every default inside its own range and on its step', () => {
    for (const s of SCHEMA) {
      const c = coerce(s, s.default);
      expect(c.ok && c.value, s.path).toBe(s.default);
      expect(c.ok && c.warning, s.path).toBeUndefined();
    }
  });

  it('gives planet and cloud the fBm controls the issue asks for', () => {
    for (const g of ['planet', 'cloud']) {
      const o = spec(`${g}.octaves`) as NumberSpec;
      expect([o.kind, o.min, o.max, o.step]).toEqual(['number', 1, 10, 1]);
      const p = spec(`${g}.persistence`) as NumberSpec;
      expect([p.min, p.max]).toEqual([0, 1]);
      for (const k of ['frequency', 'lacunarity']) expect(spec(`${g}.${k}`).uniform).toBeDefined();
    }
    for (const p of [
      'planet.amplitude',
      'planet.detail',
      'planet.palette',
      'cloud.density',
      'cloud.coverage',
      'animation.speed',
      'animation.paused',
      'view.wireframe',
      'view.autoRotate',
    ]) {
      expect(SPEC_BY_PATH.has(p), p).toBe(true);
    }
  });

  it('explains every control in one sentence of its own', () => {
    for (const s of SCHEMA) {
      expect(s.help, s.path).toMatch(/^[A-Z0-9].{15,}[.)]$/);
      // One sentence: no full stop followed by another sentence inside it.
      expect(s.help, s.path).not.toMatch(/[.!?] [A-Z]/);
      expect(s.help.toLowerCase(), s.path).not.toBe(s.name.toLowerCase());
    }
    // The shared noise controls are explained alike for planet and cloud; otherwise no two share a text.
    const texts = new Set(
      SCHEMA.filter((s) => groupOf(s) !== 'cloud' || !SPEC_BY_PATH.has(`planet.${keyOf(s)}`)).map((s) => s.help),
    );
    expect(texts.size).toBe(
      SCHEMA.filter((s) => groupOf(s) !== 'cloud' || !SPEC_BY_PATH.has(`planet.${keyOf(s)}`)).length,
    );
    expect(spec('planet.seaLevel').help).toMatch(/half/);
  });

  it('builds defaults from the schema', () => {
    const d = defaults();
    for (const s of SCHEMA) expect(d[groupOf(s)][keyOf(s)]).toBe(s.default);
  });
});

describe('coerce', () => {
  const octaves = spec('planet.octaves');
  const persistence = spec('planet.persistence');

  it('accepts numbers and numeric strings, snapped to the step', () => {
    expect(coerce(octaves, '6')).toEqual({ ok: true, value: 6 });
    expect(coerce(octaves, 6.4)).toEqual({ ok: true, value: 6 });
    expect(coerce(persistence, '0.6')).toEqual({ ok: true, value: 0.6 });
    expect(coerce(persistence, 0.1 + 0.2)).toEqual({ ok: true, value: 0.3 });
  });

  it('clamps out-of-range values with a warning', () => {
    const hi = coerce(octaves, '99');
    expect(hi.ok && hi.value).toBe(10);
    expect(hi.warning).toMatch(/outside/);
    const lo = coerce(persistence, -5);
    expect(lo.ok && lo.value).toBe(0);
    expect(coerce(octaves, '1e308').ok).toBe(true);
  });

  it('refuses NaN, infinities, junk and huge strings', () => {
    for (const bad of [
      'NaN',
      'Infinity',
      '-Infinity',
      'abc',
      '6abc',
      '',
      '0x10',
      NaN,
      Infinity,
      null,
      undefined,
      {},
      [],
      '9'.repeat(500),
    ]) {
      const c = coerce(octaves, bad);
      expect(c.ok, String(bad)).toBe(false);
      expect(c.warning).toMatch(/planet\.octaves/);
    }
  });

  it('reads booleans and enums leniently but strictly', () => {
    const w = spec('view.wireframe');
    expect(coerce(w, 'true')).toEqual({ ok: true, value: true });
    expect(coerce(w, '0')).toEqual({ ok: true, value: false });
    expect(coerce(w, '')).toEqual({ ok: true, value: true });
    expect(coerce(w, 'maybe').ok).toBe(false);
    const pal = spec('planet.palette');
    expect(coerce(pal, 'Gas Giant')).toEqual({ ok: true, value: 'gas giant' });
    expect(coerce(pal, 'plaid').ok).toBe(false);
  });
});

describe('ParamStore', () => {
  it('validates writes, notifies, and keeps uniforms in step', () => {
    const store = new ParamStore();
    const uniforms = store.uniforms('planet');
    expect(uniforms.uOctaves!.value).toBe(6);
    store.bindUniforms('planet', uniforms);
    const seen: unknown[] = [];
    store.on('planet.octaves', (v) => seen.push(v));

    expect(store.set('planet.octaves', 3).ok).toBe(true);
    expect(uniforms.uOctaves!.value).toBe(3);
    expect(store.params.planet.octaves).toBe(3);
    expect(store.set('planet.octaves', 'junk').ok).toBe(false);
    expect(store.params.planet.octaves).toBe(3);
    expect(store.set('no.such', 1).ok).toBe(false);
    store.set('planet.palette', 'cosine');
    expect(uniforms.uPalette!.value).toBe(1);
    expect(seen).toEqual([3]);

    store.reset();
    expect(uniforms.uOctaves!.value).toBe(6);
    expect(store.params.planet.palette).toBe('terrain');
  });

  it('notifies only real changes: writing the current value, or a value that clamps to it, is not an event', () => {
    const store = new ParamStore();
    const heard: string[] = [];
    store.onAny((v, spec) => heard.push(`${spec.path}=${String(v)}`));
    expect(store.set('view.autoRotate', true)).toEqual({ ok: true, changed: false });
    expect(store.set('planet.octaves', '6').changed).toBe(false);
    store.set('planet.octaves', 10);
    const clamped = store.set('planet.octaves', 99);
    expect([clamped.ok, clamped.changed, clamped.warning !== undefined]).toEqual([true, false, true]);
    store.reset();
    expect(heard).toEqual(['planet.octaves=10', 'planet.octaves=6']);
  });

  it('gives every listener a way to stop, bound uniforms and defines included', () => {
    const store = new ParamStore();
    const before = store.listenerCount;
    const uniforms = store.uniforms('cloud');
    const material = { defines: store.defines('cloud') as Record<string, unknown>, needsUpdate: false };
    const offs = [
      store.bindUniforms('cloud', uniforms),
      store.bindDefines('cloud', material),
      store.on('cloud.seed', () => {}),
      store.onAny(() => {}),
    ];
    expect(store.listenerCount).toBeGreaterThan(before + 4);
    offs.forEach((off) => off());
    expect(store.listenerCount).toBe(before);
    store.set('cloud.octaves', 2);
    store.set('cloud.basis', 'value');
    expect(uniforms.uOctaves!.value).toBe(5);
    expect(material.needsUpdate).toBe(false);
  });
});

describe('the sun', () => {
  it('points where azimuth and elevation say, and its defaults are the direction the scene was lit from', () => {
    const [x, y, z] = sunDirection(8.5, 19.1);
    expect(Math.hypot(x, y, z)).toBeCloseTo(1, 12);
    const old = [1, 0.35, 0.15].map((v) => v / Math.hypot(1, 0.35, 0.15));
    expect(Math.acos(x * old[0]! + y * old[1]! + z * old[2]!) * (180 / Math.PI)).toBeLessThan(0.1);
    expect(sunDirection(0, 90)[1]).toBeCloseTo(1, 12);
    const west = sunDirection(180, 0);
    expect(west[0]).toBeCloseTo(-1, 12);
    expect(sunDirection(90, 0)[2]).toBeCloseTo(1, 12);
    expect([SPEC_BY_PATH.get('light.azimuth')!.default, SPEC_BY_PATH.get('light.elevation')!.default]).toEqual([
      8.5, 19.1,
    ]);
  });
});

describe('ParamStore.assign', () => {
  it('writes each parameter in scope once, straight to its value or its default, and a bad value leaves the default', () => {
    const store = new ParamStore();
    store.set('planet.detail', 96);
    store.set('cloud.density', 3);
    const heard: string[] = [];
    store.onAny((v, spec) => heard.push(`${spec.path}=${String(v)}`));
    const warnings = store.assign({ 'planet.detail': 96, 'planet.octaves': 'lots', 'planet.palette': 'lunar' }, (s) =>
      s.path.startsWith('planet.'),
    );
    // Detail stays at 96 with no detour through 40; octaves falls back to its default.
    expect(heard).toEqual(['planet.palette=lunar']);
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toMatch(/planet\.octaves/);
    expect([store.params.planet.detail, store.params.planet.octaves, store.params.cloud.density]).toEqual([96, 6, 3]);
  });
});

describe("the cloud's light", () => {
  it("multiple scattering's factors are fractions, and contribution ≤ attenuation (Wrenninge's energy condition)", () => {
    const { attenuation, contribution, eccentricity } = MULTI_SCATTER;
    for (const f of [attenuation, contribution, eccentricity]) expect(f > 0 && f < 1).toBe(true);
    expect(contribution).toBeLessThanOrEqual(attenuation);
    // So each octave's share of the light it sees, contribution^k / attenuation^k, never grows.
    for (let k = 1; k < 8; k++)
      expect((contribution / attenuation) ** k).toBeLessThanOrEqual((contribution / attenuation) ** (k - 1));
  });

  it('scattering octaves run from 1 (single scattering) to 8, powder from 0 to 1, and temporal reuse is on by default', () => {
    const ms = SPEC_BY_PATH.get('cloud.multiScatter')!,
      powder = SPEC_BY_PATH.get('cloud.powder')!;
    expect(ms.kind === 'number' && [ms.min, ms.max, ms.step, ms.uniform]).toEqual([1, 8, 1, 'uMultiScatter']);
    expect(powder.kind === 'number' && [powder.min, powder.max, powder.uniform]).toEqual([0, 1, 'uPowder']);
    expect(SPEC_BY_PATH.get('cloud.temporal')!.default).toBe(true);
  });
});

describe('bases', () => {
  it('planet and cloud both take every basis, with the same define indices', () => {
    for (const path of ['planet.basis', 'cloud.basis']) {
      const spec = SPEC_BY_PATH.get(path)!;
      expect(spec.kind === 'enum' && spec.options).toEqual(['perlin', 'value', 'simplex', 'worley', 'gabor', 'custom']);
      expect(new ParamStore().set(path, 'gabor').ok).toBe(true);
    }
  });

  it("an object's period holds where its basis tiles, and reaches the twins' settings", () => {
    const store = new ParamStore();
    store.set('planet.period', 12);
    expect(tilePeriod(store.params.planet)).toBe(12);
    expect(fbmOf(store.params.planet).period).toBe(12);
    store.set('planet.basis', 'simplex');
    expect(tilePeriod(store.params.planet)).toBe(0);
    store.set('planet.basis', 'worley');
    expect(fbmOf(store.params.planet)).toMatchObject({ basis: 'worley', period: 12, octaves: 6, frequency: 1.4 });
    expect(store.set('cloud.period', 300).warning).toMatch(/clamped to 256/);
    expect(store.set('animation.loop', 7.3).ok).toBe(true);
    expect(store.params.animation.loop).toBe(7.5);
  });
});

describe('what the schema names', () => {
  const glsl = (dir: string): string =>
    readdirSync(dir, { recursive: true, encoding: 'utf8' })
      .filter((f) => /\.(glsl|vert|frag)$/.test(f))
      .map((f) => readFileSync(join(dir, f), 'utf8'))
      .join('\n');
  const shaders = glsl('src/shaders');

  it('gives every control a label in every folder, and every uniform it names is one a shader declares', () => {
    const groups = new Set(SCHEMA.map(groupOf));
    expect([...groups].sort()).toEqual(['animation', 'cloud', 'explorer', 'export', 'light', 'planet', 'view']);
    for (const s of SCHEMA) {
      expect(s.name.trim().length, s.path).toBeGreaterThan(2);
      if (s.uniform === undefined) continue;
      expect(s.uniform, s.path).toMatch(/^u[A-Z]\w+$/);
      expect(shaders, `${s.path} → ${s.uniform}`).toMatch(new RegExp(`uniform (float|int|bool) ${s.uniform};`));
    }
    // And the other way: each noise control a shader reads by uniform comes from the schema.
    for (const u of ['uPersistence', 'uFrequency', 'uLacunarity', 'uWarp', 'uSeed', 'uJitter', 'uAmplitude'])
      expect(
        SCHEMA.some((s) => s.uniform === u),
        u,
      ).toBe(true);
  });

  it('opens as a first look should: time running, the planet turning, no wireframe, no overlays, no tile', () => {
    const d = defaults();
    expect([d.animation.paused, d.view.autoRotate, d.view.wireframe, d.view.stats]).toEqual([
      false,
      true,
      false,
      false,
    ]);
    expect([d.explorer.lattice, d.export.tile, d.view.mode, d.export.bits]).toEqual([false, false, 'scene', '16']);
  });

  it('lists every noise input of both objects by path, and gives the twins their Gabor settings', () => {
    expect(NOISE_PATHS).toHaveLength(2 * NOISE_INPUTS.length);
    for (const k of NOISE_INPUTS) {
      expect(NOISE_PATHS).toContain(`planet.${k}`);
      expect(NOISE_PATHS).toContain(`cloud.${k}`);
      expect(SPEC_BY_PATH.has(`planet.${k}`), k).toBe(true);
    }
    const g = { ...defaults().planet, basis: 'gabor', orientation: 45, gaborDirections: 'anisotropic' };
    expect(fbmOf(g).orientation).toBeCloseTo(Math.PI / 4, 12);
    expect(fbmOf(g).isotropic).toBe(false);
    expect(fbmOf({ ...g, gaborDirections: 'isotropic' }).isotropic).toBe(true);
  });
});

describe("coerce's warnings", () => {
  const octaves = spec('planet.octaves');
  const warning = (s: Parameters<typeof coerce>[0], raw: unknown): string => {
    const c = coerce(s, raw);
    expect(c.ok, String(raw)).toBe(false);
    return c.warning ?? '';
  };

  it('say what was given and why it was refused, and keep the value', () => {
    expect(warning(octaves, 'abc')).toBe('planet.octaves: "abc" is not a number; keeping the current value');
    expect(warning(octaves, '1e999')).toBe('planet.octaves: "1e999" is not a finite number; keeping the current value');
    expect(warning(octaves, NaN)).toBe('planet.octaves: NaN is not a finite number; keeping the current value');
    expect(warning(octaves, '9'.repeat(65))).toBe(
      'planet.octaves: value is 65 characters long; keeping the current value',
    );
    expect(coerce(octaves, '9'.repeat(64)).ok).toBe(true);
    expect(warning(spec('view.wireframe'), 'maybe')).toBe(
      'view.wireframe: "maybe" is not a boolean; keeping the current value',
    );
    expect(warning(spec('view.wireframe'), 2)).toBe('view.wireframe: 2 is not a boolean; keeping the current value');
    expect(warning(spec('planet.palette'), 'plaid')).toBe(
      'planet.palette: "plaid" is not one of terrain, cosine, gas giant, lunar; keeping the current value',
    );
    expect(warning(spec('planet.palette'), 3)).toMatch(/^planet\.palette: 3 is not one of terrain,/);
    expect(warning(spec('planet.code'), 42)).toBe('planet.code: 42 is not GLSL text; keeping the current value');
    expect(warning(spec('planet.code'), 'x'.repeat(17 * 1024))).toBe(
      `planet.code: the code is ${17 * 1024} bytes, over the 16 KB limit; keeping the current value`,
    );
  });

  it('read numbers as people write them, and nothing else', () => {
    for (const [raw, value] of [
      [' 3 ', 3],
      ['+4', 4],
      ['5.', 5],
      ['.5e1', 5],
      ['2E0', 2],
      ['1e-0', 1],
      ['7.0', 7],
      ['10.', 10],
    ] as const)
      expect(coerce(octaves, raw), raw).toEqual({ ok: true, value });
    for (const raw of ['.', 'e3', '3e', '3e+', '1..2', '- 3', '3 4', '.e1', 'x3'])
      expect(coerce(octaves, raw).ok, raw).toBe(false);
    expect(coerce(spec('planet.persistence'), '.25')).toEqual({ ok: true, value: 0.25 });
  });

  it('read every word for on and off, in any case, and numbers 1 and 0', () => {
    const w = spec('view.wireframe');
    for (const raw of ['', 'true', '1', 'on', 'yes', ' YES ', 'On', 1, true])
      expect(coerce(w, raw), String(raw)).toEqual({ ok: true, value: true });
    for (const raw of ['false', '0', 'off', 'no', 'NO ', 'Off', 0, false])
      expect(coerce(w, raw), String(raw)).toEqual({ ok: true, value: false });
    for (const raw of [null, {}, [], 'y', 'none']) expect(coerce(w, raw).ok, String(raw)).toBe(false);
    expect(coerce(spec('planet.palette'), ' Lunar ')).toEqual({ ok: true, value: 'lunar' });
  });
});

describe("ParamStore's answers", () => {
  it('reads any value by path, and names what it refuses', () => {
    const store = new ParamStore();
    expect(store.get('planet.octaves')).toBe(6);
    expect(store.get('view.mode')).toBe('scene');
    expect(store.get('no.such')).toBeUndefined();
    expect(store.set('no.such', 1)).toEqual({ ok: false, changed: false, warning: 'unknown parameter "no.such"' });
    expect(store.set(42 as unknown as string, 1).warning).toBe('unknown parameter "42"');
    expect(store.set('planet.octaves', 'abc')).toEqual({
      ok: false,
      changed: false,
      warning: 'planet.octaves: "abc" is not a number; keeping the current value',
    });
    expect(store.set('planet.octaves', 4)).toEqual({ ok: true, changed: true, warning: undefined });
    expect(store.set('planet.octaves', 40)).toEqual({
      ok: true,
      changed: true,
      warning: 'planet.octaves: 40 is outside [1, 10]; clamped to 10',
    });
  });

  it('asks a guard before a change, and a guard stops when its owner lets go, not when another does', () => {
    const store = new ParamStore();
    const refuse = (v: unknown) => (v === 3 ? 'three is refused' : null);
    const off = store.guard('planet.octaves', refuse);
    expect(store.set('planet.octaves', 3)).toEqual({
      ok: false,
      changed: false,
      warning: 'planet.octaves: three is refused; keeping the current value',
    });
    expect(store.get('planet.octaves')).toBe(6);
    expect(store.set('planet.octaves', 4).ok).toBe(true);
    // A second guard replaces the first; the first's release leaves it.
    const other = store.guard('planet.octaves', (v) => (v === 5 ? 'five is refused' : null));
    off();
    expect(store.set('planet.octaves', 5).ok).toBe(false);
    expect(store.set('planet.octaves', 3).ok).toBe(true);
    other();
    expect(store.set('planet.octaves', 5).ok).toBe(true);
    // A bad value in assign falls back to the default even where the value before was not it.
    store.assign({ 'planet.octaves': 'lots' });
    expect(store.get('planet.octaves')).toBe(6);
  });

  it("gives each group's code paths as defines, and a bound material recompiles on a change", () => {
    const store = new ParamStore();
    const defines = store.defines('planet');
    const names = SCHEMA.filter((s) => groupOf(s) === 'planet' && s.define).map((s) => s.define!);
    expect(Object.keys(defines).sort()).toEqual([...names].sort());
    expect(names.length).toBeGreaterThan(4);
    for (const n of names) expect(n).toMatch(/^[A-Z][A-Z0-9_]+$/);
    const material = { defines: { ...defines } as Record<string, unknown>, needsUpdate: false };
    store.bindDefines('planet', material);
    store.set('planet.basis', 'worley');
    expect(material.needsUpdate).toBe(true);
    expect(material.defines[spec('planet.basis').define!]).toBe(3);
    expect(store.defines('planet')[spec('planet.basis').define!]).toBe(3);
  });
});
