// "Save noise PNG": the noise view's source as a greyscale PNG, 8 or 16 bits, of what the view
// shows (a square as wide as it, on the slice or the unrolled sphere) or, tiled, of exactly one
// period of the slice, which then repeats seamlessly. Computed by the same GLSL in strips,
// encoded in a worker (src/exports/encode.ts).
import type { NoiseLab } from '../app/app';
import { SOURCES, objectNoise, type Source } from '../model/object-noise';
import { encodePng } from './encode';
import { isPixelSize } from './size';

export interface ExportImageOptions {
  source?: Source;
  size?: number;
  bits?: 8 | 16;
  tile?: boolean;
}

/** Exports of this many pixels a side and up report their progress. */
export const LARGE_EXPORT = 2048;
/** Points a strip: 16 MiB of float RGBA read back at a time. */
const STRIP_POINTS = 1 << 20;

/** The options, checked, with the panel's Export settings for what is not given. */
export function exportSettings(app: NoiseLab, options: ExportImageOptions = {}): Required<ExportImageOptions> {
  const p = app.store.params;
  const source = options.source ?? (p.explorer.source as Source);
  const size = options.size ?? (p.export.size as number);
  const bits = options.bits ?? (Number(p.export.bits) as 8 | 16);
  // The panel's Tile is hidden with the sphere, and does nothing there; asked for, it is refused.
  const tile = options.tile ?? ((p.export.tile as boolean) && p.explorer.surface === 'plane');
  if (!SOURCES.includes(source))
    throw new RangeError(`exportImage: source must be 'planet' or 'cloud', not ${JSON.stringify(source)}`);
  if (!isPixelSize(size))
    throw new RangeError(`exportImage: size must be a whole number of pixels from 64 to 4096, not ${String(size)}`);
  if (bits !== 8 && bits !== 16) throw new RangeError(`exportImage: bits must be 8 or 16, not ${String(bits)}`);
  if (typeof tile !== 'boolean') throw new TypeError(`exportImage: tile must be true or false, not ${String(tile)}`);
  if (tile && p.explorer.surface !== 'plane')
    throw new RangeError(
      'exportImage: a tiled image is one period of the slice: set explorer.surface to plane (the unrolled sphere does not tile)',
    );
  if (tile && objectNoise(p, source).tile === false)
    throw new RangeError(
      `exportImage: a tiled image needs a period: set ${source}.period above 0 (with a basis that tiles, not simplex)`,
    );
  return { source, size, bits, tile };
}

/** The PNG, and the value range its 0 and its top (255 or 65535) stand for. */
export async function exportImage(
  app: NoiseLab,
  options: ExportImageOptions = {},
  onProgress?: (fraction: number) => void,
): Promise<{ blob: Blob; min: number; max: number }> {
  const { source, size, bits, tile } = exportSettings(app, options);
  const p = app.store.params;
  const noise = objectNoise(p, source, app.time);
  const s = noise.settings;
  // Tiled: one period, [0, period / frequency)²; else the square as wide as the view, on its centre.
  const extent = tile ? noise.lattice / s.frequency : (p.explorer.width as number);
  const origin: [number, number] = tile
    ? [0, 0]
    : [(p.explorer.x as number) - extent / 2, (p.explorer.y as number) - extent / 2];
  const step = extent / size;
  const values = new Float32Array(size * size);
  const rows = Math.max(1, Math.floor(STRIP_POINTS / size));
  for (let row = 0; row < size; row += rows) {
    const n = Math.min(rows, size - row);
    values.set(app.renderRegion(source, [origin[0], origin[1] + row * step], step, size, n), row * size);
    onProgress?.((row + n) / size);
    // Let the page breathe between strips.
    await new Promise((r) => setTimeout(r, 0));
  }
  if (!values.some((v) => !Number.isNaN(v)))
    throw new RangeError('exportImage: the view shows none of the sphere (it is all beyond the poles): pan back to it');
  const over = `x ${origin[0]} to ${origin[0] + extent}, y ${origin[1]} to ${origin[1] + extent}`;
  const where =
    p.explorer.surface === 'plane'
      ? `over ${over}, z ${p.explorer.z}${tile ? `; tiles every ${extent}` : ''}`
      : `on the sphere of radius ${app.explorer.surfaceRadiusOf(source)} unrolled (arc lengths: longitude x / r from +z toward +x, latitude y / r), over ${over}; 0 beyond the poles`;
  const text = {
    Software: 'Noise Lab',
    Description: `${source} noise (${s.basis} ${s.fractal}, ${s.octaves} octaves, frequency ${s.frequency}, seed ${s.seed}) ${where}`,
  };
  const { png, min, max } = await encodePng({ values, width: size, height: size, bits, text }, 'exportImage');
  return { blob: new Blob([png], { type: 'image/png' }), min: min!, max: max! };
}
