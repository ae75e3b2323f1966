import { describe, expect, test } from 'vitest';
import {
  blockEnergyShare,
  clippedShare,
  gridFigure,
  edgeWidth,
  lightRatios,
  meanAbsDifference,
  opacityMask,
  rightOverLeft,
  rimOverCore,
  silhouetteChange,
} from '../../scripts/cloud-metrics.mjs';

const W = 64,
  H = 48;
/** A grey picture from a function of the pixel: (x, y) → [luma 0–255, alpha 0–1]. */
function picture(f: (x: number, y: number) => [number, number]): { width: number; height: number; data: Uint8Array } {
  const data = new Uint8Array(W * H * 4);
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const [l, a] = f(x, y);
      data.set([l, l, l, Math.round(a * 255)], (y * W + x) * 4);
    }
  }
  return { width: W, height: H, data };
}
const black = picture(() => [0, 1]);
const disc =
  (r: number, cx = 32) =>
  (x: number, y: number) =>
    Math.hypot(x - cx, y - 24) - r;

describe('cloud metrics', () => {
  test('silhouette change is 1 − IoU: 0 for the same mask, 1 for disjoint ones, 1/2 for a mask against its half', () => {
    const a = Uint8Array.from([1, 1, 0, 0]),
      b = Uint8Array.from([0, 0, 1, 1]),
      half = Uint8Array.from([1, 0, 0, 0]);
    expect(silhouetteChange(a, a)).toBe(0);
    expect(silhouetteChange(a, b)).toBe(1);
    expect(silhouetteChange(a, half)).toBe(0.5);
  });

  test('the opacity mask counts a pixel past the level only', () => {
    const faint = picture(() => [25, 1]),
      seen = picture(() => [26, 1]);
    expect(opacityMask(faint, black, 25).every((m) => m === 0)).toBe(true);
    expect(opacityMask(seen, black, 25).every((m) => m === 1)).toBe(true);
  });

  test('edge width: a hard-edged disc reaches its brightness on its edge, a disc that ramps up over 8 px takes 7', () => {
    const hard = picture((x, y) => [disc(18)(x, y) <= 0 ? 200 : 0, 1]);
    const soft = picture((x, y) => [Math.round(200 * Math.min(1, Math.max(0, -disc(20)(x, y) / 8))), 1]);
    expect(edgeWidth(hard, black, opacityMask(hard, black, 25)).px).toBe(1);
    const w = edgeWidth(soft, black, opacityMask(soft, black, 25)).px;
    expect(w).toBeGreaterThanOrEqual(5);
    expect(w).toBeLessThanOrEqual(7);
    // Over a grey background it measures what the cloud adds: a 10 px ramp reaches 80% at 9 px in.
    const grey = picture(() => [60, 1]);
    const ramp = picture((x, y) => [Math.round(60 + 150 * Math.min(1, Math.max(0, -disc(22)(x, y) / 10))), 1]);
    expect(edgeWidth(ramp, grey, opacityMask(ramp, grey, 25)).px).toBe(6);
  });

  test('light ratios: a disc lit from the left has a bright and a dark third; one lit from the top has bright tops', () => {
    const side = picture((x, y) => (disc(20)(x, y) <= 0 ? [x < 28 ? 180 : x < 36 ? 120 : 60, 1] : [0, 0]));
    const top = picture((x, y) => (disc(20)(x, y) <= 0 ? [y < 18 ? 150 : y < 30 ? 100 : 50, 1] : [0, 0]));
    expect(lightRatios(side).litOverShaded).toBeCloseTo(3, 5);
    expect(lightRatios(top).topOverBase).toBeCloseTo(3, 5);
    expect(lightRatios(side).topOverBase).toBeCloseTo(1, 5);
    // Thin pixels (alpha under 0.9) and a lone outlier leave the thirds' medians as they are.
    const rimmed = picture((x, y) => {
      const d = disc(20)(x, y);
      if (d > 0) return d < 2 ? [10, 0.5] : [0, 0];
      return [x === 20 && y === 24 ? 255 : x < 28 ? 180 : x < 36 ? 120 : 60, 1];
    });
    expect(lightRatios(rimmed).litOverShaded).toBeCloseTo(3, 5);
    expect(rightOverLeft(side)).toBeCloseTo(60 / 180, 5);
  });

  test('rim over core compares light per coverage: a thin rim twice as bright as the core, premultiplied, reads 2', () => {
    const lined = picture((x, y) => {
      const d = disc(20)(x, y);
      return d > 0 ? [0, 0] : d > -3 ? [Math.round(200 * 0.5), 0.5] : [100, 1];
    });
    expect(rimOverCore(lined).ratio).toBeCloseTo(2, 1);
  });

  test('clipped share counts only saturated pixels inside the mask', () => {
    const p = picture((x) => [x < 16 ? 255 : 200, 1]);
    const all = new Uint8Array(W * H).fill(1);
    expect(clippedShare(p, all)).toBeCloseTo(0.25, 5);
    expect(
      clippedShare(
        picture(() => [253, 1]),
        all,
      ),
    ).toBe(0);
    // Only inside the mask: its left half, of which half is clipped.
    const left = new Uint8Array(W * H).map((_, i) => (i % W < 32 ? 1 : 0));
    expect(clippedShare(p, left)).toBeCloseTo(0.5, 5);
  });

  test("mean absolute difference averages the channels' differences over the mask alone", () => {
    const a = picture((x) => [x < 32 ? 100 : 0, 1]),
      b = picture(() => [90, 1]);
    const left = new Uint8Array(W * H).map((_, i) => (i % W < 32 ? 1 : 0));
    expect(meanAbsDifference(a, b, left)).toBeCloseTo(10, 5);
    expect(meanAbsDifference(a, a, left)).toBe(0);
  });
});

