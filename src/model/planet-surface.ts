// The planet's surface in float64, function by function beside its GLSL: planet.vert's
// displacement and normal, levels.glsl's shares and palette.glsl's colours. The exports build
// the mesh and the maps with these, so that what leaves the page is what the view draws.
import type { PALETTES } from './params';

/** No point of the surface comes nearer the centre than this, in radii (planet.vert's floor). */
export const CORE_RADIUS = 0.4;

/** What planet.vert and the palettes take besides the noise: the planet's uniforms now. */
export interface SurfaceFrame {
  /** uAmplitude: the largest displacement, in radii. */
  amplitude: number;
  /** uHeightFrame: the height's centre and scale (src/model/planet-heights.ts). */
  centre: number;
  scale: number;
  /** uHeightLevels: the height below which 0, 1/16, …, 16/16 of the surface lies. */
  levels: readonly number[];
  /** uSeaLevel, -1 to 1. */
  seaLevel: number;
  palette: (typeof PALETTES)[number];
}

/** The share of the surface lower than h, 0 to 1, linear within each sixteenth (heightShare). */
export function heightShare(h: number, levels: readonly number[]): number {
  const last = levels.length - 1;
  if (h <= levels[0]!) return 0;
  for (let i = 1; i <= last; i++) {
    const hi = levels[i]!;
    if (h < hi) {
      const lo = levels[i - 1]!;
      return (i - 1 + (h - lo) / Math.max(hi - lo, 1e-9)) / last;
    }
  }
  return 1;
}

/** The share of the surface under the sea: none at sea level -1, half at 0, all at 1. */
export const seaShare = (seaLevel: number): number => 0.5 * (seaLevel + 1);

/** The height with `share` of the surface below it: where the sea's flat surface lies. */
export function shareHeight(share: number, levels: readonly number[]): number {
  const last = levels.length - 1;
  const x = Math.min(Math.max(share, 0), 1) * last;
  const i = Math.min(Math.floor(x), last - 1);
  return levels[i]! + (levels[i + 1]! - levels[i]!) * (x - i);
}

/** A point of the surface: its displaced position, its unit normal, and whether the sea covers it. */
export interface SurfacePoint {
  position: [number, number, number];
  normal: [number, number, number];
  sea: boolean;
}

/**
 * planet.vert: the unit direction n moved to r n, r = 1 + L (h − centre) with L = Amplitude ×
 * scale, the terrain's sea flattened and the core's floor kept; its normal r n − L ∇ₜh, where ∇ₜh
 * is the tangential part of the height's gradient.
 */
export function displace(n: readonly number[], jet: readonly number[], f: SurfaceFrame): SurfacePoint {
  let h = jet[0]!;
  let g = [jet[1]!, jet[2]!, jet[3]!];
  let sea = false;
  if (f.palette === 'terrain') {
    const level = shareHeight(seaShare(f.seaLevel), f.levels);
    if (h < level) {
      h = level;
      g = [0, 0, 0];
      sea = true;
    }
  }
  const lift = f.amplitude * f.scale;
  let r = 1 + lift * (h - f.centre);
  if (r < CORE_RADIUS) {
    r = CORE_RADIUS;
    g = [0, 0, 0];
  }
  const along = g[0]! * n[0]! + g[1]! * n[1]! + g[2]! * n[2]!;
  const normal = [0, 1, 2].map((i) => r * n[i]! - lift * (g[i]! - along * n[i]!));
  const length = Math.hypot(normal[0]!, normal[1]!, normal[2]!);
  return {
    position: [r * n[0]!, r * n[1]!, r * n[2]!],
    normal: normal.map((v) => v / length) as [number, number, number],
    sea,
  };
}

type Rgb = [number, number, number];
const smoothstep = (a: number, b: number, x: number): number => {
  const t = Math.min(Math.max((x - a) / (b - a), 0), 1);
  return t * t * (3 - 2 * t);
};
const mix = (a: readonly number[], b: readonly number[], t: number): Rgb =>
  [0, 1, 2].map((i) => a[i]! + (b[i]! - a[i]!) * t) as Rgb;
/** a + b cos(2π (c t + d)), the cosine palette (GLSL's 6.2831853 for 2π). */
const cosinePalette = (t: number, a: Rgb, b: Rgb, c: Rgb, d: Rgb): Rgb =>
  [0, 1, 2].map((i) => a[i]! + b[i]! * Math.cos(6.2831853 * (c[i]! * t + d[i]!))) as Rgb;

/** Sea, then beach, grass, earth, rock and snow over the land's shares (terrain). */
function terrain(share: number, seaLevel: number): Rgb {
  const sea = seaShare(seaLevel);
  if (share < sea) return mix([0.01, 0.05, 0.18], [0.03, 0.22, 0.42], smoothstep(0.5, 1, share / Math.max(sea, 1e-6)));
  const land = (share - sea) / Math.max(1 - sea, 1e-6);
  let c = mix([0.76, 0.7, 0.5], [0.18, 0.42, 0.12], smoothstep(0, 0.04, land));
  c = mix(c, [0.3, 0.26, 0.18], smoothstep(0.35, 0.65, land));
  c = mix(c, [0.45, 0.42, 0.4], smoothstep(0.65, 0.82, land));
  return mix(c, [0.95, 0.95, 0.95], smoothstep(0.86, 0.92, land));
}

/** planetAlbedo: the palette's sRGB colour at height h (before the sea's flattening) of the unit point `surface`. */
export function planetAlbedo(h: number, surface: readonly number[], f: SurfaceFrame): Rgb {
  const share = heightShare(h, f.levels);
  switch (f.palette) {
    case 'terrain':
      return terrain(share, f.seaLevel);
    case 'cosine':
      return cosinePalette(share * 1.2 - 0.1, [0.5, 0.5, 0.5], [0.5, 0.5, 0.5], [1, 1, 0.5], [0.8, 0.9, 0.3]);
    case 'lunar':
      return mix([0.22, 0.21, 0.2], [0.62, 0.6, 0.57], smoothstep(0.25, 1, share));
    default: {
      const band = surface[1]! * 4 + (share - 0.5) * 1.8;
      return cosinePalette(band, [0.62, 0.5, 0.38], [0.28, 0.22, 0.16], [1, 1, 1], [0, 0.08, 0.16]);
    }
  }
}

/** The linear colour the planet lights (planet.frag's pow(albedo, 2.2)): glTF's vertex colours are linear. */
export const linearAlbedo = (albedo: readonly number[]): Rgb => albedo.map((v) => Math.max(v, 0) ** 2.2) as Rgb;

/** Linear colours' 8-bit sRGB codes, as glTF's base-colour textures and the colour maps hold them. */
export function srgbBytes(linear: ArrayLike<number>): Uint8Array {
  const out = new Uint8Array(linear.length);
  for (let k = 0; k < linear.length; k++) {
    const c = Math.min(1, Math.max(0, linear[k]!));
    out[k] = Math.round(255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055));
  }
  return out;
}
