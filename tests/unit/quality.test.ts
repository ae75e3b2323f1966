import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { AutoQuality, BUDGET_MS, SOFTWARE_BUDGET_MS } from '../../src/app/auto';
import {
  CYCLE_CHOICES,
  CYCLES,
  LADDER,
  LEVELS,
  QUALITIES,
  ladderFor,
  marchesPlain,
  mayBake,
  type Level,
  type Step,
} from '../../src/model/quality';
import { SPEC_BY_PATH } from '../../src/model/params';

/**
 * Feed `n` frames that each cost `ms` on a display refreshing every `displayMs`: a frame takes
 * the next refresh after its work is done. With `gpu`, the GPU time is reported too.
 */
function run(
  auto: AutoQuality,
  ms: number,
  n: number,
  t0: { now: number },
  { displayMs = 1000 / 60, gpu = false } = {},
): string[] {
  const seen: string[] = [];
  for (let i = 0; i < n; i++) {
    const intervalMs = Math.max(1, Math.ceil(ms / displayMs - 1e-9)) * displayMs;
    t0.now += intervalMs;
    if (auto.observe({ intervalMs, gpuMs: gpu ? ms : null }, t0.now)) seen.push(auto.level);
  }
  return seen;
}

/** The levels at a cycle of 16: what Auto moved between before the cycle was its to pick, and what these tests were written for. */
const SIXTEEN = ladderFor('auto', '16')!;
const auto16 = (level: Level, budgetMs = BUDGET_MS, software = false): AutoQuality =>
  new AutoQuality({ level, cycle: 16 }, budgetMs, software, SIXTEEN);