describe('the mosaic figure', () => {
  const size = 96;
  const pic = (f: (x: number, y: number) => number) => {
    const data = new Uint8Array(size * size * 4);
    for (let y = 0; y < size; y++)
      for (let x = 0; x < size; x++) data.set([f(x, y), f(x, y), f(x, y), 255], (y * size + x) * 4);
    return { width: size, height: size, data };
  };
  const all = new Uint8Array(size * size).fill(1);
  // A deterministic hash, so the noise is the same every run.
  const hash = (x: number, y: number) => ((Math.imul((x * 73856093) ^ (y * 19349663), 83492791) >>> 0) % 1000) / 1000;
  const base = pic((x, y) => 100 + 40 * Math.sin(x / 9) * Math.cos(y / 13));

  test('a difference that is a grid of 8-pixel blocks has most of its energy at their harmonics', () => {
    const blocks = pic((x, y) => 100 + 40 * Math.sin(x / 9) * Math.cos(y / 13) + (x % 8 === 3 && y % 8 === 5 ? 30 : 0));
    expect(blockEnergyShare(blocks, base, all, 8)).toBeGreaterThan(0.5);
  });

  test('noise, or a smooth change, has about the share of the spectrum those bins are', () => {
    const noisy = pic((x, y) => 100 + 40 * Math.sin(x / 9) * Math.cos(y / 13) + 20 * hash(x, y));
    const bins = 7 * (1 / 128 + 1 / 128);
    expect(blockEnergyShare(noisy, base, all, 8)).toBeLessThan(2 * bins);
    const smooth = pic((x, y) => 100 + 40 * Math.sin(x / 9) * Math.cos(y / 13) + 10 * Math.sin(x / 17));
    expect(blockEnergyShare(smooth, base, all, 8)).toBeLessThan(bins);
  });

  test('only the masked pixels count, and no mask gives no figure', () => {
    const half = Uint8Array.from(all, (_, i) => Number(i % size < size / 2));
    const rightBlocks = pic(
      (x, y) => 100 + 40 * Math.sin(x / 9) * Math.cos(y / 13) + (x >= size / 2 && x % 8 === 0 && y % 8 === 0 ? 30 : 0),
    );
    expect(blockEnergyShare(rightBlocks, base, half, 8)).toBe(0);
    expect(blockEnergyShare(base, base, new Uint8Array(size * size), 8)).toBeNull();
  });
});

