import { describe, expect, it } from 'vitest';
import { CYCLES, clipExpansion, correctionShare, freshness, strideOf } from '../../src/cloud/temporal';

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

describe('the samples\' change, by frame interval', () => {
  it('moves a stale history (1/30 s and slower, or an unknown interval) all the way, a fresh one not at all', () => {
    for (const s of [1 / 30, 0.1, 0.3, -0.1, Number.NaN]) expect(correctionShare(s)).toBe(1);
    for (const s of [0, 1 / 120, 1 / 60]) expect(correctionShare(s)).toBe(0);
  });

  it('takes over as the clamp narrows: both follow the history\'s freshness', () => {
    for (const s of [1 / 60, 1 / 50, 1 / 40, 0.025, 1 / 30]) {
      expect(correctionShare(s)).toBeCloseTo(1 - freshness(s), 12);
      expect(clipExpansion(s)).toBeCloseTo(0.5 * freshness(s), 12);
    }
    expect(correctionShare(0.025)).toBeCloseTo((0.025 - 1 / 60) / (1 / 30 - 1 / 60), 12);
  });
});

describe('the reuse cycles', () => {
  it('march one pixel of a 4×4, of a 2×2 block, or every pixel', () => {
    expect(CYCLES).toEqual([16, 4, 1]);
    expect(CYCLES.map(strideOf)).toEqual([4, 2, 1]);
  });
});
