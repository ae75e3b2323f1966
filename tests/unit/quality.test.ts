import { describe, expect, it } from 'vitest';
import { AutoQuality, LEVELS, QUALITIES } from '../../src/quality';
import { SPEC_BY_PATH } from '../../src/params';

/** Feed `n` frames of `ms` each, 16 ms apart in wall time from `t0`; returns the levels seen. */
function run(auto: AutoQuality, ms: number, n: number, t0: { now: number }): string[] {
  const seen: string[] = [];
  for (let i = 0; i < n; i++) {
    t0.now += Math.max(ms, 16);
    if (auto.observe(ms, t0.now)) seen.push(auto.level);
  }
  return seen;
}

describe('quality levels', () => {
  it('are a schema parameter with Auto as the default', () => {
    const spec = SPEC_BY_PATH.get('cloud.quality')!;
    expect(spec.kind === 'enum' && spec.options).toEqual([...QUALITIES]);
    expect(spec.default).toBe('auto');
  });

  it('Reference is the plain march the issue fixes', () => {
    expect(LEVELS.reference).toEqual({ scale: 1, steps: 128, lightSteps: 8, lightOctaveDrop: 0, adaptive: false });
  });

  it('each faster level does less work than the one above it', () => {
    const cost = (l: (typeof LEVELS)['high']) => l.scale * l.scale * l.steps * (1 + l.lightSteps);
    expect(cost(LEVELS.high)).toBeLessThan(cost(LEVELS.reference));
    expect(cost(LEVELS.medium)).toBeLessThan(cost(LEVELS.high));
    expect(cost(LEVELS.low)).toBeLessThan(cost(LEVELS.medium));
  });
});

describe('AutoQuality', () => {
  it('steps down while frames stay above 33 ms, and no further than Low', () => {
    const auto = new AutoQuality('high');
    const clock = { now: 0 };
    expect(run(auto, 50, 11, clock)).toEqual([]); // one slow window is not yet full
    expect(run(auto, 50, 100, clock)).toEqual(['medium', 'low']);
    expect(auto.level).toBe('low');
  });

  it('does not react to a single slow frame', () => {
    const auto = new AutoQuality('high');
    const clock = { now: 0 };
    run(auto, 10, 5, clock);
    run(auto, 200, 1, clock);
    expect(run(auto, 10, 6, clock)).toEqual([]);
    expect(auto.level).toBe('high');
  });

  it('steps back up with headroom, and backs off after an up-step that was too slow', () => {
    const auto = new AutoQuality('low');
    const clock = { now: 0 };
    expect(run(auto, 8, 300, clock)).toEqual(['medium', 'high']);
    // Now suppose High is too slow here: it steps down, and waits twice as long to try again.
    const down = new AutoQuality('medium');
    const c2 = { now: 0 };
    run(down, 8, 12 * 17, c2); // whole windows; probes up to high
    expect(down.level).toBe('high');
    expect(run(down, 60, 12, c2)).toEqual(['medium']);
    const before = c2.now;
    const changes: number[] = [];
    for (let i = 0; i < 400; i++) {
      c2.now += 16;
      if (down.observe(down.level === 'high' ? 60 : 8, c2.now)) changes.push(c2.now - before);
    }
    // The retries come further and further apart: no steady flicker.
    const ups = changes.filter((_, i) => i % 2 === 0);
    for (let i = 1; i < ups.length; i++) expect(ups[i]! - ups[i - 1]!).toBeGreaterThan(3000);
    expect(changes.length).toBeLessThan(8);
  });
});