describe('the grid figure', () => {
  const W = 160,
    H = 120;
  const pic = (f: (x: number, y: number) => number) => {
    const data = new Uint8Array(W * H * 4);
    for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) data.set([f(x, y), f(x, y), f(x, y), 255], (y * W + x) * 4);
    return { width: W, height: H, data };
  };
  const all = new Uint8Array(W * H).fill(1);
  const field = (x: number, y: number) =>
    120 + 50 * Math.sin(x / 7 + 1) * Math.cos(y / 11) + 20 * Math.sin((x + y) / 5);

  test('a smooth picture reads about 1 on both axes', () => {
    const g = gridFigure(pic(field), all, 8);
    // Every phase had its steps (a figure, not null); the largest phase over the median is at least 1 by its making.
    expect(g.x).not.toBeNull();
    expect(g.y).not.toBeNull();
    expect(g.x).toBeLessThan(1.1);
    expect(g.y).toBeLessThan(1.1);
  });

  test('the same field as 8-pixel blocks (each the value at its corner) reads far above it, on the axis the blocks step along', () => {
    const blocks = pic((x, y) => field(x - (x % 8), y - (y % 8)));
    const g = gridFigure(blocks, all, 8);
    expect(g.x).toBeGreaterThan(3);
    expect(g.y).toBeGreaterThan(3);
    // Blocks along x only: the rows step nowhere in particular.
    const columns = gridFigure(
      pic((x, y) => field(x - (x % 8), y)),
      all,
      8,
    );
    expect(columns.x).toBeGreaterThan(3);
    expect(columns.y).toBeLessThan(1.1);
  });

  test('a dot grid of fresh samples 8 px apart shows; the same dots at no period do not', () => {
    const dots = gridFigure(
      pic((x, y) => field(x, y) + (x % 8 === 3 && y % 8 === 5 ? 12 : 0)),
      all,
      8,
    );
    expect(dots.x).toBeGreaterThan(1.25);
    // One dot each 8×8 block, at a place of its own in each.
    const hash = (a: number, b: number) => (Math.imul((a * 73856093) ^ (b * 19349663), 83492791) >>> 0) % 64;
    const scattered = gridFigure(
      pic((x, y) => field(x, y) + (hash(x >> 3, y >> 3) === (x % 8) + 8 * (y % 8) ? 12 : 0)),
      all,
      8,
    );
    expect(scattered.x).toBeLessThan(1.15);
    expect(scattered.y).toBeLessThan(1.15);
  });

  test('only steps between masked pixels count, and too few in a phase give no figure', () => {
    // Blocks outside the mask's left half do not count.
    const half = Uint8Array.from(all, (_, i) => Number(i % W < W / 2));
    const rightBlocks = pic((x, y) => (x >= W / 2 ? field(x - (x % 8), y - (y % 8)) : field(x, y)));
    expect(gridFigure(rightBlocks, half, 8).x).toBeLessThan(1.1);
    const strip = Uint8Array.from(all, (_, i) => Number(i % W < 4 && Math.floor(i / W) < 4));
    expect(gridFigure(pic(field), strip, 8)).toEqual({ x: null, y: null });
    // Steps in one phase only, the others empty: no figure, however many steps that one has.
    const stripes = Uint8Array.from(all, (_, i) => Number((i % W) % 8 < 2));
    expect(gridFigure(pic(field), stripes, 8).x).toBeNull();
    // One row: each phase has 7 or 8 steps, under the default 32 but over a minimum of 4.
    const row = Uint8Array.from(all, (_, i) => Number(i < 64));
    expect(gridFigure(pic(field), row, 8).x).toBeNull();
    expect(gridFigure(pic(field), row, 8, 4).x).not.toBeNull();
  });
});
