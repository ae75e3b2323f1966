// "Save planet maps": the planet's surface as images that wrap the sphere, a 16-bit height map, an
// object-space normal map and a colour map, equirectangular or as a cube's six faces, zipped.
// Each pixel is the surface at its centre's direction, from the same surface as the .glb
// (src/exports/planet.ts): the solid noise has no seam to hide, at the date line or the poles.
import type { NoiseLab } from '../app/app';
import { CUBE_FACES, equirectangularUnits } from '../model/map-directions';
import { srgbBytes } from '../model/planet-surface';
import { MAP_LAYOUTS } from '../model/params';
import { encodePng } from './encode';
import { planetSurface } from './planet';
import { isPixelSize } from './size';

export type MapLayout = (typeof MAP_LAYOUTS)[number];

export interface ExportMapsOptions {
  /** The equirectangular map's width in pixels, 64 to 4096, a multiple of 4 (its height is half); a cube face is a quarter. Default: the Export folder's Size, down to a multiple of 4. */
  size?: number;
  layout?: MapLayout;
  onProgress?: (fraction: number) => void;
  signal?: AbortSignal;
}

/** The images' unit directions, row by row from the top, and their names and sizes. */
function layoutOf(
  size: number,
  layout: MapLayout,
): { name: string; width: number; height: number; unit: Float32Array }[] {
  if (layout === 'equirectangular') {
    return [{ name: '', width: size, height: size / 2, unit: equirectangularUnits(size, size / 2) }];
  }
  const n = size / 4;
  return CUBE_FACES.map(([name, face]) => {
    const unit = new Float32Array(3 * n * n);
    for (let j = 0; j < n; j++)
      for (let i = 0; i < n; i++) {
        const d = face((2 * (i + 0.5)) / n - 1, (2 * (j + 0.5)) / n - 1);
        const l = Math.hypot(d[0], d[1], d[2]);
        unit.set([d[0] / l, d[1] / l, d[2] / l], 3 * (j * n + i));
      }
    return { name: `-${name}`, width: n, height: n, unit };
  });
}

/** The maps of the planet as drawn, zipped: `height`, `normal` and `color` PNGs (a cube's with `-px` … `-nz`). */
export async function exportMaps(
  app: NoiseLab,
  options: ExportMapsOptions = {},
): Promise<{ zip: Blob; files: Record<string, Uint8Array>; range: [number, number] }> {
  // The panel's Size, down to a multiple of 4 (a cube face is a quarter of it); one asked for is checked.
  const panel = app.store.params.export.size as number;
  const size = options.size ?? panel - (panel % 4);
  const layout = options.layout ?? (app.store.params.export.layout as MapLayout);
  if (!isPixelSize(size, 4))
    throw new RangeError(
      `exportMaps: size must be a whole number of pixels from 64 to 4096, a multiple of 4, not ${String(size)}`,
    );
  if (!MAP_LAYOUTS.includes(layout))
    throw new RangeError(`exportMaps: layout must be 'equirectangular' or 'cube', not ${JSON.stringify(layout)}`);
  const images = layoutOf(size, layout);
  const total = images.reduce((n, im) => n + im.width * im.height, 0);
  // One surface for every pixel, so that the height map's range is one for all the faces.
  const unit = new Float32Array(3 * total);
  let at = 0;
  for (const im of images) unit.set(im.unit, at), (at += im.unit.length);
  const surface = await planetSurface(app, unit, {
    signal: options.signal,
    onProgress: (f) => options.onProgress?.(0.8 * f),
  });
  let min = Infinity,
    max = -Infinity;
  const lift = new Float32Array(total);
  for (let k = 0; k < total; k++) {
    const p = surface.position;
    lift[k] = Math.hypot(p[3 * k]!, p[3 * k + 1]!, p[3 * k + 2]!) - 1;
    min = Math.min(min, lift[k]!);
    max = Math.max(max, lift[k]!);
  }
  const s = surface.frame;
  const files: Record<string, Uint8Array> = {};
  // Every image maps the one range, the planet's lowest and highest, not its own.
  const about = `Noise Lab planet (${app.store.params.planet.basis as string}, palette ${s.palette})`;
  let first = 0;
  for (const im of images) {
    options.signal?.throwIfAborted();
    const count = im.width * im.height;
    const part = (a: Float32Array, k: number) => a.subarray(k * first, k * (first + count));
    const normal = new Uint8Array(3 * count);
    const n = part(surface.normal, 3);
    for (let k = 0; k < 3 * count; k++) normal[k] = Math.round((n[k]! * 0.5 + 0.5) * 255);
    // The linear albedo sRGB-encoded, as engines read colour maps: they decode what planet.frag lights.
    const color = srgbBytes(part(surface.color, 3));
    // The layout's rows run from the top, as a PNG's.
    const image = { width: im.width, height: im.height, bits: 8 as const, topFirst: true };
    const height = await encodePng(
      {
        ...image,
        bits: 16,
        range: [min, max],
        values: lift.slice(first, first + count),
        text: {
          Software: 'Noise Lab',
          Description: `${about}: the displacement r - 1 in planet radii, from its minimum at 0 to its maximum at 65535 (noise-lab:range)`,
        },
      },
      'exportMaps',
    );
    files[`height${im.name}.png`] = height.png;
    files[`normal${im.name}.png`] = (
      await encodePng(
        {
          ...image,
          rgb: normal,
          text: { Software: 'Noise Lab', Description: `${about}: object-space unit normals, RGB = (n + 1) / 2` },
        },
        'exportMaps',
      )
    ).png;
    files[`color${im.name}.png`] = (
      await encodePng(
        {
          ...image,
          rgb: color,
          text: { Software: 'Noise Lab', Description: `${about}: the albedo planet.frag lights, sRGB-encoded` },
        },
        'exportMaps',
      )
    ).png;
    first += count;
    options.onProgress?.(0.8 + (0.2 * first) / total);
  }
  const zip = (await encodePng({ files }, 'exportMaps')).png;
  return { zip: new Blob([zip], { type: 'application/zip' }), files, range: [min, max] };
}
