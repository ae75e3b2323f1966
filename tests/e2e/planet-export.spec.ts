// The planet's .glb (src/exports/planet.ts), checked as a user's tools check it: the Khronos
// validator, then glTF-Transform reading it back in Node, held to the float64 twins computed
// here; and the file drawn in place of the live planet, frame against frame.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { NodeIO } from '@gltf-transform/core';
import { expect, test, type Page } from '@playwright/test';
import type * as THREE from 'three';
import validator from 'gltf-validator';
import { twinHeights } from '../../src/gpu/palette-levels';
import { objectNoise } from '../../src/model/object-noise';
import type { Params } from '../../src/model/params';
import { heightFrame, heightKind, type HeightRule } from '../../src/model/planet-heights';
import { linearAlbedo, planetAlbedo, type SurfaceFrame } from '../../src/model/planet-surface';
import { fbmD } from '../../src/noise/fbm';
import { permutationTable } from '../../src/noise/perlin';
import { unzipSync } from 'fflate';
import { decode } from 'fast-png';
import { PNG } from 'pngjs';
import { differenceMask, openApp, shoot } from './helpers';

const IMPROVED = readFileSync(new URL('./fixtures/improved-noise.glsl', import.meta.url), 'utf8');

/** Set the controls, draw, export at `detail` (vertex colours, unless a texture `size` wide is asked for); the file's bytes and the controls it was made with. */
async function exportGlb(
  page: Page,
  detail: number,
  set: Record<string, unknown>,
  texture?: number,
): Promise<{ bytes: Uint8Array; params: Params }> {
  const { base64, params } = await page.evaluate(
    async ([d, s, size]) => {
      const lab = window.noiseLab!;
      for (const [k, v] of Object.entries(s)) if (!lab.set(k, v)) throw new Error(`could not set ${k}`);
      await lab.renderAt(1);
      const blob = await lab.exportPlanet(
        size ? { detail: d, colour: 'texture', size } : { detail: d, colour: 'vertex' },
      );
      const url = await new Promise<string>((resolve) => {
        const reader = new FileReader();
        reader.onload = () => resolve(reader.result as string);
        reader.readAsDataURL(blob);
      });
      return { base64: url.slice(url.indexOf(',') + 1), params: JSON.parse(JSON.stringify(lab.params)) as Params };
    },
    [detail, set, texture] as const,
  );
  return { bytes: new Uint8Array(Buffer.from(base64, 'base64')), params };
}

/** The surface frame the twins give for these controls: what the export must have been made with. */
function twinFrame(params: Params): SurfaceFrame {
  const own = params.planet;
  const heights = twinHeights(objectNoise(params, 'planet').settings);
  const { centre, scale } = heightFrame(
    heights,
    heightKind(own as { basis?: string; fractal?: string }),
    (own.heights ?? 'normalised') as HeightRule,
  );
  return {
    amplitude: own.amplitude as number,
    centre,
    scale,
    levels: heights.levels,
    seaLevel: own.seaLevel as number,
    palette: own.palette as SurfaceFrame['palette'],
  };
}

type Fbm = ReturnType<typeof objectNoise>['settings'];

/**
 * The twins' surface at the unit direction n, computed here from the fbm and planet.vert's rule by
 * hand: the radius, the unit normal, the palette's linear colour and whether the sea covers it.
 */
function twinSurface(frame: SurfaceFrame, settings: Fbm) {
  const fbm = { ...settings, perm: permutationTable(settings.seed ?? 0) };
  // levels.glsl's shareHeight at the sea's share, by hand.
  const x = Math.min(Math.max(0.5 * (frame.seaLevel + 1), 0), 1) * 16;
  const i = Math.min(Math.floor(x), 15);
  const seaHeight = frame.levels[i]! + (frame.levels[i + 1]! - frame.levels[i]!) * (x - i);
  const lift = frame.amplitude * frame.scale;
  return (n: number[]) => {
    const [h0, ...g0] = fbmD(n[0]!, n[1]!, n[2]!, fbm);
    let h = h0,
      g = g0;
    const wet = frame.palette === 'terrain' && h0 < seaHeight;
    if (wet) [h, g] = [seaHeight, [0, 0, 0]];
    let r = 1 + lift * (h - frame.centre);
    if (r < 0.4) [r, g] = [0.4, [0, 0, 0]];
    const along = g[0]! * n[0]! + g[1]! * n[1]! + g[2]! * n[2]!;
    const normal = n.map((c, k) => r * c - lift * (g[k]! - along * c));
    const length = Math.hypot(...normal);
    return { r, h: h0, normal: normal.map((c) => c / length), rgb: linearAlbedo(planetAlbedo(h0, n, frame)), wet };
  };
}

const unit = (v: ArrayLike<number>, at = 0): number[] => {
  const l = Math.hypot(v[at]!, v[at + 1]!, v[at + 2]!);
  return [v[at]! / l, v[at + 1]! / l, v[at + 2]! / l];
};

/** The .glb's mesh, read by glTF-Transform. */
async function meshOf(bytes: Uint8Array) {
  const primitive = (await new NodeIO().readBinary(bytes)).getRoot().listMeshes()[0]!.listPrimitives()[0]!;
  const array = (name: string) => primitive.getAttribute(name)?.getArray() as Float32Array;
  const material = primitive.getMaterial()!;
  return {
    position: array('POSITION'),
    normal: array('NORMAL'),
    color: array('COLOR_0') as Float32Array | undefined,
    uv: array('TEXCOORD_0') as Float32Array | undefined,
    texture: material.getBaseColorTexture(),
    wrap: [material.getBaseColorTextureInfo()?.getWrapS(), material.getBaseColorTextureInfo()?.getWrapT()],
    sea: array('_SEA'),
    height: array('_HEIGHT'),
    index: primitive.getIndices()!.getCount(),
    material: [material.getBaseColorFactor(), material.getMetallicFactor(), material.getRoughnessFactor()],
  };
}

