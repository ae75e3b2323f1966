// The exported images' sizes: the Export folder's Size's range, one check for every export.
import { SPEC_BY_PATH, type NumberSpec } from '../model/params';

const SIZE = SPEC_BY_PATH.get('export.size') as NumberSpec;
/** The least and the greatest, in pixels. */
export const PIXEL_SIZES: readonly [number, number] = [SIZE.min, SIZE.max];

/** Whether `size` is a whole number of pixels within Size's range (64 to 4096), a multiple of `step`. */
export const isPixelSize = (size: unknown, step = 1): size is number =>
  typeof size === 'number' && Number.isInteger(size) && size >= SIZE.min && size <= SIZE.max && size % step === 0;
