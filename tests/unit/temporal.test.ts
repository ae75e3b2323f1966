import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import {
  CYCLES,
  TemporalResolve,
  clipExpansion,
  correctionShare,
  freshness,
  strideOf,
  type Cycle,
} from '../../src/cloud/temporal';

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

describe("the samples' change, by frame interval", () => {
  it('moves a stale history (1/30 s and slower, or an unknown interval) all the way, a fresh one half way', () => {
    for (const s of [1 / 30, 0.1, 0.3, -0.1, Number.NaN]) expect(correctionShare(s)).toBe(1);
    for (const s of [0, 1 / 120, 1 / 60]) expect(correctionShare(s)).toBeCloseTo(0.5, 12);
  });

  it("takes over as the clamp narrows: both follow the history's freshness", () => {
    for (const s of [1 / 60, 1 / 50, 1 / 40, 0.025, 1 / 30]) {
      expect(correctionShare(s)).toBeCloseTo(1 - 0.5 * freshness(s), 12);
      expect(clipExpansion(s)).toBeCloseTo(0.5 * freshness(s), 12);
    }
    expect(correctionShare(0.025)).toBeCloseTo(0.5 + (0.5 * (0.025 - 1 / 60)) / (1 / 30 - 1 / 60), 12);
    // Linear, off the midpoint too.
    expect(freshness(1 / 50)).toBeCloseTo(0.8, 12);
  });
});

describe('the reuse cycles', () => {
  it('march one pixel of a 4×4, of a 2×2 block, or every pixel', () => {
    expect(CYCLES).toEqual([16, 4, 1]);
    expect(CYCLES.map(strideOf)).toEqual([4, 2, 1]);
  });

  it("a frame's plan steps through its cycle's length and starts it over when asked", () => {
    // plan() through a stand-in: it touches only the block, the step and the correction's size.
    const fake = {
      stride: { value: 1 },
      cycle: { value: 0 },
      blocks: new THREE.Vector2(),
      step: 0,
      correctionTarget: {
        width: 0,
        height: 0,
        setSize(w: number, h: number) {
          this.width = w;
          this.height = h;
        },
      },
    };
    const resolve = fake as unknown as TemporalResolve;
    const plan = (c: Cycle, partial = true): number => (
      TemporalResolve.prototype.plan.call(resolve, new THREE.Vector2(640, 360), c, partial), fake.cycle.value
    );
    expect(Array.from({ length: 8 }, () => plan(4))).toEqual([0, 1, 2, 3, 0, 1, 2, 3]);
    expect([
      fake.stride.value,
      fake.blocks.x,
      fake.blocks.y,
      fake.correctionTarget.width,
      fake.correctionTarget.height,
    ]).toEqual([2, 320, 180, 320, 180]);
    TemporalResolve.prototype.restartCycle.call(resolve);
    expect(Array.from({ length: 17 }, () => plan(16))).toEqual([...Array.from({ length: 16 }, (_, i) => i), 0]);
    expect([fake.stride.value, fake.blocks.x, fake.blocks.y]).toEqual([4, 160, 90]);
    // Every pixel: no step in a cycle, one block a pixel.
    expect(plan(1)).toBe(0);
    expect(plan(16, false)).toBe(0);
    expect([fake.stride.value, fake.blocks.x, fake.blocks.y]).toEqual([1, 640, 360]);
  });
});
