// Auto as the loop drives it (src/app/auto-driver.ts): GPU times are tagged by level and cycle, so
// a frame measured at one step never counts in another's window.
import { describe, expect, it } from 'vitest';
import { AutoDriver, stepTag, type FrameTimer } from '../../src/app/auto-driver';
import type { FrameSample } from '../../src/app/auto';
import type { GpuTime } from '../../src/gpu/timer';
import { ParamStore } from '../../src/model/store';

/** A GPU timer whose results come when the test says, as a real one's come frames late. */
function standInTimer() {
  const begun: string[] = [];
  let ready: GpuTime<string>[] = [];
  const timer: FrameTimer = {
    begin: (tag) => void begun.push(tag),
    end: () => {},
    poll: () => ready.splice(0),
    dispose: () => {},
  };
  return { timer, begun, arrive: (results: GpuTime<string>[]) => void (ready = results) };
}

/** A driver on the whole ladder (Quality and Reuse cycle on Auto), and the frames its Auto is told of. */
function driver() {
  const store = new ParamStore();
  store.set('cloud.quality', 'auto');
  store.set('cloud.cycle', 'auto');
  const gpu = standInTimer();
  const d = new AutoDriver(store, false, gpu.timer);
  const told: FrameSample[] = [];
  const auto = d.auto!;
  const observe = auto.observe.bind(auto);
  auto.observe = (frame, now) => (told.push({ ...frame }), observe(frame, now));
  return { d, gpu, told, auto, store };
}

describe('AutoDriver', () => {
  it('tags each frame with its level and cycle', () => {
    const { d, gpu } = driver();
    d.begin('high', 16);
    d.end();
    d.begin('high', 4);
    d.end();
    expect(gpu.begun).toEqual(['high/16', 'high/4']);
    expect(stepTag('medium', 1)).toBe('medium/1');
  });

  it("after High/16 → High/4, a late High/16 time does not count in High/4's window", () => {
    const { d, gpu, told, auto } = driver();
    auto.hold({ level: 'high', cycle: 4 });
    // The last High/16 frames' times arrive after the switch.
    gpu.arrive([
      { tag: 'high/16', ms: 25 },
      { tag: 'high/16', ms: 26 },
    ]);
    d.judge('high', 4, 16, 1000);
    expect(told.at(-1)).toEqual({ intervalMs: 16, gpuMs: null });
    gpu.arrive([{ tag: 'high/4', ms: 70 }]);
    d.judge('high', 4, 16, 1016);
    expect(told.at(-1)).toEqual({ intervalMs: 16, gpuMs: 70 });
    // A High/4 time stays the latest until the next High/4 one, whatever else arrives.
    gpu.arrive([{ tag: 'medium/4', ms: 30 }]);
    d.judge('high', 4, 16, 1032);
    expect(told.at(-1)).toEqual({ intervalMs: 16, gpuMs: 70 });
  });

  it('tells Auto nothing of a frame that did not follow another (no interval)', () => {
    const { d, gpu, told } = driver();
    gpu.arrive([{ tag: 'high/16', ms: 20 }]);
    expect(d.judge('high', 16, null, 0)).toBe(false);
    expect(told).toEqual([]);
    // The time it polled still counts for the next frame at that step.
    d.judge('high', 16, 16, 16);
    expect(told).toEqual([{ intervalMs: 16, gpuMs: 20 }]);
  });

  it('draws at the step Auto picks where a setting is Auto, at the chosen one where not, and starts Auto anew when they change', () => {
    const { d, gpu, store } = driver();
    expect(d.choice).toEqual({ level: 'high', cycle: 16 });
    // Both chosen: no Auto.
    store.set('cloud.quality', 'low');
    store.set('cloud.cycle', '4');
    d.remake();
    expect(d.auto).toBeNull();
    expect(d.choice).toEqual({ level: 'low', cycle: 4 });
    // A level chosen, its cycle on Auto: that level's cycles, from its first (the ladder has no High).
    store.set('cloud.quality', 'medium');
    store.set('cloud.cycle', 'auto');
    d.remake();
    expect(d.auto!.ladder.map((s) => `${s.level}/${s.cycle}`)).toEqual(['medium/16', 'medium/4', 'medium/1']);
    expect(d.choice).toEqual({ level: 'medium', cycle: 16 });
    // The quality on Auto, the cycle chosen: High at that cycle.
    store.set('cloud.quality', 'auto');
    store.set('cloud.cycle', '4');
    d.remake();
    expect(d.choice).toEqual({ level: 'high', cycle: 4 });
    // A window of frames too slow for the budget moves Auto down a step: judge says so.
    let moved = false;
    for (let i = 0; i < 12; i++) {
      gpu.arrive([{ tag: 'high/4', ms: 100 }]);
      moved = d.judge('high', 4, 16, 16 * (i + 1)) || moved;
    }
    expect(moved).toBe(true);
    expect(d.choice).toEqual({ level: 'medium', cycle: 4 });
  });
});
