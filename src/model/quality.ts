// The cloud's quality levels and reuse cycles as data, and the ladder Auto (src/app/auto.ts) climbs.

export const QUALITIES = ['auto', 'low', 'medium', 'high', 'ultra', 'reference'] as const;
/** The reuse cycle's setting: Auto's pick, or frames to march every pixel once (src/cloud/temporal.ts). */
export const CYCLE_CHOICES = ['auto', '16', '4', '1'] as const;
export type CycleChoice = (typeof CYCLE_CHOICES)[number];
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
  /** Reads the noise as it is computed, whatever Noise source says (not the baked texture). */
  computed: boolean;
  /**
   * Marches every pixel of every frame with computed noise, no temporal reuse: the plain march
   * every other level is judged against.
   */
  plain: boolean;
}

export const LEVELS: Record<Level, LevelSettings> = {
  // The plain march every other level is judged against.
  reference: { scale: 1, steps: 128, lightSteps: 8, lightOctaveDrop: 0, adaptive: false, computed: true, plain: true },
  // The cloud at the canvas's resolution, its noise computed and its light marched as Reference's
  // (the light's octaves and steps are most of what the other levels' stills lose to it): for a
  // GPU, where Auto finds the room (AutoQuality: never on a software renderer). Temporal reuse as for the others.
  ultra: { scale: 1, steps: 96, lightSteps: 8, lightOctaveDrop: 0, adaptive: true, computed: true, plain: false },
  // Half resolution for the next three: with temporal reuse a frame marches a sixteenth of it,
  // and the fixed passes (planet, shadow map, resolve) cost more than the steps a level saves.
  high: { scale: 0.5, steps: 64, lightSteps: 5, lightOctaveDrop: 2, adaptive: true, computed: false, plain: false },
  medium: { scale: 0.5, steps: 40, lightSteps: 4, lightOctaveDrop: 2, adaptive: true, computed: false, plain: false },
  low: { scale: 0.5, steps: 24, lightSteps: 3, lightOctaveDrop: 2, adaptive: true, computed: false, plain: false },
};

/** Whether a Quality setting draws the plain march (Reference): no temporal reuse, no baked noise. Auto never does. */
export const marchesPlain = (quality: Quality): boolean => quality !== 'auto' && LEVELS[quality].plain;
/** Whether a Quality setting may read the baked noise (Noise source applies): not Ultra or Reference, which compute it. */
export const mayBake = (quality: Quality): boolean => quality === 'auto' || !LEVELS[quality].computed;

/** Frames to march every pixel once under temporal reuse (src/cloud/temporal.ts): one pixel in 16 (4×4 blocks), in 4 (2×2), or every pixel. */
export const CYCLES = [16, 4, 1] as const;
export type Cycle = (typeof CYCLES)[number];
/** A level and its reuse cycle: what Auto picks. */
export interface Step {
  readonly level: Level;
  readonly cycle: Cycle;
}

/**
 * The steps Auto moves between, cheapest first, each one's moving frame nearer Reference than the
 * one before's (the bench's motion table): a shorter cycle where the frame time allows it, Ultra
 * (its cloud at the canvas's resolution) past High with one pixel in 4.
 */
export const LADDER: readonly Step[] = [
  { level: 'low', cycle: 16 },
  { level: 'medium', cycle: 16 },
  { level: 'high', cycle: 16 },
  { level: 'high', cycle: 4 },
  { level: 'ultra', cycle: 16 },
  { level: 'ultra', cycle: 4 },
  { level: 'ultra', cycle: 1 },
];
/**
 * The steps Auto moves between for the Quality and Reuse cycle settings: the whole ladder when both
 * are Auto, one level's cycles or one cycle's levels when one is chosen; null when both are.
 */
export function ladderFor(quality: Quality, cycle: CycleChoice): readonly Step[] | null {
  if (quality === 'auto' && cycle === 'auto') return LADDER;
  if (quality === 'auto')
    return [...new Set(LADDER.map((s) => s.level))].map((level) => ({ level, cycle: Number(cycle) as Cycle }));
  if (cycle === 'auto' && !LEVELS[quality].plain) return CYCLES.map((c) => ({ level: quality, cycle: c }));
  return null;
}
