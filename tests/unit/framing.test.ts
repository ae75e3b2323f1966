import { describe, expect, it } from 'vitest';
import { MARGIN, frameScene, type Extent, type Rect } from '../../src/app/framing';

// About what camera.ts measures for the default view: the planet left of centre, the cloud right.
const SCENE: Extent = { left: -0.85, right: 1.45, top: -0.85, bottom: 0.8 };

/** The scene's box on the canvas, in CSS px, under a framing. */
function box(w: number, h: number, obstacles: Rect[]): Rect & { scale: number } {
  const f = frameScene(w, h, SCENE, obstacles);
  const px = (h / 2) * f.scale;
  return {
    left: f.x + SCENE.left * px,
    right: f.x + SCENE.right * px,
    top: f.y + SCENE.top * px,
    bottom: f.y + SCENE.bottom * px,
    scale: f.scale,
  };
}
const clear = (a: Rect, b: Rect): boolean =>
  a.right <= b.left || b.right <= a.left || a.bottom <= b.top || b.bottom <= a.top;
const panel = (w: number, h: number): Rect => ({ left: w - 260, right: w - 15, top: 0, bottom: h });
const analysis = (h: number): Rect => ({ left: 8, right: 272, top: h - 258, bottom: h - 8 });

describe('framing the scene', () => {
  it('with nothing over the canvas, centres the scene at full size when it fits', () => {
    const b = box(1920, 1080, []);
    expect(b.scale).toBe(1);
    expect((b.left + b.right) / 2).toBeCloseTo(960, 6);
    expect((b.top + b.bottom) / 2).toBeCloseTo(540, 6);
  });

  for (const [w, h] of [
    [1280, 720],
    [1600, 900],
    [1920, 1080],
  ] as const) {
    it(`at ${w}×${h} keeps the scene clear of the panel and the analysis overlay, within the canvas`, () => {
      const b = box(w, h, [panel(w, h), analysis(h)]);
      expect(clear(b, panel(w, h))).toBe(true);
      expect(clear(b, analysis(h))).toBe(true);
      expect(b.left).toBeGreaterThanOrEqual(MARGIN - 1e-9);
      expect(b.top).toBeGreaterThanOrEqual(MARGIN - 1e-9);
      expect(b.bottom).toBeLessThanOrEqual(h - MARGIN + 1e-9);
      expect(b.scale).toBeGreaterThan(0.7);
    });
  }

  it('on a portrait phone, whose plain view is already under half size, keeps the scene above a half-screen sheet at that size', () => {
    const plain = box(390, 844, []);
    expect(plain.scale).toBeLessThan(0.45);
    const sheet = { left: 0, right: 390, top: 422, bottom: 844 };
    const b = box(390, 844, [sheet]);
    expect(clear(b, sheet)).toBe(true);
    expect(b.scale).toBeCloseTo(plain.scale, 6);
  });

  it('uses the room a closed panel gives back, and ignores a hidden one', () => {
    const open = box(1280, 720, [panel(1280, 720)]);
    const closed = box(1280, 720, [{ left: 1020, right: 1265, top: 0, bottom: 28 }]);
    expect((closed.left + closed.right) / 2).toBeGreaterThan((open.left + open.right) / 2);
    const hidden = box(1280, 720, [{ left: 0, right: 0, top: 0, bottom: 0 }]);
    expect(hidden).toEqual(box(1280, 720, []));
  });

  it('on a phone with the panel closed, fits the whole scene across the width, below the title bar', () => {
    const title: Rect = { left: 130, right: 375, top: 0, bottom: 36 };
    const b = box(390, 844, [title, { left: 8, right: 272, top: 812, bottom: 836 }]);
    expect(b.left).toBeGreaterThanOrEqual(MARGIN - 1e-9);
    expect(b.right).toBeLessThanOrEqual(390 - MARGIN + 1e-9);
    expect(clear(b, title)).toBe(true);
  });

  it('lets the least important overlay overlap when avoiding it would leave the scene tiny', () => {
    // 700×400: left of the panel there is room, but not also beside the analysis overlay.
    const b = box(700, 400, [panel(700, 400), analysis(400)]);
    expect(clear(b, panel(700, 400))).toBe(true);
    expect(clear(b, analysis(400))).toBe(false);
    expect(b.scale).toBeGreaterThan(0.8);
  });
});