describe('quality levels', () => {
  it('are a schema parameter with Auto as the default', () => {
    const spec = SPEC_BY_PATH.get('cloud.quality')!;
    expect(spec.kind === 'enum' && spec.options).toEqual([...QUALITIES]);
    expect(spec.default).toBe('auto');
  });

  it('Reference is the plain march the issue fixes, and the one level that draws it', () => {
    expect(LEVELS.reference).toEqual({
      scale: 1,
      steps: 128,
      lightSteps: 8,
      lightOctaveDrop: 0,
      adaptive: false,
      computed: true,
      plain: true,
    });
    expect(QUALITIES.filter(marchesPlain)).toEqual(['reference']);
  });

  it("Ultra draws the cloud at the canvas's resolution with its noise computed; Noise source applies to the half-resolution levels and Auto", () => {
    // Every field: its light rays keep every octave (High and below drop 2), and its march adapts its steps.
    expect(LEVELS.ultra).toEqual({
      scale: 1,
      steps: 96,
      lightSteps: 8,
      lightOctaveDrop: 0,
      adaptive: true,
      computed: true,
      plain: false,
    });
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
  it("on a software renderer's 100 ms budget holds a level whose frames take 85 ms, and leaves one that takes 120", () => {
    expect(SOFTWARE_BUDGET_MS).toBe(100);
    const t = { now: 0 };
    const holds = auto16('high', SOFTWARE_BUDGET_MS);
    expect(run(holds, 85, 240, t, { gpu: true })).toEqual([]);
    expect(run(holds, 85, 240, t)).toEqual([]);
    expect(holds.level).toBe('high');
    const slow = auto16('high', SOFTWARE_BUDGET_MS);
    expect(run(slow, 120, 12, t, { gpu: true })).toEqual(['medium']);
    // The same 85 ms frames are far over the 33 ms budget of a GPU.
    expect(run(auto16('high'), 85, 24, t, { gpu: true })).toEqual(['medium', 'low']);
  });

  it('steps down while frames stay above 33 ms, and no further than Low', () => {
    const auto = auto16('high');
    const clock = { now: 0 };
    expect(run(auto, 50, 11, clock)).toEqual([]); // one slow window is not yet full
    expect(run(auto, 50, 100, clock)).toEqual(['medium', 'low']);
    expect(auto.level).toBe('low');
  });

  it('does not react to a single slow frame', () => {
    const auto = auto16('high');
    const clock = { now: 0 };
    run(auto, 10, 5, clock);
    run(auto, 200, 1, clock);
    expect(run(auto, 10, 6, clock)).toEqual([]);
    expect(auto.level).toBe('high');
  });

  it('frames that cost 10 ms on a 30 Hz display keep Auto at High, with GPU times or without', () => {
    for (const gpu of [true, false]) {
      const auto = auto16('high');
      const clock = { now: 0 };
      expect(run(auto, 10, 600, clock, { displayMs: 1000 / 30, gpu }), `gpu ${gpu}`).toEqual([]);
      expect(auto.level).toBe('high');
      expect(auto.displayMs).toBeCloseTo(1000 / 30, 6);
    }
  });

  it('on a 30 Hz display, cheap frames climb from Low to High; frames that miss refreshes step down', () => {
    const up = auto16('low');
    expect(run(up, 10, 600, { now: 0 }, { displayMs: 1000 / 30 })).toEqual(['medium', 'high']);
    // 40 ms of work misses every other refresh: 67 ms apart.
    const down = auto16('high');
    expect(run(down, 40, 24, { now: 0 }, { displayMs: 1000 / 30 })).toEqual(['medium', 'low']);
    const gpuDown = auto16('high');
    expect(run(gpuDown, 40, 24, { now: 0 }, { displayMs: 1000 / 30, gpu: true })).toEqual(['medium', 'low']);
  });

  it('does not take a slow machine for a slow display', () => {
    // Every frame takes 100 ms of work: that is not a 10 Hz display with room to spare.
    const auto = auto16('low');
    expect(run(auto, 100, 600, { now: 0 })).toEqual([]);
  });

  it('believes the GPU time over the interval when it has it', () => {
    // A 60 Hz display, but something else (another tab, the compositor) spaces frames 50 ms apart.
    const auto = auto16('medium');
    const clock = { now: 0 };
    for (let i = 0; i < 240; i++) {
      clock.now += 50;
      auto.observe({ intervalMs: 50, gpuMs: 5 }, clock.now);
    }
    expect(auto.level).toBe('high');
  });

  it('steps back up with headroom, and backs off after an up-step that was too slow', () => {
    const auto = auto16('low');
    const clock = { now: 0 };
    expect(run(auto, 8, 300, clock)).toEqual(['medium', 'high']);
    // Now suppose High is too slow here: it steps down, and waits twice as long to try again.
    const down = auto16('medium');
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
    const auto = auto16('high');
    expect(run(auto, 2, 1200, { now: 0 })).toEqual([]);
    expect(auto.level).toBe('high');
  });

  it('climbs to Ultra only where most of a window was GPU-timed: 3 or 6 of 12 frames at 1 ms are not enough, 7 are', () => {
    /** `windows` windows of 12 frames at 60 Hz, the first `timed` of each with a GPU time of 1 ms. */
    const feed = (auto: AutoQuality, timed: number, windows: number): string[] => {
      const seen: string[] = [];
      for (let w = 0, now = 0; w < windows; w++)
        for (let i = 0; i < 12; i++) {
          now += 1000 / 60;
          if (auto.observe({ intervalMs: 1000 / 60, gpuMs: i < timed ? 1 : null }, now)) seen.push(auto.level);
        }
      return seen;
    };
    for (const timed of [3, 6]) {
      const few = auto16('high');
      expect(feed(few, timed, 20), `${timed} of 12`).toEqual([]);
      expect(few.level).toBe('high');
    }
    const most = auto16('high');
    expect(feed(most, 7, 20)).toEqual(['ultra']);
  });
});

type Recorded = { intervalMs: number; gpuMs: number | null };

/** Feed Auto `n` frames, each from the recording of the level it is at (in turn), as the loop would. */
function replay(
  auto: AutoQuality,
  frames: Partial<Record<Level, Recorded[]>>,
  n: number,
  clock = { now: 0 },
  log: Level[] = [],
): Level[] {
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
  const at = (ms: number): Recorded[] =>
    Array.from({ length: 24 }, (_, i) => ({ intervalMs: 1000 / 60, gpuMs: ms * (1 + 0.15 * Math.sin(i * 2.4)) }));
  return { low: at(1.2), medium: at(1.6), high: at(2.4), ultra: at(ultraMs), reference: at(40) };
}

describe('AutoQuality and Ultra, from frame times', () => {
  const recorded = JSON.parse(
    readFileSync(new URL('./fixtures/auto-frames-swiftshader.json', import.meta.url), 'utf8'),
  ) as { renderer: string; frames: Record<string, Recorded[]> };
  // The levels at a cycle of 16, as these tests were written for.
  const swiftshader = {
    renderer: recorded.renderer,
    frames: Object.fromEntries(
      (['low', 'medium', 'high', 'ultra'] as const).map((l) => [l, recorded.frames[`${l}/16`]!]),
    ) as Record<Level, Recorded[]>,
  };

  it('a GPU with room climbs from High to Ultra and stays there', () => {
    const auto = auto16('high', BUDGET_MS);
    const log = replay(auto, gpuFrames(8), 3000);
    expect(log).toEqual(['ultra']);
    expect(auto.level).toBe('ultra');
  });

  it('a GPU where Ultra would leave too little room stays at High', () => {
    // High at 5 ms: four times that is over half the 33 ms budget.
    const frames = { ...gpuFrames(8), high: gpuFrames(5).ultra };
    const auto = auto16('high', BUDGET_MS);
    expect(replay(auto, frames, 3000)).toEqual([]);
  });

  it('a GPU that slows down at Ultra steps back to High, and waits longer before it tries again', () => {
    const auto = auto16('high', BUDGET_MS);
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

  it("SwiftShader's recorded frames keep Auto at High or below, with the software flag or without it", () => {
    expect(swiftshader.renderer).toMatch(/swiftshader/i);
    for (const level of ['low', 'medium', 'high', 'ultra'] as const)
      expect(swiftshader.frames[level].length, level).toBeGreaterThan(8);
    for (const software of [true, false]) {
      const auto = auto16('high', SOFTWARE_BUDGET_MS, software);
      const log = replay(auto, swiftshader.frames, 1200);
      expect(
        log.filter((l) => l === 'ultra' || l === 'reference'),
        `software ${software}`,
      ).toEqual([]);
    }
  });

  it('the software flag alone keeps a fast software renderer from Ultra', () => {
    const auto = auto16('high', SOFTWARE_BUDGET_MS, true);
    expect(replay(auto, gpuFrames(8), 3000)).toEqual([]);
  });
});

/** Feed Auto `n` frames, each from the recording of the step (`level/cycle`) it is at, as the loop would. */
function replaySteps(auto: AutoQuality, frames: Record<string, Recorded[]>, n: number, clock = { now: 0 }): string[] {
  const log: string[] = [];
  const next: Record<string, number> = {};
  for (let i = 0; i < n; i++) {
    const key = `${auto.level}/${auto.cycle}`;
    const pool = frames[key];
    if (!pool?.length) throw new Error(`no recorded frames at ${key}`);
    const k = (next[key] = ((next[key] ?? -1) + 1) % pool.length);
    clock.now += pool[k]!.intervalMs;
    if (auto.observe(pool[k]!, clock.now)) log.push(`${auto.level}/${auto.cycle}`);
  }
  return log;
}

const key = (s: Step): string => `${s.level}/${s.cycle}`;

describe('AutoQuality and the reuse cycle', () => {
  const recorded = JSON.parse(
    readFileSync(new URL('./fixtures/auto-frames-swiftshader.json', import.meta.url), 'utf8'),
  ) as { frames: Record<string, Recorded[]> };
  const medianGpu = (k: string): number => {
    const ms = recorded.frames[k]!.map((f) => f.gpuMs!).sort((a, b) => a - b);
    return ms[ms.length >> 1]!;
  };

  it("moves over the whole ladder when both settings are Auto, over one level's cycles or one cycle's levels when the other is chosen", () => {
    expect(CYCLE_CHOICES).toEqual(['auto', '16', '4', '1']);
    expect(CYCLE_CHOICES.slice(1)).toEqual(CYCLES.map(String));
    expect(ladderFor('auto', 'auto')).toBe(LADDER);
    expect(LADDER.map(key)).toEqual(['low/16', 'medium/16', 'high/16', 'high/4', 'ultra/16', 'ultra/4', 'ultra/1']);
    expect(ladderFor('auto', '4')!.map(key)).toEqual(['low/4', 'medium/4', 'high/4', 'ultra/4']);
    expect(ladderFor('high', 'auto')!.map(key)).toEqual(['high/16', 'high/4', 'high/1']);
    // Both chosen, or Reference (which marches every pixel every frame): nothing to pick.
    expect(ladderFor('high', '16')).toBeNull();
    expect(ladderFor('reference', 'auto')).toBeNull();
    expect(() => new AutoQuality({ level: 'low', cycle: 4 })).toThrow(RangeError);
  });

  it("SwiftShader's recorded frames (640×360, planet on): from High with a cycle of 16 it settles on the dearest step that fits 100 ms, High with a cycle of 4", () => {
    // What fits, from the recording itself: every step up to High/4, and Ultra not.
    const fits = LADDER.filter((s) => recorded.frames[key(s)] && medianGpu(key(s)) < SOFTWARE_BUDGET_MS).map(key);
    expect(fits).toEqual(['low/16', 'medium/16', 'high/16', 'high/4']);
    for (const software of [true, false]) {
      const auto = new AutoQuality({ level: 'high', cycle: 16 }, SOFTWARE_BUDGET_MS, software);
      const log = replaySteps(auto, recorded.frames, 1200);
      expect(key(auto), `software ${software}`).toBe('high/4');
      // Ultra is not tried: the software flag forbids it, and without it High/4's GPU time is far over the room Ultra needs.
      expect(log).toEqual(['high/4']);
    }
  });

  it("the same frames with the cycle chosen as 16 keep it there, and with High chosen it picks High's cycle of 4", () => {
    const sixteen = new AutoQuality({ level: 'high', cycle: 16 }, SOFTWARE_BUDGET_MS, true, ladderFor('auto', '16')!);
    replaySteps(sixteen, recorded.frames, 1200);
    expect(sixteen.cycle).toBe(16);
    const high = new AutoQuality({ level: 'high', cycle: 16 }, SOFTWARE_BUDGET_MS, true, ladderFor('high', 'auto')!);
    // High with every pixel marched is not recorded: its frames are High/4's four times over.
    const frames = {
      ...recorded.frames,
      'high/1': recorded.frames['high/4']!.map((f) => ({ intervalMs: f.intervalMs * 4, gpuMs: f.gpuMs! * 4 })),
    };
    replaySteps(high, frames, 1200);
    expect(key(high)).toBe('high/4');
  });

  /** A GPU's frames, modelled (no GPU has recorded them yet): each step's GPU time its marched pixels' share of a frame, a little noisy. */
  const gpuSteps = (highMs: number): Record<string, Recorded[]> => {
    const at = (ms: number): Recorded[] =>
      Array.from({ length: 24 }, (_, i) => ({ intervalMs: 1000 / 60, gpuMs: ms * (1 + 0.15 * Math.sin(i * 2.4)) }));
    // A fixed part (planet, shadow map, resolve) and the march, which scales with the pixels marched.
    const cost = (marched: number) => highMs * (0.4 + 0.6 * marched);
    return {
      'low/16': at(cost(0.6)),
      'medium/16': at(cost(0.8)),
      'high/16': at(cost(1)),
      'high/4': at(cost(4)),
      'ultra/16': at(cost(6)),
      'ultra/4': at(cost(24)),
      'ultra/1': at(cost(96)),
    };
  };

  it("on a GPU's frame times it picks a shorter cycle: 4 where High takes 1 ms, every pixel where it takes 0.2", () => {
    const fast = new AutoQuality({ level: 'high', cycle: 16 }, BUDGET_MS);
    replaySteps(fast, gpuSteps(1), 3000);
    expect(key(fast)).toBe('ultra/4');
    const faster = new AutoQuality({ level: 'high', cycle: 16 }, BUDGET_MS);
    replaySteps(faster, gpuSteps(0.2), 3000);
    expect(key(faster)).toBe('ultra/1');
    // Where High's own frame takes 12 ms a cycle of 4 would not fit: it stays.
    const slow = new AutoQuality({ level: 'high', cycle: 16 }, BUDGET_MS);
    replaySteps(slow, gpuSteps(12), 3000);
    expect(key(slow)).toBe('high/16');
  });

  /** Each change of step over `seconds` of frames from `frames` (by step, in turn): its time in seconds, and the step. */
  const timedLog = (auto: AutoQuality, frames: Record<string, Recorded[]>, seconds: number): [number, string][] => {
    const log: [number, string][] = [];
    const clock = { now: 0 };
    while (clock.now < seconds * 1000) {
      const before = clock.now;
      const changed = replaySteps(auto, frames, 1, clock);
      if (changed.length > 0) log.push([Math.round(before / 100) / 10, changed[0]!]);
    }
    return log;
  };

  it('where High takes 12 ms a cycle of 4 would not fit: it tries High/4 at 2.0, 6.2, 14.6 and 30.8 s, each time for one window, and backs off twice as long each time', () => {
    const slow = new AutoQuality({ level: 'high', cycle: 16 }, BUDGET_MS);
    expect(timedLog(slow, gpuSteps(12), 50)).toEqual([
      [2, 'high/4'],
      [2.2, 'high/16'],
      [6.2, 'high/4'],
      [6.4, 'high/16'],
      [14.6, 'high/4'],
      [14.8, 'high/16'],
      [30.8, 'high/4'],
      [31, 'high/16'],
    ]);
  });

  it('GPU frames of 22 ms at High/16, two thirds of the budget, are fine: 3,000 of them change nothing', () => {
    const auto = new AutoQuality({ level: 'high', cycle: 16 }, BUDGET_MS);
    const frames = { 'high/16': [{ intervalMs: 1000 / 60, gpuMs: 22 }] };
    expect(replaySteps(auto, frames, 3000)).toEqual([]);
    expect(key(auto)).toBe('high/16');
  });

  it('an Ultra too slow at 45 ms is tried 9 times in 10 minutes: each failure doubles the wait, up to two minutes', () => {
    const auto = new AutoQuality({ level: 'high', cycle: 4 }, BUDGET_MS);
    const frames = {
      'high/4': [{ intervalMs: 1000 / 60, gpuMs: 4 }],
      'ultra/16': [{ intervalMs: 45, gpuMs: 45 }],
    };
    const log = timedLog(auto, frames, 600);
    const trials = log.filter(([, step]) => step === 'ultra/16').map(([t]) => t);
    expect(trials).toEqual([2, 6.5, 15.3, 31.8, 64.5, 129.1, 249.8, 370.4, 490.9]);
    // Each trial is one window of Ultra's frames, then back.
    expect(log.filter(([, step]) => step === 'high/4')).toHaveLength(trials.length);
    const gaps = trials.slice(1).map((t, i) => t - trials[i]!);
    expect(gaps.at(-1)).toBeGreaterThanOrEqual(120);
  });

  it('within Ultra a shorter cycle needs room too: from Ultra/4 at 15 ms, four times its pixels would not fit, and without GPU times nothing climbs', () => {
    const a = new AutoQuality({ level: 'ultra', cycle: 4 }, BUDGET_MS);
    expect(replaySteps(a, gpuSteps(1), 600)).toEqual([]);
    const b = new AutoQuality({ level: 'ultra', cycle: 16 });
    let now = 0;
    for (let i = 0; i < 1200; i++) {
      now += 1000 / 60;
      b.observe({ intervalMs: 1000 / 60, gpuMs: null }, now);
    }
    expect(key(b)).toBe('ultra/16');
    // One GPU time in a 12-frame window is not a measured window.
    const g = new AutoQuality({ level: 'high', cycle: 4 });
    let t = 0;
    for (let i = 0; i < 1200; i++) {
      t += 1000 / 60;
      g.observe({ intervalMs: 1000 / 60, gpuMs: i % 12 === 0 ? 1 : null }, t);
    }
    expect(key(g)).toBe('high/4');
  });

  it("Ultra chosen with the cycle on Auto moves over Ultra's cycles", () => {
    expect(ladderFor('ultra', 'auto')!.map(key)).toEqual(['ultra/16', 'ultra/4', 'ultra/1']);
  });

  it('the step it stands at is the one it reports: hold() moves it, and a step off its ladder is refused', () => {
    // hold() starts a fresh window: eleven slow frames before it do not count after it.
    const h = new AutoQuality({ level: 'high', cycle: 16 });
    for (let i = 0; i < 11; i++) h.observe({ intervalMs: 100, gpuMs: 100 }, 100 * (i + 1));
    h.hold({ level: 'high', cycle: 16 });
    expect(h.observe({ intervalMs: 100, gpuMs: 100 }, 1200)).toBe(false);
    const auto = new AutoQuality({ level: 'high', cycle: 16 });
    auto.hold({ level: 'ultra', cycle: 4 });
    expect([auto.level, auto.cycle]).toEqual(['ultra', 4]);
    expect(() => auto.hold({ level: 'low', cycle: 1 })).toThrow(RangeError);
  });
});
