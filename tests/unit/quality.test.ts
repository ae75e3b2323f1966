import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { AutoQuality, BUDGET_MS, LEVELS, QUALITIES, SOFTWARE_BUDGET_MS, marchesPlain, mayBake, type Level } from '../../src/quality';
import { SPEC_BY_PATH } from '../../src/params';

/**
 * Feed `n` frames that each cost `ms` on a display refreshing every `displayMs`: a frame takes
 * the next refresh after its work is done. With `gpu`, the GPU time is reported too.
 */
function run(auto: AutoQuality, ms: number, n: number, t0: { now: number }, { displayMs = 1000 / 60, gpu = false } = {}): string[] {
  const seen: string[] = [];
  for (let i = 0; i < n; i++) {
    const intervalMs = Math.max(1, Math.ceil(ms / displayMs - 1e-9)) * displayMs;
    t0.now += intervalMs;
    if (auto.observe({ intervalMs, gpuMs: gpu ? ms : null }, t0.now)) seen.push(auto.level);
  }
  return seen;
}

describe('quality levels', () => {
  it('are a schema parameter with Auto as the default', () => {
    const spec = SPEC_BY_PATH.get('cloud.quality')!;
    expect(spec.kind === 'enum' && spec.options).toEqual([...QUALITIES]);
    expect(spec.default).toBe('auto');
  });

  it('Reference is the plain march the issue fixes, and the one level that draws it', () => {
    expect(LEVELS.reference).toEqual({ scale: 1, steps: 128, lightSteps: 8, lightOctaveDrop: 0, adaptive: false, computed: true, plain: true });
    expect(QUALITIES.filter(marchesPlain)).toEqual(['reference']);
  });

  it('Ultra draws the cloud at the canvas\'s resolution with its noise computed; Noise source applies to the half-resolution levels and Auto', () => {
    expect(LEVELS.ultra).toMatchObject({ scale: 1, computed: true, plain: false });
    for (const l of ['low', 'medium', 'high'] as const) expect(LEVELS[l].scale).toBe(0.5);
    expect(QUALITIES.filter(mayBake)).toEqual(['auto', 'low', 'medium', 'high']);
  });

  it('each faster level does less work than the one above it', () => {
    const cost = (l: (typeof LEVELS)['high']) => l.scale * l.scale * l.steps * (1 + l.lightSteps);
    expect(cost(LEVELS.ultra)).toBeLessThan(cost(LEVELS.reference));
    expect(cost(LEVELS.high)).toBeLessThan(cost(LEVELS.ultra));
    expect(cost(LEVELS.medium)).toBeLessThan(cost(LEVELS.high));
    expect(cost(LEVELS.low)).toBeLessThan(cost(LEVELS.medium));
  });
});

describe('AutoQuality', () => {
  it('on a software renderer\'s 100 ms budget holds a level whose frames take 85 ms, and leaves one that takes 120', () => {
    expect(SOFTWARE_BUDGET_MS).toBe(100);
    const t = { now: 0 };
    const holds = new AutoQuality('high', SOFTWARE_BUDGET_MS);
    expect(run(holds, 85, 240, t, { gpu: true })).toEqual([]);
    expect(run(holds, 85, 240, t)).toEqual([]);
    expect(holds.level).toBe('high');
    const slow = new AutoQuality('high', SOFTWARE_BUDGET_MS);
    expect(run(slow, 120, 12, t, { gpu: true })).toEqual(['medium']);
    // The same 85 ms frames are far over the 33 ms budget of a GPU.
    expect(run(new AutoQuality('high'), 85, 24, t, { gpu: true })).toEqual(['medium', 'low']);
  });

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

  it('frames that cost 10 ms on a 30 Hz display keep Auto at High, with GPU times or without', () => {
    for (const gpu of [true, false]) {
      const auto = new AutoQuality('high');
      const clock = { now: 0 };
      expect(run(auto, 10, 600, clock, { displayMs: 1000 / 30, gpu }), `gpu ${gpu}`).toEqual([]);
      expect(auto.level).toBe('high');
      expect(auto.displayMs).toBeCloseTo(1000 / 30, 6);
    }
  });

  it('on a 30 Hz display, cheap frames climb from Low to High; frames that miss refreshes step down', () => {
    const up = new AutoQuality('low');
    expect(run(up, 10, 600, { now: 0 }, { displayMs: 1000 / 30 })).toEqual(['medium', 'high']);
    // 40 ms of work misses every other refresh: 67 ms apart.
    const down = new AutoQuality('high');
    expect(run(down, 40, 24, { now: 0 }, { displayMs: 1000 / 30 })).toEqual(['medium', 'low']);
    const gpuDown = new AutoQuality('high');
    expect(run(gpuDown, 40, 24, { now: 0 }, { displayMs: 1000 / 30, gpu: true })).toEqual(['medium', 'low']);
  });

  it('does not take a slow machine for a slow display', () => {
    // Every frame takes 100 ms of work: that is not a 10 Hz display with room to spare.
    const auto = new AutoQuality('low');
    expect(run(auto, 100, 600, { now: 0 })).toEqual([]);
  });

  it('believes the GPU time over the interval when it has it', () => {
    // A 60 Hz display, but something else (another tab, the compositor) spaces frames 50 ms apart.
    const auto = new AutoQuality('medium');
    const clock = { now: 0 };
    for (let i = 0; i < 240; i++) {
      clock.now += 50;
      auto.observe({ intervalMs: 50, gpuMs: 5 }, clock.now);
    }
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
      const ms = down.level === 'high' ? 60 : 8;
      const intervalMs = Math.ceil(ms / (1000 / 60)) * (1000 / 60);
      c2.now += intervalMs;
      if (down.observe({ intervalMs }, c2.now)) changes.push(c2.now - before);
    }
    // The retries come further and further apart: no steady flicker.
    const ups = changes.filter((_, i) => i % 2 === 0);
    for (let i = 1; i < ups.length; i++) expect(ups[i]! - ups[i - 1]!).toBeGreaterThan(3000);
    expect(changes.length).toBeLessThan(8);
  });

  it('climbs to Ultra only on measured GPU times: not on intervals alone, however short', () => {
    const auto = new AutoQuality('high');
    expect(run(auto, 2, 1200, { now: 0 })).toEqual([]);
    expect(auto.level).toBe('high');
  });
});

