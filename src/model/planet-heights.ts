// How Amplitude reaches the planet's surface: r = 1 + Amplitude × (h − centre) / reach, so that
// Amplitude is the largest displacement whatever the noise (README, Planet). The reach comes from
// the palettes' own measure of the noise on the sphere (surfaceHeights).
import type { SurfaceHeights } from '../noise/stats';
import { documentedRange } from '../noise/fbm';

export const HEIGHT_RULES = ['normalised', 'as it comes'] as const;
export type HeightRule = (typeof HEIGHT_RULES)[number];

/**
 * How a noise's heights sit on the unit sphere:
 * - `signed`: gradient, value, simplex and Gabor noise, zero-mean by construction, and the user's
 *   own GLSL, whose zero is where its author put it: zero on the sphere, the farther extreme at
 *   Amplitude, so the surface spans 1 ± Amplitude (a custom basis written out as a built-in one
 *   draws the same planet);
 * - `one-signed`: ridged and turbulence, sums of |n|-shaped octaves, never below zero: zero on the
 *   sphere and the highest crest at Amplitude, so the surface spans 1 to 1 + Amplitude;
 * - `centred`: Worley's returns, distances mapped to 2r − 1, whose zero is half a cell's distance
 *   and no middle of theirs (f2 in manhattan lies wholly above it, f2 − f1 mostly below): centred
 *   on their median, half the surface above the sphere, the farther extreme at Amplitude.
 */
export type HeightKind = 'signed' | 'one-signed' | 'centred';

export function heightKind(noise: { basis?: string; fractal?: string }): HeightKind {
  if (documentedRange(noise)[0] >= 0) return 'one-signed';
  return noise.basis === 'worley' ? 'centred' : 'signed';
}

/**
 * The height's centre and scale (planet.vert's uHeightFrame): a vertex moves to
 * r = 1 + Amplitude × (h − centre) × scale. As it comes (links made before the rule): (0, 1).
 * A flat noise (no reach) gets scale 0: a sphere rather than a division by zero.
 */
export function heightFrame(
  heights: SurfaceHeights,
  kind: HeightKind,
  rule: HeightRule = 'normalised',
): { centre: number; scale: number } {
  if (rule === 'as it comes') return { centre: 0, scale: 1 };
  const centre = kind === 'centred' ? heights.levels[heights.levels.length >> 1]! : 0;
  const reach = kind === 'one-signed' ? heights.highest : Math.max(heights.highest - centre, centre - heights.lowest);
  return { centre, scale: reach > 1e-9 ? 1 / reach : 0 };
}
