import { describe, expect, it } from 'vitest';
import { SPEC_BY_PATH, coerce } from '../../src/model/params';
import { STEPS, findStep } from '../../src/model/steps';

describe('the lecture steps', () => {
  it('walk the lecture in order, each name unique', () => {
    const names = STEPS.map((s) => s.name);
    expect(new Set(names).size).toBe(names.length);
    const order = [
      'White noise',
      'Value noise, linear',
      'Value noise, cosine',
      'Value noise, cubic',
      'Value noise, quintic',
      'Perlin noise',
      'fBm, 2 octaves',
      'fBm, 3 octaves',
      'fBm, 4 octaves',
      'fBm, 5 octaves',
      'fBm, 6 octaves',
      'Persistence',
      'Lacunarity',
      'Ridged',
      'Turbulence',
      'Domain warp',
      'Simplex',
      'Cellular',
      'Gabor',
    ];
    expect(names).toEqual(order);
  });

  it('set only valid values, and say something of their own', () => {
    for (const step of STEPS) {
      for (const [path, value] of Object.entries(step.values)) {
        const spec = SPEC_BY_PATH.get(path);
        expect(spec, `${step.name}: ${path}`).toBeDefined();
        const c = coerce(spec!, value);
        expect(c.ok && c.warning === undefined && c.value === value, `${step.name}: ${path} = ${String(value)}`).toBe(
          true,
        );
      }
      const sentences = step.text.split(/(?<=[.!?])\s+/).length;
      expect(sentences, step.name).toBeGreaterThanOrEqual(2);
      expect(sentences, step.name).toBeLessThanOrEqual(4);
    }
  });

  it('are found by name in any case', () => {
    expect(findStep('  pERLIN noise ')?.name).toBe('Perlin noise');
    expect(findStep('fbm, 6 octaves')?.name).toBe('fBm, 6 octaves');
    expect(findStep('curl noise')).toBeUndefined();
  });
});
