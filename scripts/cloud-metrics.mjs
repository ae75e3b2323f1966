// How the cloud looks, in numbers: the measures the bench reports and the e2e tests assert on.
// Pure functions of RGBA pictures ({ width, height, data }, top row first).
import FFT from 'fft.js';
import ssimModule from 'ssim.js';

const ssim = ssimModule.ssim ?? ssimModule.default ?? ssimModule;

/** Rec. 709 luma of pixel i, 0–255. */
export const luma = (p, i) => 0.2126 * p.data[i * 4] + 0.7152 * p.data[i * 4 + 1] + 0.0722 * p.data[i * 4 + 2];

const median = (xs) => {
  if (xs.length === 0) return NaN;
  const s = Float64Array.from(xs).sort();
  return s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

/** 1 where the frame with the cloud differs from the one without by more than `level` (0–255) in a channel. */
export function opacityMask(withCloud, without, level = 25) {
  const mask = new Uint8Array(withCloud.width * withCloud.height);
  for (let i = 0; i < mask.length; i++) {
    for (let c = 0; c < 3; c++) {
      if (Math.abs(withCloud.data[i * 4 + c] - without.data[i * 4 + c]) > level) {
        mask[i] = 1;
        break;
      }
    }
  }
  return mask;
}

export const count = (mask) => mask.reduce((n, m) => n + m, 0);

/** 1 − IoU of two masks: the share of their union that only one of them covers. */
export function silhouetteChange(a, b) {
  let both = 0,
    either = 0;
  for (let i = 0; i < a.length; i++) {
    both += a[i] & b[i];
    either += a[i] | b[i];
  }
  return either ? 1 - both / either : 0;
}

/**
 * Each masked pixel's distance, in whole pixels (chessboard metric), to the nearest pixel outside
 * the mask (the picture's border counts as outside): 1 on the silhouette's edge. 0 outside.
 */
export function edgeDistance(mask, width, height) {
  const d = new Int32Array(mask.length);
  let frontier = [];
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    const x = i % width,
      y = (i / width) | 0;
    let edge = x === 0 || y === 0 || x === width - 1 || y === height - 1;
    for (let dy = -1; dy <= 1 && !edge; dy++)
      for (let dx = -1; dx <= 1 && !edge; dx++) edge = !mask[i + dy * width + dx];
    if (edge) {
      d[i] = 1;
      frontier.push(i);
    }
  }
  for (let k = 2; frontier.length; k++) {
    const next = [];
    for (const i of frontier) {
      const x = i % width,
        y = (i / width) | 0;
      for (let dy = -1; dy <= 1; dy++) {
        for (let dx = -1; dx <= 1; dx++) {
          const j = (y + dy) * width + x + dx;
          if (mask[j] && d[j] === 0) {
            d[j] = k;
            next.push(j);
          }
        }
      }
    }
    frontier = next;
  }
  return d;
}

/**
 * How crisp the silhouette's edge is: the distance in from the edge (px) at which the median
 * brightness of the pixels at that distance first reaches `share` of the interior's (the pixels
 * `interior` px or more from the edge). Brightness is the luma the cloud adds to the frame.
 */
export function edgeWidth(withCloud, without, mask, { share = 0.8, interior = 12 } = {}) {
  const d = edgeDistance(mask, withCloud.width, withCloud.height);
  const added = (i) => luma(withCloud, i) - luma(without, i);
  const rings = [];
  const inner = [];
  for (let i = 0; i < mask.length; i++) {
    if (!d[i]) continue;
    if (d[i] >= interior) inner.push(added(i));
    else (rings[d[i]] ??= []).push(added(i));
  }
  const full = median(inner);
  for (let k = 1; k < interior; k++) if (rings[k] && median(rings[k]) >= share * full) return { px: k, interior: full };
  return { px: interior, interior: full };
}

/**
 * The cloud's own light, from its premultiplied march target (RGBA bytes, top row first): over the
 * opaque pixels (alpha ≥ `opaque`), the median luma of the brightest third against the darkest
 * third, and of the top third of the rows they span against the bottom third.
 */
