// Where on the canvas the scene goes: clear of the panel and the analysis overlay.

/** A rectangle in CSS pixels from the canvas's top-left corner. */
export interface Rect {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

/**
 * The scene's extent around the orbit centre, in units of half the canvas height (what a
 * vertical field of view measures): x to the right, y down.
 */
export type Extent = Rect;

export interface Framing {
  /** Where the orbit centre (the planet's centre) is drawn, in CSS pixels. */
  x: number;
  y: number;
  /** Size of the scene relative to the plain, centred view; never above 1. */
  scale: number;
}

/** Room kept between the scene and a panel or the canvas edge. */
export const MARGIN = 12;
/** Below this share of the plain view's scale (a portrait screen's is under 1), the free space is too small to be worth it: let a panel overlap instead. */
const MIN_SCALE = 0.45;

const width = (r: Rect): number => r.right - r.left;
const height = (r: Rect): number => r.bottom - r.top;
const overlaps = (a: Rect, b: Rect): boolean =>
  a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;

/** The scene fitted and centred in `room`: its scale and the orbit centre's position. */
function fit(room: Rect, scene: Extent, h: number): Framing {
  const inner = {
    left: room.left + MARGIN,
    top: room.top + MARGIN,
    right: room.right - MARGIN,
    bottom: room.bottom - MARGIN,
  };
  const px = h / 2;
  const scale = Math.max(0, Math.min(1, width(inner) / (width(scene) * px), height(inner) / (height(scene) * px)));
  // Centre the scene's box, not the orbit centre, in the room.
  const x = (inner.left + inner.right) / 2 - ((scene.left + scene.right) / 2) * px * scale;
  const y = (inner.top + inner.bottom) / 2 - ((scene.top + scene.bottom) / 2) * px * scale;
  return { x, y, scale };
}

/**
 * The best framing for a `w`×`h` canvas with `obstacles` over it, the one that matters most
 * first. Of the rectangles that avoid every obstacle, the one the scene fits at the largest
 * scale; where that is too small to be worth it, the last obstacles are let overlap, one by one.
 */
export function frameScene(w: number, h: number, scene: Extent, obstacles: readonly Rect[]): Framing {
  const plain = fit({ left: 0, top: 0, right: w, bottom: h }, scene, h);
  for (let n = obstacles.length; n > 0; n--) {
    const f = clearOf(w, h, scene, obstacles.slice(0, n), MIN_SCALE * plain.scale);
    if (f) return f;
  }
  return plain;
}

/** The best framing that avoids all of `obstacles`, or null if none reaches `least`. Obstacles of no size (hidden panels) are ignored. */
function clearOf(w: number, h: number, scene: Extent, obstacles: readonly Rect[], least: number): Framing | null {
  const canvas = { left: 0, top: 0, right: w, bottom: h };
  const solid = obstacles.filter((o) => width(o) > 0 && height(o) > 0 && overlaps(o, canvas));
  const xs = [...new Set([0, w, ...solid.flatMap((o) => [o.left, o.right])])]
    .filter((x) => x >= 0 && x <= w)
    .sort((a, b) => a - b);
  const ys = [...new Set([0, h, ...solid.flatMap((o) => [o.top, o.bottom])])]
    .filter((y) => y >= 0 && y <= h)
    .sort((a, b) => a - b);
  let best: { framing: Framing; area: number } | null = null;
  for (const left of xs)
    for (const right of xs)
      for (const top of ys)
        for (const bottom of ys) {
          if (right <= left || bottom <= top) continue;
          const room = { left, top, right, bottom };
          if (solid.some((o) => overlaps(o, room))) continue;
          const framing = fit(room, scene, h);
          const area = width(room) * height(room);
          if (
            !best ||
            framing.scale > best.framing.scale + 1e-9 ||
            (Math.abs(framing.scale - best.framing.scale) <= 1e-9 && area > best.area)
          )
            best = { framing, area };
        }
  return best && best.framing.scale >= least ? best.framing : null;
}