/** Each vertex's largest error against the twins: position, normal's angle (radians) and colour. */
async function readBack(
  bytes: Uint8Array,
  params: Params,
  frame: SurfaceFrame,
  settings = objectNoise(params, 'planet').settings,
) {
  const { position, normal, color, sea, height, index, material } = await meshOf(bytes);
  // White, not metallic, rough: the vertices' colours are what a viewer shows.
  expect(material).toEqual([[1, 1, 1, 1], 0, 1]);
  const surface = twinSurface(frame, settings);
  let dp = 0,
    dn = 0,
    dc = 0,
    dh = 0,
    seas = 0;
  const count = position.length / 3;
  for (let v = 0; v < count; v++) {
    const n = unit(position, 3 * v);
    const want = surface(n);
    dp = Math.max(dp, Math.hypot(...n.map((c, i) => position[3 * v + i]! - want.r * c)));
    // The angle by atan2(|a × b|, a · b): acos near 1 reads float32's length error as 10⁻⁴ radians.
    const [a, b] = [want.normal, [normal[3 * v]!, normal[3 * v + 1]!, normal[3 * v + 2]!]];
    const cross = Math.hypot(
      a[1]! * b[2]! - a[2]! * b[1]!,
      a[2]! * b[0]! - a[0]! * b[2]!,
      a[0]! * b[1]! - a[1]! * b[0]!,
    );
    dn = Math.max(dn, Math.atan2(cross, a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!));
    if (color) dc = Math.max(dc, ...want.rgb.map((c, i) => Math.abs(c - color[3 * v + i]!)));
    dh = Math.max(dh, Math.abs(height[v]! - want.h));
    if ((sea[v] === 1) !== want.wet)
      throw new Error(`vertex ${v}: _SEA ${sea[v]} where the sea ${want.wet ? 'covers' : 'does not cover'} it`);
    seas += sea[v]!;
  }
  return { count, dp, dn, dc, dh, seas, index };
}

/** Export the maps; their PNGs by name, decoded. */
async function exportMapsOf(page: Page, size: number, layout: 'equirectangular' | 'cube') {
  const base64 = await page.evaluate(
    async ([s, l]) => {
      const blob = await window.noiseLab!.exportMaps({ size: s, layout: l });
      return new Promise<string>((resolve) => {
        const reader = new FileReader();
        reader.onload = () => resolve((reader.result as string).split(',')[1]!);
        reader.readAsDataURL(blob);
      });
    },
    [size, layout] as const,
  );
  const files = unzipSync(new Uint8Array(Buffer.from(base64, 'base64')));
  return Object.fromEntries(Object.entries(files).map(([name, bytes]) => [name, decode(bytes)]));
}

/**
 * Where each texel looks, written here from the docs rather than taken from the app: three's
 * SphereGeometry's equirectangular UVs, and OpenGL's cube faces in three's order.
 */
const equirectangular = (i: number, j: number, w: number, h: number): number[] => {
  const [u, v] = [(i + 0.5) / w, (j + 0.5) / h];
  return [
    -Math.cos(2 * Math.PI * u) * Math.sin(Math.PI * v),
    Math.cos(Math.PI * v),
    Math.sin(2 * Math.PI * u) * Math.sin(Math.PI * v),
  ];
};
const CUBE: [string, (s: number, t: number) => number[]][] = [
  ['px', (s, t) => [1, -t, -s]],
  ['nx', (s, t) => [-1, -t, s]],
  ['py', (s, t) => [s, 1, t]],
  ['ny', (s, t) => [s, -1, -t]],
  ['pz', (s, t) => [s, -t, 1]],
  ['nz', (s, t) => [-s, -t, -1]],
];

/** A linear value's sRGB encoding, 0 to 1 (IEC 61966-2-1): how colour maps and glTF's textures hold colour. */
const srgb = (linear: number): number => {
  const c = Math.min(1, Math.max(0, linear));
  return c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055;
};

type Image = ReturnType<typeof decode>;
/** A height map's displacements (r − 1), from its 16 bits and its range. */
function liftsOf(png: Image): { lift: Float64Array; step: number } {
  const [min, max] = png.text['noise-lab:range']!.split(' ').map(Number) as [number, number];
  const step = (max - min) / 65535;
  return { lift: Float64Array.from(png.data as Uint16Array, (v) => min + v * step), step };
}

/** Bilinear at continuous pixel coordinates (pixel centres at whole numbers), x wrapping or clamped, y clamped. */
function bilinear(values: ArrayLike<number>, w: number, h: number, x: number, y: number, wrap: boolean): number {
  const x0 = Math.floor(x),
    y0 = Math.floor(y);
  const fx = x - x0,
    fy = y - y0;
  const col = (i: number) => (wrap ? ((i % w) + w) % w : Math.min(Math.max(i, 0), w - 1));
  const row = (j: number) => Math.min(Math.max(j, 0), h - 1);
  const at = (i: number, j: number) => values[row(j) * w + col(i)]!;
  return (
    (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
    fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1))
  );
}

/** Each texel of a map against the twins at its direction: the height in 16-bit steps, the normal and the colour in 8-bit levels. */
function texelErrors(
  maps: Record<string, Image>,
  suffix: string,
  direction: (i: number, j: number) => number[],
  surface: ReturnType<typeof twinSurface>,
) {
  const height = maps[`height${suffix}.png`]!,
    normal = maps[`normal${suffix}.png`]!,
    color = maps[`color${suffix}.png`]!;
  const { lift, step } = liftsOf(height);
  const exact = new Float64Array(lift.length);
  let dh = 0,
    dn = 0,
    dc = 0;
  for (let j = 0; j < height.height; j++)
    for (let i = 0; i < height.width; i++) {
      const k = j * height.width + i;
      // The export's directions are float32, normalised again in float64.
      const want = surface(unit(direction(i, j).map(Math.fround)));
      exact[k] = want.r - 1;
      dh = Math.max(dh, Math.abs(lift[k]! - exact[k]!) / step);
      for (let c = 0; c < 3; c++) {
        dn = Math.max(dn, Math.abs(normal.data[3 * k + c]! - (want.normal[c]! * 0.5 + 0.5) * 255));
        dc = Math.max(dc, Math.abs(color.data[3 * k + c]! - srgb(want.rgb[c]!) * 255));
      }
    }
  return { dh, dn, dc, lift, exact, step, width: height.width, height: height.height };
}