type Recorded = { intervalMs: number; gpuMs: number | null };

/** Feed Auto `n` frames, each from the recording of the level it is at (in turn), as the loop would. */
function replay(auto: AutoQuality, frames: Partial<Record<Level, Recorded[]>>, n: number, clock = { now: 0 }, log: Level[] = []): Level[] {
  const next: Partial<Record<Level, number>> = {};
  for (let i = 0; i < n; i++) {
    const pool = frames[auto.level];
    if (!pool?.length) throw new Error(`no recorded frames at ${auto.level}`);
    const k = (next[auto.level] = ((next[auto.level] ?? -1) + 1) % pool.length);
    clock.now += pool[k]!.intervalMs;
    if (auto.observe(pool[k]!, clock.now)) log.push(auto.level);
  }
  return log;
}

/**
 * A GPU's frames, modelled (no GPU machine has recorded them yet; scripts/bench/auto-frames.mjs
 * --gpu records them): a 60 Hz display, GPU times a little noisy around each level's cost.
 */
function gpuFrames(ultraMs: number): Record<Level, Recorded[]> {
  const at = (ms: number): Recorded[] => Array.from({ length: 24 }, (_, i) => ({ intervalMs: 1000 / 60, gpuMs: ms * (1 + 0.15 * Math.sin(i * 2.4)) }));
  return { low: at(1.2), medium: at(1.6), high: at(2.4), ultra: at(ultraMs), reference: at(40) };
}

describe('AutoQuality and Ultra, from frame times', () => {
  const swiftshader = JSON.parse(readFileSync(new URL('./fixtures/auto-frames-swiftshader.json', import.meta.url), 'utf8')) as { renderer: string; frames: Record<Level, Recorded[]> };

  it('a GPU with room climbs from High to Ultra and stays there', () => {
    const auto = new AutoQuality('high', BUDGET_MS);
    const log = replay(auto, gpuFrames(8), 3000);
    expect(log).toEqual(['ultra']);
    expect(auto.level).toBe('ultra');
  });

  it('a GPU where Ultra would leave too little room stays at High', () => {
    // High at 5 ms: four times that is over half the 33 ms budget.
    const frames = { ...gpuFrames(8), high: gpuFrames(5).ultra };
    const auto = new AutoQuality('high', BUDGET_MS);
    expect(replay(auto, frames, 3000)).toEqual([]);
  });

  it('a GPU that slows down at Ultra steps back to High, and waits longer before it tries again', () => {
    const auto = new AutoQuality('high', BUDGET_MS);
    const clock = { now: 0 };
    expect(replay(auto, gpuFrames(8), 600, clock)).toEqual(['ultra']);
    // Something else takes the GPU: Ultra's frames now cost 45 ms, over the budget.
    const log: Level[] = [];
    replay(auto, gpuFrames(45), 24, clock, log);
    expect(log).toEqual(['high']);
    // The next try comes only after the cooldown, and is undone again while Ultra stays slow.
    const tries: number[] = [];
    for (let i = 0; i < 40; i++) {
      const before = auto.level;
      replay(auto, gpuFrames(45), 60, clock);
      if (before === 'high' && auto.level !== 'high') tries.push(clock.now);
    }
    expect(tries.length).toBeLessThan(6);
  });

  it('SwiftShader\'s recorded frames keep Auto at High or below, with the software flag or without it', () => {
    expect(swiftshader.renderer).toMatch(/swiftshader/i);
    for (const level of ['low', 'medium', 'high', 'ultra'] as const) expect(swiftshader.frames[level].length, level).toBeGreaterThan(8);
    for (const software of [true, false]) {
      const auto = new AutoQuality('high', SOFTWARE_BUDGET_MS, software);
      const log = replay(auto, swiftshader.frames, 1200);
      expect(log.filter((l) => l === 'ultra' || l === 'reference'), `software ${software}`).toEqual([]);
    }
  });

  it('the software flag alone keeps a fast software renderer from Ultra', () => {
    const auto = new AutoQuality('high', SOFTWARE_BUDGET_MS, true);
    expect(replay(auto, gpuFrames(8), 3000)).toEqual([]);
  });
});
