// Cloud quality levels, and Auto, which picks one from the frame time.

export const QUALITIES = ['auto', 'low', 'medium', 'high', 'reference'] as const;
export type Quality = (typeof QUALITIES)[number];
export type Level = Exclude<Quality, 'auto'>;

export interface LevelSettings {
  /** Cloud pass resolution, as a fraction of the canvas's. */
  scale: number;
  /** Equal steps per ray through the box. */
  steps: number;
  lightSteps: number;
  /** Octaves the light march drops (it only shades, so detail there is barely seen). */
  lightOctaveDrop: number;
  /** Jitter, early exit at 1% transmittance, and skipping noise where it cannot reach. */
  adaptive: boolean;
}

export const LEVELS: Record<Level, LevelSettings> = {
  // The plain march every other level is judged against.
  reference: { scale: 1, steps: 128, lightSteps: 8, lightOctaveDrop: 0, adaptive: false },
  high: { scale: 0.5, steps: 64, lightSteps: 6, lightOctaveDrop: 1, adaptive: true },
  medium: { scale: 0.5, steps: 32, lightSteps: 4, lightOctaveDrop: 2, adaptive: true },
  low: { scale: 0.25, steps: 24, lightSteps: 3, lightOctaveDrop: 2, adaptive: true },
};

/** The levels Auto moves between, cheapest first. */
const LADDER: readonly Level[] = ['low', 'medium', 'high'];
const BUDGET_MS = 33;
const WINDOW = 12;

/**
 * Steps down when frames stay above 33 ms, and back up when there is headroom. An up-step that
 * turns out too slow is undone and not retried for twice as long as last time, so the level
 * settles instead of flickering between two.
 */
export class AutoQuality {
  level: Level;
  private samples: number[] = [];
  private cooldownMs = 2000;
  private lastChange = 0;
  private probing = false;

  constructor(start: Level = 'high') {
    this.level = start;
  }

  /** Feed one frame's time; returns true when the level changed. */
  observe(frameMs: number, now: number): boolean {
    this.samples.push(frameMs);
    if (this.samples.length < WINDOW) return false;
    const sorted = [...this.samples].sort((a, b) => a - b);
    const median = sorted[WINDOW >> 1]!;
    this.samples = [];
    const i = LADDER.indexOf(this.level);
    if (median > BUDGET_MS && i > 0) {
      if (this.probing) this.cooldownMs = Math.min(this.cooldownMs * 2, 120_000);
      this.probing = false;
      return this.change(LADDER[i - 1]!, now);
    }
    this.probing = false;
    if (median < BUDGET_MS * 0.6 && i < LADDER.length - 1 && now - this.lastChange > this.cooldownMs) {
      this.probing = true;
      return this.change(LADDER[i + 1]!, now);
    }
    return false;
  }

  private change(level: Level, now: number): boolean {
    this.level = level;
    this.lastChange = now;
    return true;
  }
}