const validate = async (bytes: Uint8Array) => {
  const report = await validator.validateBytes(bytes, { maxIssues: 50 });
  return { errors: report.issues.numErrors, warnings: report.issues.numWarnings, messages: report.issues.messages };
};

test.describe('planet export', () => {
  test('the .glb passes the Khronos validator and reads back as the twins displace and colour the planet, for every basis and palette', async ({
    page,
  }) => {
    test.setTimeout(240_000);
    await openApp(page, '?t=1&cloud.enabled=false');
    const CASES: [string, number, Record<string, unknown>][] = [
      ['Perlin fBm, terrain', 24, {}],
      ['Perlin fBm as it comes, sea high', 24, { 'planet.heights': 'as it comes', 'planet.seaLevel': 0.4 }],
      [
        'value cubic ridged, cosine',
        20,
        {
          'planet.basis': 'value',
          'planet.interpolation': 'cubic',
          'planet.fractal': 'ridged',
          'planet.palette': 'cosine',
        },
      ],
      [
        'simplex turbulence, gas giant',
        20,
        { 'planet.basis': 'simplex', 'planet.fractal': 'turbulence', 'planet.palette': 'gas giant' },
      ],
      [
        'Worley f2 − f1 chebyshev, lunar, period 4',
        20,
        {
          'planet.basis': 'worley',
          'planet.worleyReturn': 'f2-f1',
          'planet.distance': 'chebyshev',
          'planet.palette': 'lunar',
          'planet.period': 4,
        },
      ],
      ['Gabor, 3 octaves', 8, { 'planet.basis': 'gabor', 'planet.octaves': 3 }],
    ];
    for (const [name, detail, set] of CASES) {
      // Each case from the defaults, so that it is the controls it names.
      await page.evaluate(() => window.noiseLab!.app.store.reset());
      const { bytes, params } = await exportGlb(page, detail, { 'cloud.enabled': false, ...set });
      const v = await validate(bytes);
      expect(v.errors, `${name}: ${JSON.stringify(v.messages)}`).toBe(0);
      const r = await readBack(bytes, params, twinFrame(params));
      console.log(
        `${name}: ${r.count} vertices, ${r.index / 3} triangles, ${bytes.length} bytes, ${v.warnings} warnings; position ${r.dp.toExponential(1)}, normal ${r.dn.toExponential(1)} rad, colour ${r.dc.toExponential(1)}, height ${r.dh.toExponential(1)}, ${r.seas} at sea`,
      );
      expect(r.count, name).toBe(10 * (detail + 1) ** 2 + 2);
      expect(r.index, name).toBe(60 * (detail + 1) ** 2);
      expect(r.dp, name).toBeLessThan(1e-5);
      expect(r.dn, name).toBeLessThan(1e-3);
      // The twins here read each vertex's direction back from its float32 position, 10⁻⁷ off the
      // export's; a palette's steepest band turns that into 10⁻⁴ of colour.
      expect(r.dc, name).toBeLessThan(1e-3);
      // The height before the sea: float32, at a direction 10⁻⁷ off.
      expect(r.dh, name).toBeLessThan(1e-5);
      if (params.planet.palette === 'terrain') expect(r.seas, name).toBeGreaterThan(0);
    }
  });

  test("Mesh colour 'texture': the validator passes; each vertex's UV names its direction, split at the date line and the poles; each texel holds the view's colour, the palette as its triangle interpolates it", async ({
    page,
  }) => {
    test.setTimeout(180_000);
    await openApp(page, '?t=1&cloud.enabled=false');
    const CASES: [string, number, number, Record<string, unknown>][] = [
      ['terrain, an edge at each pole', 24, 256, {}],
      ['gas giant, a vertex at each pole', 25, 128, { 'planet.palette': 'gas giant' }],
    ];
    for (const [name, detail, size, set] of CASES) {
      await page.evaluate(() => window.noiseLab!.app.store.reset());
      const { bytes, params } = await exportGlb(page, detail, { 'cloud.enabled': false, ...set }, size);
      const v = await validate(bytes);
      expect(v.errors, `${name}: ${JSON.stringify(v.messages)}`).toBe(0);
      const frame = twinFrame(params);
      // The surface as with vertex colours, its colour now in the texture.
      const r = await readBack(bytes, params, frame);
      expect([r.dp < 1e-5, r.dn < 1e-3, r.dh < 1e-5], name).toEqual([true, true, true]);
      const mesh = await meshOf(bytes);
      expect(mesh.color, name).toBeUndefined();
      // Round the longitudes it repeats, from pole to pole it stops: REPEAT and CLAMP_TO_EDGE.
      expect(mesh.wrap, name).toEqual([10497, 33071]);
      const png = decode(mesh.texture!.getImage()!);
      expect([png.width, png.height, png.channels, png.depth], name).toEqual([size, size / 2, 3, 8]);
      const uv = mesh.uv!;
      const count = mesh.position.length / 3;
      // Each vertex's UV, read back through the docs' map, is its own direction (a pole's, any u).
      let worst = 0,
        poles = 0;
      for (let k = 0; k < count; k++) {
        const n = unit(mesh.position, 3 * k);
        if (Math.hypot(n[0]!, n[2]!) < 1e-6) {
          poles++;
          expect(uv[2 * k + 1], name).toBe(n[1]! > 0 ? 0 : 1);
          continue;
        }
        const d = equirectangular(uv[2 * k]! - 0.5, uv[2 * k + 1]! - 0.5, 1, 1);
        worst = Math.max(worst, Math.hypot(...d.map((c, i) => c - n[i]!)));
      }
      expect(worst, name).toBeLessThan(1e-6);
      expect(poles, name).toBe(detail % 2 ? 12 : 0);
      // Split, not remade: the vertices past the icosphere's own repeat its positions.
      expect(count, name).toBeGreaterThan(10 * (detail + 1) ** 2 + 2);
      expect(r.index, name).toBe(60 * (detail + 1) ** 2);
      // Texels, found by search: the triangle whose UVs hold the texel's centre (a turn either
      // way), its weights, the palette at the height and direction they give; where none holds
      // it, the surface's own colour at the texel's direction.
      const doc = (await new NodeIO().readBinary(bytes)).getRoot().listMeshes()[0]!.listPrimitives()[0]!;
      const index = doc.getIndices()!.getArray()!;
      const heights = mesh.height;
      const surface = twinSurface(frame, objectNoise(params, 'planet').settings);
      const [w, h] = [size, size / 2];
      const texels: [number, number][] = [];
      for (let i = 0; i < w; i += 3) texels.push([i, 0], [i, 1], [i, h - 1], [(i * 7) % w, Math.floor(h / 2)]);
      for (let j = 0; j < h; j++) texels.push([0, j], [w - 1, j]);
      let s = 11;
      const rnd = () => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296;
      for (let n = 0; n < 300; n++) texels.push([Math.floor(rnd() * w), Math.floor(rnd() * h)]);
      let held = 0,
        off = 0;
      for (const [i, j] of texels) {
        let want: number[] | null = null;
        for (let t = 0; t < index.length && !want; t += 3) {
          const c = [index[t]!, index[t + 1]!, index[t + 2]!];
          for (const turn of [-1, 0, 1]) {
            const p = c.map((k) => [(uv[2 * k]! + turn) * w - 0.5, uv[2 * k + 1]! * h - 0.5]);
            const det =
              (p[1]![0]! - p[0]![0]!) * (p[2]![1]! - p[0]![1]!) - (p[2]![0]! - p[0]![0]!) * (p[1]![1]! - p[0]![1]!);
            if (det === 0) continue;
            const a = ((i - p[0]![0]!) * (p[2]![1]! - p[0]![1]!) - (p[2]![0]! - p[0]![0]!) * (j - p[0]![1]!)) / det;
            const b = ((p[1]![0]! - p[0]![0]!) * (j - p[0]![1]!) - (i - p[0]![0]!) * (p[1]![1]! - p[0]![1]!)) / det;
            const weights = [1 - a - b, a, b];
            // Strictly inside: on a shared edge either triangle gives the same colour.
            if (Math.min(...weights) <= 1e-6) continue;
            const height = weights.reduce((sum, x, q) => sum + x * heights[c[q]!]!, 0);
            const dir = [0, 1, 2].map((d) =>
              weights.reduce((sum, x, q) => sum + x * unit(mesh.position, 3 * c[q]!)[d]!, 0),
            );
            want = linearAlbedo(planetAlbedo(height, dir, frame));
            held++;
            break;
          }
        }
        want ??= surface(unit(equirectangular(i, j, w, h).map(Math.fround))).rgb;
        const k = 3 * (j * w + i);
        off = Math.max(off, ...want.map((c, q) => Math.abs(png.data[k + q]! - srgb(c) * 255)));
      }
      console.log(
        `${name}: ${count} vertices, ${texels.length} texels checked, ${held} in a triangle; ${off.toFixed(2)} levels off at most`,
      );
      // Most lie in a triangle; those between the poles' triangles, in the first and last rows, in none.
      expect(held, name).toBeGreaterThan(0.6 * texels.length);
      expect(held, name).toBeLessThan(texels.length);
      expect(off, name).toBeLessThan(0.6);
    }
  });

  test('the maps wrap the sphere: each texel is the surface at its direction, the heights read back at every vertex, no seam at the date line, the cube faces meeting', async ({
    page,
  }) => {
    test.setTimeout(180_000);
    await openApp(page, '?t=1&cloud.enabled=false');
    const { bytes, params } = await exportGlb(page, 40, {});
    const frame = twinFrame(params);
    const surface = twinSurface(frame, objectNoise(params, 'planet').settings);
    const mesh = await meshOf(bytes);
    const vertices = mesh.position.length / 3;

    // Equirectangular, 512 × 256.
    const flat = await exportMapsOf(page, 512, 'equirectangular');
    expect(Object.keys(flat).sort()).toEqual(['color.png', 'height.png', 'normal.png']);
    expect([flat['height.png']!.width, flat['height.png']!.height, flat['height.png']!.depth]).toEqual([512, 256, 16]);
    const e = texelErrors(flat, '', (i, j) => equirectangular(i, j, 512, 256), surface);
    console.log(
      `equirectangular: height ${e.dh.toFixed(3)} steps, normal ${e.dn.toFixed(2)}, colour ${e.dc.toFixed(2)} levels off at most`,
    );
    // Half a step of rounding, and the float32 positions' 10⁻⁷ radii, a few hundredths of a step.
    expect(e.dh).toBeLessThan(0.55);
    expect(e.dn).toBeLessThan(0.55);
    expect(e.dc).toBeLessThan(0.55);
    // At each vertex's longitude and latitude, bilinearly read: within one step of its height,
    // plus the interpolation's own error, which the exact texels give.
    let worst = 0,
      interpolation = 0;
    for (let v = 0; v < vertices; v++) {
      const n = unit(mesh.position, 3 * v);
      const phi = Math.atan2(n[2]!, -n[0]!);
      const x = ((phi < 0 ? phi + 2 * Math.PI : phi) / (2 * Math.PI)) * 512 - 0.5,
        y = (Math.acos(Math.max(-1, Math.min(1, n[1]!))) / Math.PI) * 256 - 0.5;
      const height = Math.hypot(mesh.position[3 * v]!, mesh.position[3 * v + 1]!, mesh.position[3 * v + 2]!) - 1;
      const bound = Math.abs(bilinear(e.exact, 512, 256, x, y, true) - height);
      interpolation = Math.max(interpolation, bound);
      worst = Math.max(worst, Math.abs(bilinear(e.lift, 512, 256, x, y, true) - height) - bound);
    }
    console.log(
      `vertices: bilinear reads within ${(worst / e.step).toFixed(3)} steps past the interpolation's error (up to ${(interpolation / e.step).toFixed(0)} steps)`,
    );
    expect(worst / e.step).toBeLessThan(1);
    // The date line: the first and last columns differ no more than any two neighbouring columns.
    const columnStep = (a: number, b: number) => {
      let sum = 0;
      for (let j = 0; j < 256; j++) sum += Math.abs(e.lift[j * 512 + a]! - e.lift[j * 512 + b]!);
      return sum / 256;
    };
    const inside = Array.from({ length: 511 }, (_, i) => columnStep(i, i + 1)).reduce((m, d) => Math.max(m, d), 0);
    console.log(
      `date line: ${(columnStep(511, 0) / e.step).toFixed(1)} steps across it on average, neighbours at most ${(inside / e.step).toFixed(1)}`,
    );
    expect(columnStep(511, 0)).toBeLessThanOrEqual(inside);

    // The cube, faces of 64.
    const cube = await exportMapsOf(page, 256, 'cube');
    expect(Object.keys(cube)).toHaveLength(18);
    // One range for the six faces: the planet's, so one displacement scale serves them all.
    const ranges = new Set(CUBE.map(([name]) => cube[`height-${name}.png`]!.text['noise-lab:range']));
    expect(ranges.size).toBe(1);
    const faces = CUBE.map(([name, face]) => {
      const f = texelErrors(
        cube,
        `-${name}`,
        (i, j) => face((2 * (i + 0.5)) / 64 - 1, (2 * (j + 0.5)) / 64 - 1),
        surface,
      );
      expect(f.dh, name).toBeLessThan(0.55);
      expect(f.dn, name).toBeLessThan(0.55);
      expect(f.dc, name).toBeLessThan(0.55);
      return f;
    });
    // Where a direction lands: its face (the largest axis) and its continuous pixel there.
    const locate = (d: number[]): [number, number, number] => {
      for (let k = 0; k < 6; k++) {
        const [s0, t0] = [0.3, -0.2];
        const probe = CUBE[k]![1](s0, t0);
        const axis = probe.findIndex((c) => Math.abs(c) === 1);
        if (Math.sign(d[axis]!) !== probe[axis] || Math.abs(d[axis]!) < Math.max(...d.map(Math.abs))) continue;
        const q = d.map((c) => c / Math.abs(d[axis]!));
        // Solve face(s, t) = q for s and t: face is linear in each.
        const f = CUBE[k]![1];
        const base = f(0, 0),
          ds = f(1, 0).map((c, i) => c - base[i]!),
          dt = f(0, 1).map((c, i) => c - base[i]!);
        const s = q.reduce((sum, c, i) => sum + (c - base[i]!) * ds[i]!, 0);
        const t = q.reduce((sum, c, i) => sum + (c - base[i]!) * dt[i]!, 0);
        return [k, ((s + 1) / 2) * 64 - 0.5, ((t + 1) / 2) * 64 - 0.5];
      }
      throw new Error(`no face for ${d}`);
    };
    let cubeWorst = 0;
    for (let v = 0; v < vertices; v++) {
      const n = unit(mesh.position, 3 * v);
      const [k, x, y] = locate(n);
      const height = Math.hypot(mesh.position[3 * v]!, mesh.position[3 * v + 1]!, mesh.position[3 * v + 2]!) - 1;
      const bound = Math.abs(bilinear(faces[k]!.exact, 64, 64, x, y, false) - height);
      cubeWorst = Math.max(cubeWorst, Math.abs(bilinear(faces[k]!.lift, 64, 64, x, y, false) - height) - bound);
    }
    expect(cubeWorst / faces[0]!.step).toBeLessThan(1);
    // The shared edges: each edge texel against its neighbour across the edge, half a pixel past
    // it on the next face, no farther apart than texels side by side inside a face.
    let across = 0,
      pairs = 0,
      beside = 0;
    for (let k = 0; k < 6; k++) {
      const f = CUBE[k]![1];
      for (let j = 0; j < 64; j++)
        for (const [i, di] of [
          [0, -1],
          [63, 1],
        ] as const) {
          for (const [x, y, dx, dy] of [
            [i, j, di, 0],
            [j, i, 0, di],
          ] as const) {
            const over = f((2 * (x + dx + 0.5)) / 64 - 1, (2 * (y + dy + 0.5)) / 64 - 1);
            const [k2, x2, y2] = locate(unit(over));
            const here = faces[k]!.lift[y * 64 + x]!;
            const there = faces[k2]!.lift[Math.round(y2) * 64 + Math.round(x2)]!;
            across += Math.abs(here - there);
            beside += Math.abs(here - faces[k]!.lift[(y - dy) * 64 + (x - dx)]!);
            pairs++;
          }
        }
    }
    console.log(
      `cube edges: ${(across / pairs / faces[0]!.step).toFixed(1)} steps across on average, ${(beside / pairs / faces[0]!.step).toFixed(1)} beside`,
    );
    expect(across / pairs).toBeLessThan(1.5 * (beside / pairs));
  });

  test('your own GLSL leaves as the GPU computes it: Improved Noise written by hand exports the built-in planet', async ({
    page,
  }) => {
    test.setTimeout(120_000);
    await openApp(page, '?t=1&cloud.enabled=false');
    const { params: builtIn } = await exportGlb(page, 24, {});
    const builtInTexture = decode((await meshOf((await exportGlb(page, 24, {}, 256)).bytes)).texture!.getImage()!);
    const ran = await page.evaluate((c) => window.noiseLab!.app.custom.submit('planet', c), IMPROVED);
    expect(ran).toBe(true);
    const { bytes, params } = await exportGlb(page, 24, { 'planet.basis': 'custom' });
    expect((await validate(bytes)).errors).toBe(0);
    // Its texture, from the GPU's heights (and the GPU's colours between the poles' triangles):
    // the built-in's, but where a coast's step moves by the float32 heights' 10⁻⁷.
    const textured = (await exportGlb(page, 24, { 'planet.basis': 'custom' }, 256)).bytes;
    expect((await validate(textured)).errors).toBe(0);
    const texture = decode((await meshOf(textured)).texture!.getImage()!);
    let unlike = 0;
    for (let k = 0; k < texture.data.length; k += 3)
      if ([0, 1, 2].some((c) => Math.abs(texture.data[k + c]! - builtInTexture.data[k + c]!) > 1)) unlike++;
    console.log(`custom texture: ${unlike} of ${texture.data.length / 3} texels more than a level from the built-in's`);
    expect(unlike / (texture.data.length / 3)).toBeLessThan(0.001);
    // Its frame is the GPU's own search; the surface, the twins' Improved Noise.
    const frame = await page.evaluate((): SurfaceFrame => {
      const { app, params } = window.noiseLab!;
      const { uHeightFrame, uHeightLevels } = app.planet.levelUniforms;
      return {
        amplitude: params.planet.amplitude as number,
        centre: uHeightFrame.value[0]!,
        scale: uHeightFrame.value[1]!,
        levels: [...uHeightLevels.value],
        seaLevel: params.planet.seaLevel as number,
        palette: params.planet.palette as SurfaceFrame['palette'],
      };
    });
    const r = await readBack(bytes, params, frame, objectNoise(builtIn, 'planet').settings);
    console.log(
      `custom: position ${r.dp.toExponential(1)}, normal ${r.dn.toExponential(1)} rad, colour ${r.dc.toExponential(1)}`,
    );
    expect(r.dp).toBeLessThan(1e-5);
    expect(r.dn).toBeLessThan(1e-3);
    expect(r.dc).toBeLessThan(1e-3);
    expect(r.dh).toBeLessThan(1e-5);
    // Its maps too: each texel within about half a step or level of the built-in twins'.
    const maps = await exportMapsOf(page, 128, 'equirectangular');
    const e = texelErrors(
      maps,
      '',
      (i, j) => equirectangular(i, j, 128, 64),
      twinSurface(frame, objectNoise(builtIn, 'planet').settings),
    );
    console.log(
      `custom maps: height ${e.dh.toFixed(3)} steps, normal ${e.dn.toFixed(2)}, colour ${e.dc.toFixed(2)} levels`,
    );
    expect(Math.max(e.dh, e.dn, e.dc)).toBeLessThan(0.6);
  });

  test('makes every detail from 1 to 255 (655,362 vertices) and refuses others, says how far it is, refuses bad maps, and cancels at once', async ({
    page,
  }) => {
    test.setTimeout(180_000);
    await openApp(page, '?t=1&cloud.enabled=false');
    const out = await page.evaluate(async () => {
      const lab = window.noiseLab!;
      const errors: string[] = [];
      for (const options of [
        { detail: 0 },
        { detail: 256 },
        { detail: 2.5 },
        { colour: 'rgb' as 'vertex' },
        { size: 65 },
      ])
        await lab.exportPlanet(options).catch((e: Error) => errors.push(`${e.name}: ${e.message}`));
      for (const options of [{ size: 4100 }, { size: 60 }, { size: 66 }, { layout: 'sphere' as 'cube' }])
        await lab.exportMaps(options).catch((e: Error) => errors.push(`${e.name}: ${e.message}`));
      const progress: number[] = [];
      const smallest = await lab.exportPlanet({ detail: 1, onProgress: (f) => progress.push(f) });
      const start = performance.now();
      const largest = await lab.exportPlanet({ detail: 255, colour: 'vertex' });
      const ms = performance.now() - start;
      // With its texture, 4096 wide: the bake and the PNG besides.
      const texturedStart = performance.now();
      const textured = await lab.exportPlanet({ detail: 255 });
      const texturedMs = performance.now() - texturedStart;
      // Cancelled 50 ms in: how soon each promise gives up after the abort.
      const cancel = async (run: (signal: AbortSignal) => Promise<Blob>): Promise<[string, number]> => {
        const controller = new AbortController();
        const done = run(controller.signal);
        await new Promise((r) => setTimeout(r, 50));
        const at = performance.now();
        controller.abort(new DOMException('cancelled', 'AbortError'));
        return done.then(
          () => ['finished', performance.now() - at],
          (e: Error) => [`${e.name}: ${e.message}`, performance.now() - at],
        );
      };
      const mesh = await cancel((signal) => lab.exportPlanet({ detail: 220, colour: 'vertex', signal }));
      const maps = await cancel((signal) => lab.exportMaps({ size: 4096, signal }));
      // The largest's vertices, from its JSON chunk (45 MB stay in the page).
      const buffer = await largest.arrayBuffer();
      const json = JSON.parse(
        new TextDecoder().decode(new Uint8Array(buffer, 20, new DataView(buffer).getUint32(12, true))),
      );
      const vertices = json.accessors[json.meshes[0].primitives[0].attributes.POSITION].count as number;
      return {
        errors,
        progress,
        sizes: [smallest.size, largest.size, textured.size],
        ms,
        texturedMs,
        mesh,
        maps,
        vertices,
      };
    });
    console.log(
      `detail 255: ${out.sizes[1]} bytes in ${out.ms.toFixed(0)} ms, textured ${out.sizes[2]} bytes in ${out.texturedMs.toFixed(0)} ms; cancelled after ${out.mesh[1].toFixed(0)} ms (mesh), ${out.maps[1].toFixed(0)} ms (maps)`,
    );
    expect(
      out.errors
        .slice(0, 3)
        .every((e) => /^RangeError: exportPlanet: detail must be a whole number from 1 to 255/.test(e)),
    ).toBe(true);
    expect(out.errors[3]).toBe(`RangeError: exportPlanet: colour must be 'texture' or 'vertex', not "rgb"`);
    expect(out.errors[4]).toBe(
      "RangeError: exportPlanet: the texture's size must be an even whole number of pixels from 64 to 4096, not 65",
    );
    expect(
      out.errors
        .slice(5, 8)
        .every((e) =>
          /^RangeError: exportMaps: size must be a whole number of pixels from 64 to 4096, a multiple of 4/.test(e),
        ),
    ).toBe(true);
    expect(out.errors[8]).toBe(`RangeError: exportMaps: layout must be 'equirectangular' or 'cube', not "sphere"`);
    // Up, ending at 1.
    expect(out.progress.every((f, i) => f >= (out.progress[i - 1] ?? 0) && f <= 1)).toBe(true);
    expect(out.progress.at(-1)).toBe(1);
    expect(out.vertices).toBe(655_362);
    for (const [what, took] of [out.mesh, out.maps]) {
      expect(what).toBe('AbortError: cancelled');
      // The worker ends with the abort: not the rest of the work first.
      expect(took).toBeLessThan(250);
    }
  });

  test('the panel: Export planet (.glb) at Mesh detail and Save planet maps in Map layout at Size, again and again; a click while one runs cancels it, quietly', async ({
    page,
  }) => {
    test.setTimeout(120_000);
    await openApp(
      page,
      '?t=1&cloud.enabled=false&export.detail=8&export.size=67&export.layout=cube&export.colour=vertex',
      {
        panel: true,
      },
    );
    const click = (property: string) =>
      page.evaluate(
        (p) =>
          window
            .noiseLab!.gui.controllersRecursive()
            .find((c) => c.property === p)!
            .domElement.querySelector('button')!
            .click(),
        property,
      );
    const saved = async (property: string) => {
      const download = page.waitForEvent('download', { timeout: 60_000 });
      await click(property);
      const file = await download;
      return { name: file.suggestedFilename(), bytes: new Uint8Array(readFileSync((await file.path())!)) };
    };
    for (let n = 0; n < 2; n++) {
      const glb = await saved('exportPlanet');
      expect(glb.name).toBe('noise-lab-planet.glb');
      expect((await meshOf(glb.bytes)).position.length / 3).toBe(10 * 9 ** 2 + 2);
      const zip = await saved('exportMaps');
      expect(zip.name).toBe('noise-lab-planet-maps-cube.zip');
      const files = unzipSync(zip.bytes);
      expect(Object.keys(files)).toHaveLength(18);
      // Size 67, down to 64: faces of 16.
      expect(decode(files['color-pz.png']!).width).toBe(16);
    }
    // Mesh colour: a texture as fine as the mesh, four texels to a vertex's step round the
    // equator (205 at detail 8, up to 256), in place of the vertices' colours.
    await page.evaluate(() => window.noiseLab!.set('export.colour', 'texture'));
    const textured = await meshOf((await saved('exportPlanet')).bytes);
    expect(textured.color).toBeUndefined();
    expect(decode(textured.texture!.getImage()!)).toMatchObject({ width: 256, height: 128 });
    // A large export, cancelled by a second click: no file, no message, the button as it was.
    await page.evaluate(() => window.noiseLab!.set('export.detail', 220));
    let downloads = 0;
    page.on('download', () => downloads++);
    const button = page.locator('.lil-controller', { hasText: /Export planet|Cancel/ });
    await click('exportPlanet');
    await expect(button).toContainText(/Cancel \d+%/);
    await click('exportPlanet');
    await expect(button).toContainText('Export planet (.glb)', { timeout: 2000 });
    await page.waitForTimeout(3000);
    expect(downloads).toBe(0);
    await expect(page.locator('#message')).toBeHidden();
  });

  // The share of the planet's pixels more than 2 levels off the live planet's, at most. The
  // texture, 4096 wide at detail 160 (textureWidth), holds the view's colours texel by texel: 99% for every palette (the
  // terrain's coast, finer than a texel in places, is 0.98% off). Vertex colours blend across a
  // triangle where the palette steps or turns fast: the terrain's coast, a line about a triangle
  // wide (3.1% at detail 160), and the cosine's steep bands (1.4%). See docs/exports.md.
  const MATCH = {
    texture: { terrain: 0.01, cosine: 0.01, 'gas giant': 0.01, lunar: 0.01 },
    vertex: { terrain: 0.04, cosine: 0.02, 'gas giant': 0.01, lunar: 0.01 },
  } as const;
  const PALETTES = ['terrain', 'cosine', 'gas giant', 'lunar'] as const;
  test("the export matches the view: drawn in place of the live planet, its texture within 2 levels at 99% of the planet's pixels for every palette; vertex colours, at 96% on the terrain's coasts and 98% on the cosine's bands", async ({
    page,
  }) => {
    test.setTimeout(240_000);
    await page.setViewportSize({ width: 640, height: 360 });
    await openApp(page, '?t=2&cloud.enabled=false&planet.detail=160');
    for (const palette of PALETTES) {
      await page.evaluate((p) => {
        window.noiseLab!.set('planet.palette', p);
        return window.noiseLab!.renderAt(2);
      }, palette);
      const live = await shoot(page);
      await page.evaluate(() => {
        window.noiseLab!.set('planet.enabled', false);
        return window.noiseLab!.renderAt(2);
      });
      const empty = await shoot(page);
      const planet = differenceMask(live, empty, 2);
      const pixels = planet.reduce((n, m) => n + m, 0);
      expect(pixels).toBeGreaterThan(20_000);
      for (const colour of ['texture', 'vertex'] as const) {
        await page.evaluate(async (c) => {
          const lab = window.noiseLab!;
          lab.set('planet.enabled', true);
          await lab.previewPlanet(await lab.exportPlanet({ detail: 160, colour: c }));
          await lab.renderAt(2);
        }, colour);
        // In place of the live planet: its own surface stops drawing while the file's shows, its
        // texture wrapped as the file's sampler says (three's Repeat round, ClampToEdge at the poles).
        expect(
          await page.evaluate(() => {
            const planet = window.noiseLab!.app.planet.mesh;
            const shown = planet.getObjectByName('planet-preview') as THREE.Mesh<
              THREE.BufferGeometry,
              THREE.ShaderMaterial
            >;
            const map = shown.material.uniforms.uBaseColor!.value as THREE.Texture | null;
            return [planet.material.visible, shown.type, map && [map.wrapS, map.wrapT]];
          }),
        ).toEqual([false, 'Mesh', colour === 'texture' ? [1000, 1001] : null]);
        const imported = await shoot(page);
        await page.evaluate(async () => {
          await window.noiseLab!.previewPlanet(null);
          await window.noiseLab!.renderAt(2);
        });
        if (process.env.SAVE_SHOTS)
          for (const [n, png] of Object.entries({ live, empty, [colour]: imported }))
            writeFileSync(`test-results/match-${palette}-${n}.png`, PNG.sync.write(png));
        const differs = differenceMask(live, imported, 2);
        let off = 0;
        for (let i = 0; i < planet.length; i++) if (planet[i]) off += differs[i]!;
        console.log(
          `${palette}, ${colour}: ${pixels} planet pixels, ${off} (${((100 * off) / pixels).toFixed(2)}%) more than 2 levels off`,
        );
        expect(off / pixels, `${palette}, ${colour}`).toBeLessThan(MATCH[colour][palette]);
        // The preview is gone again: the live planet draws as before.
        expect(differenceMask(live, await shoot(page), 0).some((m) => m === 1)).toBe(false);
      }
    }
  });

  test("opens in a plain three.js page: three's GLTFLoader reads the mesh, indexed, its texture sRGB, lit", async ({
    page,
  }) => {
    test.setTimeout(120_000);
    await openApp(page, '?t=1&cloud.enabled=false');
    const { bytes } = await exportGlb(page, 160, {}, 2048);
    const vertices = (await meshOf(bytes)).position.length / 3;
    // The page and three's own modules, served beside the app as a static site would.
    await page.route('**/viewer/**', (route) => {
      const path = new URL(route.request().url()).pathname.replace(/.*\/viewer\//, '');
      if (path === 'planet.glb') return route.fulfill({ body: Buffer.from(bytes), contentType: 'model/gltf-binary' });
      const file = path.startsWith('vendor/three/')
        ? `node_modules/three/${path.slice('vendor/three/'.length)}`
        : 'tests/e2e/fixtures/glb-viewer.html';
      if (!existsSync(file)) return route.fulfill({ status: 404 });
      return route.fulfill({
        body: readFileSync(file),
        contentType: file.endsWith('.js') ? 'text/javascript' : 'text/html',
      });
    });
    const pictures = process.env.DOCS_PICTURES === '1';
    await page.setViewportSize(pictures ? { width: 1280, height: 720 } : { width: 480, height: 270 });
    await page.goto('viewer/index.html');
    await page.waitForFunction(() => document.body.dataset.ready === '1');
    const found = await page.evaluate(() =>
      (window as unknown as { show(url: string): Promise<Record<string, unknown>> }).show('planet.glb'),
    );
    expect(found).toMatchObject({
      vertices,
      indexed: true,
      attributes: ['_height', '_sea', 'normal', 'position', 'uv'],
      vertexColors: false,
      map: { width: 2048, height: 1024, colorSpace: 'srgb' },
    });
    expect((found.extras as { detail: number }).detail).toBe(160);
    if (process.env.SAVE_SHOTS)
      for (const [name, at] of Object.entries({ pole: [0, 2.2, 0.001], dateline: [-2.2, 0, 0] })) {
        await page.evaluate((p) => (window as unknown as { lookFrom(...p: number[]): void }).lookFrom(...p), at);
        writeFileSync(`test-results/viewer-${name}.png`, await page.locator('canvas').screenshot());
      }
    await page.evaluate(() => (window as unknown as { lookFrom(...p: number[]): void }).lookFrom(0.6, 0.9, 4.2));
    const png = PNG.sync.read(await page.locator('canvas').screenshot());
    if (pictures) writeFileSync('docs/exports-planet-viewer.png', PNG.sync.write(png));
    // The terrain's colours: deep blue sea and green land both, lit.
    let sea = 0,
      land = 0;
    for (let i = 0; i < png.data.length; i += 4) {
      const [r, g, b] = [png.data[i]!, png.data[i + 1]!, png.data[i + 2]!];
      if (b > 40 && b > 1.5 * r && b > g) sea++;
      if (g > 40 && g > 1.2 * r && g > 1.2 * b) land++;
    }
    const pixels = png.width * png.height;
    console.log(`viewer: ${((100 * sea) / pixels).toFixed(1)}% sea, ${((100 * land) / pixels).toFixed(1)}% land`);
    expect(sea / pixels).toBeGreaterThan(0.02);
    expect(land / pixels).toBeGreaterThan(0.02);
  });
});
