// Auto driven by the loop: made for the Quality and Reuse cycle settings, fed each frame's
// interval and GPU time while frames run back to back, and asked which level and cycle to draw.
import type { Cycle } from '../cloud/temporal';
import type { GpuTime } from '../gpu/timer';
import { ladderFor, type CycleChoice, type Level, type Quality } from '../model/quality';
import type { ParamStore } from '../model/store';
import { AutoQuality, BUDGET_MS, SOFTWARE_BUDGET_MS } from './auto';

/** What Auto's driving needs of a GPU timer (src/gpu/timer.ts): frames tagged, and their times as they come. */
export interface FrameTimer {
  begin(tag: string): void;
  end(): void;
  poll(): GpuTime<string>[];
  dispose(): void;
}

/** A frame's tag: its level and its cycle, so a time measured at one step never counts for another. */
export const stepTag = (level: Level, cycle: Cycle): string => `${level}/${cycle}`;

export class AutoDriver {
  /** Picks the level and the cycle from the frame time, for the settings that are on Auto (null: none is). */
  auto: AutoQuality | null;
  private lastGpuMs: number | null = null;

  /**
   * `software`: a software renderer, which cannot reach 30 frames a second at any level.
   * `frameTimer` times the loop's frames on the GPU, each tagged with its step (stepTag).
   */
  constructor(
    private readonly store: ParamStore,
    private readonly software: boolean,
    private readonly frameTimer: FrameTimer,
  ) {
    this.auto = this.make();
  }

  /** The settings changed: Auto starts over on their ladder. */
  remake(): void {
    this.auto = this.make();
  }

  /** The level and the cycle to draw at: Auto's pick, or the ones chosen. */
  get choice(): { level: Level; cycle: Cycle } {
    const { quality, cycle } = this.store.params.cloud;
    return {
      level: quality === 'auto' ? this.auto!.level : (quality as Level),
      cycle: cycle !== 'auto' ? (Number(cycle) as Cycle) : (this.auto?.cycle ?? 16),
    };
  }

  /** Time the frame about to be drawn at `level` with `cycle`. */
  begin(level: Level, cycle: Cycle): void {
    this.frameTimer.begin(stepTag(level, cycle));
  }

  end(): void {
    this.frameTimer.end();
  }

  /**
   * Tell Auto of a frame drawn at `level` with `cycle`, `intervalMs` after the one before (null:
   * not back to back), judged by its GPU time where the browser measures it: the latest measured
   * at that step. True when Auto moved to another step.
   */
  judge(level: Level, cycle: Cycle, intervalMs: number | null, now: number): boolean {
    const tag = stepTag(level, cycle);
    for (const r of this.frameTimer.poll()) if (r.tag === tag) this.lastGpuMs = r.ms;
    if (intervalMs === null || !this.auto!.observe({ intervalMs, gpuMs: this.lastGpuMs }, now)) return false;
    this.lastGpuMs = null;
    return true;
  }

  dispose(): void {
    this.frameTimer.dispose();
  }

  /**
   * Auto for the Quality and Reuse cycle settings (null where neither is Auto, or Reference): its
   * ladder's first step at High (High with a cycle of 16 on the whole ladder), or a chosen level's 16.
   * A software renderer aims for 10 frames a second, and never climbs to Ultra.
   */
  private make(): AutoQuality | null {
    const { quality, cycle } = this.store.params.cloud;
    const ladder = ladderFor(quality as Quality, cycle as CycleChoice);
    if (!ladder) return null;
    return new AutoQuality(
      ladder.find((s) => s.level === 'high') ?? ladder[0]!,
      this.software ? SOFTWARE_BUDGET_MS : BUDGET_MS,
      this.software,
      ladder,
    );
  }
}
