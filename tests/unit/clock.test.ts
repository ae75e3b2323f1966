import { describe, expect, it } from 'vitest';
import { SPIN_RATE, spinRate } from '../../src/model/clock';

describe('the clock', () => {
  it('spins at its rate without a loop, and a whole number of turns a loop with one', () => {
    expect(spinRate(0)).toBe(SPIN_RATE);
    for (const loop of [2, 10, 52.4, 60, 120]) {
      const turns = (spinRate(loop) * loop) / (2 * Math.PI);
      expect(turns).toBeCloseTo(Math.round(turns), 12);
      expect(turns).toBeGreaterThanOrEqual(1);
    }
    // The nearest whole number: 120 s at 0.12 rad/s is 2.29 turns, so 2.
    expect((spinRate(120) * 120) / (2 * Math.PI)).toBeCloseTo(2, 12);
  });
});
