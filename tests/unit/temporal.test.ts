import { describe, expect, it } from 'vitest';
import { clipExpansion } from '../../src/cloud/temporal';

describe('the history clamp by frame interval', () => {
  it('is widened by half at 60 frames a second and faster (and with time standing still), not at all from 30', () => {
    for (const s of [0, 1 / 120, 1 / 60]) expect(clipExpansion(s)).toBeCloseTo(0.5, 12);
    for (const s of [1 / 30, 0.1, 0.3, 5]) expect(clipExpansion(s)).toBe(0);
    // Backwards in time (a sequence that starts over) is a step as long.
    expect(clipExpansion(-1 / 30)).toBe(0);
    // An unknown interval (the first frame) gets the plain clamp.
    expect(clipExpansion(Number.NaN)).toBe(0);
  });

  it('narrows steadily between', () => {
    const at = [1 / 60, 1 / 50, 1 / 45, 1 / 40, 1 / 35, 1 / 30].map(clipExpansion);
    for (let i = 1; i < at.length; i++) expect(at[i]!).toBeLessThan(at[i - 1]!);
    expect(clipExpansion(0.025)).toBeCloseTo(0.5 * (1 - (0.025 - 1 / 60) / (1 / 30 - 1 / 60)), 12);
  });
});