export function lightRatios(cloud, opaque = 0.9) {
  const pixels = [];
  let top = Infinity,
    bottom = -Infinity;
  for (let i = 0; i < cloud.width * cloud.height; i++) {
    if (cloud.data[i * 4 + 3] < opaque * 255) continue;
    const y = (i / cloud.width) | 0;
    pixels.push({ y, l: luma(cloud, i) });
    top = Math.min(top, y);
    bottom = Math.max(bottom, y);
  }
  const byLight = pixels.map((p) => p.l).sort((a, b) => a - b);
  const third = Math.floor(byLight.length / 3);
  const span = bottom - top + 1;
  const tops = pixels.filter((p) => p.y < top + span / 3).map((p) => p.l);
  const bases = pixels.filter((p) => p.y >= bottom + 1 - span / 3).map((p) => p.l);
  return {
    opaquePixels: pixels.length,
    litOverShaded: median(byLight.slice(-third)) / median(byLight.slice(0, third)),
    topOverBase: median(tops) / median(bases),
  };
}

/**
 * Which side the light comes from: over the opaque pixels of the march target, the median luma of
 * those right of their median column against those left of it.
 */
export function rightOverLeft(cloud, opaque = 0.9) {
  const pixels = [];
  for (let i = 0; i < cloud.width * cloud.height; i++)
    if (cloud.data[i * 4 + 3] >= opaque * 255) pixels.push({ x: i % cloud.width, l: luma(cloud, i) });
  const mid = median(pixels.map((p) => p.x));
  return (
    median(pixels.filter((p) => p.x > mid).map((p) => p.l)) / median(pixels.filter((p) => p.x < mid).map((p) => p.l))
  );
}

/**
 * A silver lining: in the cloud's march target, the median luma of the thin rim (alpha from 0.1
 * to 0.6) against that of the thick core (alpha ≥ 0.98), each as light per unit of coverage.
 */
export function rimOverCore(cloud) {
  const rim = [],
    core = [];
  for (let i = 0; i < cloud.width * cloud.height; i++) {
    const a = cloud.data[i * 4 + 3] / 255;
    if (a >= 0.1 && a <= 0.6) rim.push(luma(cloud, i) / a);
    else if (a >= 0.98) core.push(luma(cloud, i));
  }
  return { rim: median(rim), core: median(core), ratio: median(rim) / median(core) };
}

/** Share of the masked pixels whose brightest channel is clipped (≥ 254). */
export function clippedShare(picture, mask) {
  let n = 0,
    clipped = 0;
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    n++;
    if (Math.max(picture.data[i * 4], picture.data[i * 4 + 1], picture.data[i * 4 + 2]) >= 254) clipped++;
  }
  return n ? clipped / n : 0;
}

/** The march target as it is read (bottom row first) turned into a picture, top row first. */
export function flipRows({ width, height, data }) {
  const src = Uint8Array.from(data),
    out = new Uint8Array(src.length);
  for (let y = 0; y < height; y++)
    out.set(src.subarray((height - 1 - y) * width * 4, (height - y) * width * 4), y * width * 4);
  return { width, height, data: out };
}

/** Mean absolute difference per channel (R, G, B), 0–255, of two pictures over the masked pixels. */
export function meanAbsDifference(a, b, mask) {
  let sum = 0,
    n = 0;
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    for (let c = 0; c < 3; c++) sum += Math.abs(a.data[i * 4 + c] - b.data[i * 4 + c]);
    n += 3;
  }
  return n ? sum / n : 0;
}

/** How many pixels of two same-sized pictures differ in any channel (R, G, B). */
export function differingPixels(a, b) {
  let n = 0;
  for (let i = 0; i < a.width * a.height; i++) {
    if (
      a.data[i * 4] !== b.data[i * 4] ||
      a.data[i * 4 + 1] !== b.data[i * 4 + 1] ||
      a.data[i * 4 + 2] !== b.data[i * 4 + 2]
    )
      n++;
  }
  return n;
}

/** The smallest power of two at least n. */
const pow2 = (n) => 2 ** Math.ceil(Math.log2(Math.max(2, n)));

/**
 * The mosaic figure: of the energy in the difference of two pictures (luma, over the masked
 * pixels' bounding box, the rest zero, its mean removed), the share at the harmonics of `period`
 * pixels, along either axis: where a grid of blocks that period apart (temporal reuse's, one
 * pixel of each marched a frame) puts it. A difference without such a grid has about the share of
 * the spectrum those bins are, (period − 1) (1/W + 1/H).
 */
