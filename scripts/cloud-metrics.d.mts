// Types for cloud-metrics.mjs, so that the e2e tests can import it.

/** An RGBA picture, top row first: a pngjs PNG, a flipRows result, or plain bytes. */
export interface Picture {
  readonly width: number;
  readonly height: number;
  readonly data: ArrayLike<number>;
}

/** One entry a pixel, non-zero inside. */
export type Mask = ArrayLike<number>;

export function luma(p: Picture, i: number): number;
export function opacityMask(withCloud: Picture, without: Picture, level?: number): Uint8Array;
export function count(mask: Uint8Array | readonly number[]): number;
export function silhouetteChange(a: Mask, b: Mask): number;
export function edgeDistance(mask: Mask, width: number, height: number): Int32Array;
export function edgeWidth(
  withCloud: Picture,
  without: Picture,
  mask: Mask,
  options?: { share?: number; interior?: number },
): { px: number; interior: number };
export function lightRatios(
  cloud: Picture,
  opaque?: number,
): { opaquePixels: number; litOverShaded: number; topOverBase: number };
export function rightOverLeft(cloud: Picture, opaque?: number): number;
export function rimOverCore(cloud: Picture): { rim: number; core: number; ratio: number };
export function clippedShare(picture: Picture, mask: Mask): number;
export function flipRows(target: Picture): { width: number; height: number; data: Uint8Array };
export function meanAbsDifference(a: Picture, b: Picture, mask: Mask): number;
export function differingPixels(a: Picture, b: Picture): number;
/** Of the energy in the luma difference over the mask, the share at the harmonics of `period` pixels (a grid of blocks). */
export function blockEnergyShare(a: Picture, b: Picture, mask: Uint8Array, period: number): number | null;
/** Mean SSIM over the windows centred in the mask; null where it is empty. */
export function maskedSsim(a: Picture, b: Picture, mask: Uint8Array): number | null;
/** The grid figure: per axis, the largest phase's mean luma step (modulo `period`) over the median phase's; about 1 without a grid. */
export function gridFigure(
  picture: Picture,
  mask: Mask,
  period: number,
  minSteps?: number,
): { x: number | null; y: number | null };
