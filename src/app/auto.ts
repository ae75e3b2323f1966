// Auto: the cloud's quality step picked from the frames' GPU times, climbing the ladder
// (src/model/quality.ts) while a step fits the frame budget and backing off when it does not.
import { LADDER, LEVELS, type Cycle, type Level, type Step } from '../model/quality';

/**
 * Each step's marched pixels a frame, in High with a cycle of 16's. Auto climbs to an Ultra step
 * only on the GPU timer's measured frames, when the frame scaled by the step's pixels over the
 * current's would still leave this share of the budget free.
 */
const marched = (s: Step): number => (LEVELS[s.level].scale / LEVELS.high.scale) ** 2 * (16 / s.cycle);
const ULTRA_ROOM = 0.5;
/** A frame may cost this much: 30 frames a second. */
export const BUDGET_MS = 33;
/** On a software renderer, which no level brings to 30 frames a second: 10. */
export const SOFTWARE_BUDGET_MS = 100;
const WINDOW = 12;
/** Intervals remembered to find the display's own frame interval (a few seconds' worth). */
const DISPLAY_WINDOW = 120;
/** The slowest display believed in: 30 Hz, with some jitter. Longer intervals are the machine's. */
const SLOWEST_DISPLAY_MS = 36;

/** One animation frame, as the loop saw it. */
export interface FrameSample {
  /** Time since the previous animation frame. */
  intervalMs: number;
  /** What the GPU spent on it, where EXT_disjoint_timer_query_webgl2 measures it. */
  gpuMs?: number | null;
}

const median = (xs: readonly number[]): number => [...xs].sort((a, b) => a - b)[xs.length >> 1]!;
const gpuTimes = (window: readonly FrameSample[]): number[] =>
  window.map((f) => f.gpuMs).filter((ms): ms is number => typeof ms === 'number' && Number.isFinite(ms));

/**
 * Judges each frame by the work it costs, not by how often the display asks for one: a 30 Hz
 * display (or a power-saving mode) spaces frames 33 ms apart however cheap they are.
 *
 * With GPU times, a window of frames is too slow when their median is over the budget, and has
 * headroom under 60% of it. Without them, the interval between frames is all there is: too slow
 * means frames miss the display's own interval (over 1.5 of it, and over the budget); headroom
 * means they come under 60% of the budget, or keep pace with a display that is itself no faster
 * than the budget, where only trying the next level can tell. An up-step that turns out too slow
 * is undone and not retried for twice as long as last time, so the level settles.
 */
export class AutoQuality {
  private step: number;
  private samples: FrameSample[] = [];
  private intervals: number[] = [];
  private cooldownMs = 2000;
  private lastChange = 0;
  private probing = false;

  /**
   * `software`: a software renderer, which is never given Ultra. `ladder`: the steps it moves
   * between (LADDER; a level chosen with the cycle on Auto: that level's steps).
   */
  constructor(
    start: Step = { level: 'high', cycle: 16 },
    readonly budgetMs = BUDGET_MS,
    private readonly software = false,
    readonly ladder: readonly Step[] = LADDER,
  ) {
    this.step = 0;
    this.hold(start);
  }

  get level(): Level {
    return this.ladder[this.step]!.level;
  }

  /** Stand at a step of the ladder (scripts/bench/auto-frames.mjs records each step's frames so). */
  hold(step: Step): void {
    const i = this.ladder.findIndex((s) => s.level === step.level && s.cycle === step.cycle);
    if (i < 0) throw new RangeError(`AutoQuality: ${step.level} with a cycle of ${step.cycle} is not on its ladder`);
    this.step = i;
    this.samples = [];
  }

  get cycle(): Cycle {
    return this.ladder[this.step]!.cycle;
  }

  /** The display's frame interval: the shortest interval seen lately (60 Hz until one is seen). */
  get displayMs(): number {
    const shortest = Math.min(...this.intervals);
    return shortest <= SLOWEST_DISPLAY_MS ? shortest : 1000 / 60;
  }

  /** Feed one frame; returns true when the step (level or cycle) changed. */
  observe(frame: FrameSample, now: number): boolean {
    if (Number.isFinite(frame.intervalMs) && frame.intervalMs > 0) {
      this.intervals.push(frame.intervalMs);
      if (this.intervals.length > DISPLAY_WINDOW) this.intervals.shift();
    }
    this.samples.push(frame);
    if (this.samples.length < WINDOW) return false;
    const window = this.samples;
    const verdict = this.judge(window);
    this.samples = [];
    const i = this.step;
    if (verdict === 'slow' && i > 0) {
      if (this.probing) this.cooldownMs = Math.min(this.cooldownMs * 2, 120_000);
      this.probing = false;
      return this.change(i - 1, now);
    }
    this.probing = false;
    if (
      verdict === 'headroom' &&
      i < this.ladder.length - 1 &&
      now - this.lastChange > this.cooldownMs &&
      this.mayClimb(this.ladder[i]!, this.ladder[i + 1]!, window)
    ) {
      this.probing = true;
      return this.change(i + 1, now);
    }
    return false;
  }

  /** Ultra only where the GPU timer measured the frames, and the step's pixels would fit with room to spare. */
  private mayClimb(from: Step, to: Step, window: readonly FrameSample[]): boolean {
    if (to.level !== 'ultra') return true;
    if (this.software) return false;
    const gpu = gpuTimes(window);
    return gpu.length * 2 > window.length && (median(gpu) * marched(to)) / marched(from) < this.budgetMs * ULTRA_ROOM;
  }

  private judge(window: readonly FrameSample[]): 'slow' | 'headroom' | 'fine' {
    const gpu = gpuTimes(window);
    if (gpu.length * 2 > window.length) {
      const cost = median(gpu);
      return cost > this.budgetMs ? 'slow' : cost < this.budgetMs * 0.6 ? 'headroom' : 'fine';
    }
    const interval = median(window.map((f) => f.intervalMs));
    const display = this.displayMs;
    if (interval > Math.max(this.budgetMs, display * 1.5)) return 'slow';
    if (interval < this.budgetMs * 0.6) return 'headroom';
    if (display >= this.budgetMs * 0.9 && interval <= display * 1.2) return 'headroom';
    return 'fine';
  }

  private change(step: number, now: number): boolean {
    this.step = step;
    this.lastChange = now;
    return true;
  }
}