export function blockEnergyShare(a, b, mask, period) {
  let x0 = Infinity,
    y0 = Infinity,
    x1 = -1,
    y1 = -1;
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    const x = i % a.width,
      y = Math.floor(i / a.width);
    x0 = Math.min(x0, x);
    x1 = Math.max(x1, x);
    y0 = Math.min(y0, y);
    y1 = Math.max(y1, y);
  }
  if (x1 < 0) return null;
  const w = pow2(x1 - x0 + 1),
    h = pow2(y1 - y0 + 1);
  if (w % period || h % period)
    throw new Error(`blockEnergyShare: a period of ${period} pixels does not divide ${w}×${h}`);
  const d = new Float64Array(w * h);
  let sum = 0,
    n = 0;
  for (let y = y0; y <= y1; y++)
    for (let x = x0; x <= x1; x++) {
      const i = y * a.width + x;
      if (!mask[i]) continue;
      const v = luma(a, i) - luma(b, i);
      d[(y - y0) * w + (x - x0)] = v;
      sum += v;
      n++;
    }
  const mean = sum / n;
  for (let y = y0; y <= y1; y++)
    for (let x = x0; x <= x1; x++) if (mask[y * a.width + x]) d[(y - y0) * w + (x - x0)] -= mean;
  // Rows, then columns.
  const re = new Float64Array(w * h),
    im = new Float64Array(w * h);
  const rowFft = new FFT(w),
    rowOut = rowFft.createComplexArray();
  for (let y = 0; y < h; y++) {
    rowFft.realTransform(rowOut, d.subarray(y * w, (y + 1) * w));
    rowFft.completeSpectrum(rowOut);
    for (let x = 0; x < w; x++) {
      re[y * w + x] = rowOut[2 * x];
      im[y * w + x] = rowOut[2 * x + 1];
    }
  }
  const colFft = new FFT(h),
    col = colFft.createComplexArray(),
    colOut = colFft.createComplexArray();
  let total = 0,
    harmonics = 0;
  for (let x = 0; x < w; x++) {
    for (let y = 0; y < h; y++) {
      col[2 * y] = re[y * w + x];
      col[2 * y + 1] = im[y * w + x];
    }
    colFft.transform(colOut, col);
    for (let y = 0; y < h; y++) {
      if (x === 0 && y === 0) continue;
      const p = colOut[2 * y] ** 2 + colOut[2 * y + 1] ** 2;
      total += p;
      if ((x !== 0 && x % (w / period) === 0) || (y !== 0 && y % (h / period) === 0)) harmonics += p;
    }
  }
  return total > 0 ? harmonics / total : 0;
}

/** Mean SSIM (the original, no downsampling) over the windows centred in the mask; null where it is empty. */
export function maskedSsim(a, b, mask) {
  const img = (p) => ({ data: new Uint8ClampedArray(p.data), width: p.width, height: p.height });
  const { ssim_map: map } = ssim(img(a), img(b), { ssim: 'original', downsample: false });
  const offX = (a.width - map.width) / 2,
    offY = (a.height - map.height) / 2;
  let sum = 0,
    n = 0;
  for (let y = 0; y < map.height; y++) {
    for (let x = 0; x < map.width; x++) {
      if (!mask[Math.round(y + offY) * a.width + Math.round(x + offX)]) continue;
      sum += map.data[y * map.width + x];
      n++;
    }
  }
  return n ? sum / n : null;
}

/**
 * The grid figure: inside the mask, the mean absolute luma step between neighbouring pixels (both
 * masked), for each phase of the step's position modulo `period` (x mod P for horizontal steps,
 * y mod P for vertical ones); the largest phase's mean over the median phase's, per axis. A
 * picture with no grid at that period reads about 1; blocks or dots `period` pixels apart read
 * more. Null on an axis with too few steps in some phase to judge (fewer than `minSteps`).
 */
export function gridFigure(picture, mask, period, minSteps = 32) {
  const { width, height } = picture;
  const axis = (dx, dy) => {
    const sum = new Float64Array(period),
      n = new Float64Array(period);
    for (let y = 0; y + dy < height; y++) {
      for (let x = 0; x + dx < width; x++) {
        const i = y * width + x,
          j = i + dy * width + dx;
        if (!mask[i] || !mask[j]) continue;
        const phase = (dx ? x : y) % period;
        sum[phase] += Math.abs(luma(picture, i) - luma(picture, j));
        n[phase]++;
      }
    }
    if (n.some((k) => k < minSteps)) return null;
    const means = Array.from(sum, (s, k) => s / n[k]);
    const mid = median(means);
    const top = Math.max(...means);
    // Steps at one phase only (pure blocks): as much of a grid as there can be.
    return mid > 0 ? top / mid : top > 0 ? Infinity : 1;
  };
  return { x: axis(1, 0), y: axis(0, 1) };
}
