// How scene time drives what moves: the planet's spin and the cloud's noise.

/** The planet's spin, in radians per second of scene time. */
export const SPIN_RATE = 0.12;
/** The cloud's noise time, in noise units per second of scene time. */
export const CLOUD_TIME_SCALE = 0.15;

/**
 * The spin's rate under a loop of `loop` seconds (0: none): the nearest whole number of turns a
 * loop, at least one, so the planet too is where it was when the loop comes round.
 */
export function spinRate(loop: number): number {
  if (!(loop > 0)) return SPIN_RATE;
  const turns = Math.max(1, Math.round((loop * SPIN_RATE) / (2 * Math.PI)));
  return (2 * Math.PI * turns) / loop;
}
