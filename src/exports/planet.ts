// "Export planet (.glb)": the displaced, coloured icosphere as the view draws it, written as
// binary glTF by glTF-Transform (three's GLTFExporter would keep the three classes it uses,
// animation and skinning among them, in the first load). A built-in basis's surface comes from
// the float64 twins, the user's GLSL's from the GPU (the bake's values read back); a worker
// builds the surface (src/exports/surface-worker.ts), so the page stays responsive and a cancel
// ends it.
import * as THREE from 'three';
import type { NoiseLab } from '../app/app';
import { objectNoise } from '../model/object-noise';
import { equirectangularDirection, seamlessUvs } from '../model/map-directions';
import { MAX_MESH_DETAIL, MESH_COLOURS } from '../model/params';
import { srgbBytes } from '../model/planet-surface';
import type { BakeMesh } from '../model/planet-texture';
import type { SurfaceFrame } from '../model/planet-surface';
import { icosphere } from '../planet/planet';
import { encodePng } from './encode';
import { isPixelSize, PIXEL_SIZES } from './size';
import type { BakeRequest, SurfaceRequest, SurfaceResult } from './surface-worker';

export interface ExportPlanetOptions {
  /** The icosphere's division, as the panel's Detail: 1 to MAX_MESH_DETAIL. Default: the Export folder's Mesh detail. */
  detail?: number;
  /** 'texture': an equirectangular base-colour texture and TEXCOORD_0; 'vertex': linear COLOR_0. Default: the Export folder's Mesh colour. */
  colour?: (typeof MESH_COLOURS)[number];
  /** The texture's width in pixels, even, 64 to 4096 (its height is half). Default: textureWidth(detail), as fine as the mesh. */
  size?: number;
  /** Called with the share done, 0 to 1. */
  onProgress?: (fraction: number) => void;
  /** Aborting it ends the export: the promise rejects with an AbortError. */
  signal?: AbortSignal;
}

/**
 * The texture's width at a detail: four texels to each step between vertices round the equator
 * (the icosahedron's edge, 1.107 rad, in detail + 1 steps), up to a power of two, 64 to 4096.
 * 4096 from detail 90: a coast finer than a triangle still has texels to step in.
 */
export const textureWidth = (detail: number): number =>
  Math.min(
    PIXEL_SIZES[1],
    Math.max(PIXEL_SIZES[0], 2 ** Math.ceil(Math.log2((4 * 2 * Math.PI * (detail + 1)) / 1.1071487))),
  );

/** An icosphere's vertices at a detail: ten faces' grids of (detail + 1)² and two poles. */
export const meshVertices = (detail: number): number => 10 * (detail + 1) ** 2 + 2;

/** What the planet's surface is drawn with now (src/model/planet-surface.ts). */
export function surfaceFrame(app: NoiseLab): SurfaceFrame {
  const planet = app.planet;
  planet.prepareLevels();
  const p = app.store.params.planet;
  const [centre, scale] = planet.levelUniforms.uHeightFrame.value;
  return {
    amplitude: p.amplitude as number,
    centre: centre!,
    scale: scale!,
    levels: [...planet.levelUniforms.uHeightLevels.value],
    seaLevel: p.seaLevel as number,
    palette: p.palette as SurfaceFrame['palette'],
  };
}

/**
 * (h, ∂h/∂x, ∂h/∂y, ∂h/∂z) at unit points, as the planet's bake computes them for its vertices,
 * read back: how the user's GLSL leaves the page. Null without float render targets.
 */
function gpuHeights(app: NoiseLab, points: Float32Array): Float32Array | null {
  const material = app.planet.bakeMaterial;
  if (!material) return null;
  const count = points.length / 3;
  // As wide as the GPU allows, up to 4096: a 4096 × 2048 map's points then fill 2048 rows.
  const largest = app.renderer.capabilities.maxTextureSize;
  const width = Math.min(4096, largest);
  const rows = Math.ceil(count / width);
  if (rows > largest)
    throw new RangeError(
      `exportPlanet: this GPU reads back at most ${(width * largest).toLocaleString('en')} points of your own GLSL at once, not ${count.toLocaleString('en')}: choose a smaller size or detail`,
    );
  const target = new THREE.WebGLRenderTarget(width, rows, {
    type: THREE.FloatType,
    depthBuffer: false,
    minFilter: THREE.NearestFilter,
    magFilter: THREE.NearestFilter,
    generateMipmaps: false,
  });
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(points, 3));
  const scene = new THREE.Scene();
  const cloud = new THREE.Points(geometry, material);
  cloud.frustumCulled = false;
  scene.add(cloud);
  const out = new Float32Array(4 * width * rows);
  const renderer = app.renderer;
  const previous = renderer.getRenderTarget();
  const { uBakeWidth, uBakeSize } = material.uniforms;
  const own = [uBakeWidth.value, uBakeSize.value.clone()] as const;
  try {
    uBakeWidth.value = width;
    uBakeSize.value.set(width, rows);
    renderer.setRenderTarget(target);
    renderer.render(scene, new THREE.Camera());
    renderer.readRenderTargetPixels(target, 0, 0, width, rows, out);
  } finally {
    renderer.setRenderTarget(previous);
    uBakeWidth.value = own[0];
    uBakeSize.value.copy(own[1]);
    geometry.dispose();
    target.dispose();
  }
  return out.subarray(0, 4 * count);
}

/** The surface of the planet as drawn now, at `unit`'s vertices: the twins' for a built-in basis, the GPU's for the user's GLSL. */
export async function planetSurface(
  app: NoiseLab,
  unit: Float32Array,
  options: Pick<ExportPlanetOptions, 'onProgress' | 'signal'> = {},
): Promise<
  Required<Omit<SurfaceResult, 'progress' | 'error' | 'texture'>> & { frame: SurfaceFrame; source: 'twins' | 'gpu' }
> {
  const frame = surfaceFrame(app);
  const noise = objectNoise(app.store.params, 'planet');
  const request: SurfaceRequest = { unit, frame };
  if (noise.code === null) request.settings = noise.settings;
  else {
    const jets = gpuHeights(app, unit);
    if (!jets)
      throw new Error('exportPlanet: your own GLSL is read back from a float render target, which this GPU lacks');
    request.jets = jets;
  }
  const result = await surfaceWorker(request, options);
  return {
    position: result.position!,
    normal: result.normal!,
    color: result.color!,
    sea: result.sea!,
    height: result.height!,
    frame,
    source: noise.code === null ? 'twins' : 'gpu',
  };
}

/** One request to a surface worker of its own, which ends with it (or with the signal). */
async function surfaceWorker(
  request: SurfaceRequest | BakeRequest,
  options: Pick<ExportPlanetOptions, 'onProgress' | 'signal'>,
): Promise<SurfaceResult> {
  options.signal?.throwIfAborted();
  const worker = new Worker(new URL('./surface-worker.ts', import.meta.url), { type: 'module' });
  try {
    const result = await new Promise<SurfaceResult>((resolve, reject) => {
      const abort = (): void => reject(options.signal!.reason);
      options.signal?.addEventListener('abort', abort, { once: true });
      worker.onmessage = (e: MessageEvent<SurfaceResult>) => {
        if (e.data.progress !== undefined) options.onProgress?.(e.data.progress);
        else {
          options.signal?.removeEventListener('abort', abort);
          resolve(e.data);
        }
      };
      worker.onerror = (e) => reject(new Error(`exportPlanet: the surface's worker failed: ${e.message}`));
      worker.postMessage(request);
    });
    if (result.error) throw new Error(`exportPlanet: ${result.error}`);
    return result;
  } finally {
    worker.terminate();
  }
}

/**
 * The .glb's texture, w × h, sRGB-encoded: the view's colours baked from the mesh's heights
 * (model/planet-texture.ts); a texel no triangle holds takes the surface's own colour there.
 */
async function bakedTexture(
  app: NoiseLab,
  mesh: BakeMesh,
  frame: SurfaceFrame,
  [w, h]: [number, number],
  options: Pick<ExportPlanetOptions, 'signal' | 'onProgress'>,
): Promise<Uint8Array> {
  const rgb = (await surfaceWorker({ bake: { mesh, frame, width: w, height: h } }, options)).texture!;
  const gaps: number[] = [];
  for (let k = 0; k < w * h; k++) if (Number.isNaN(rgb[3 * k]!)) gaps.push(k);
  if (gaps.length > 0) {
    const unit = new Float32Array(3 * gaps.length);
    gaps.forEach((k, g) => unit.set(equirectangularDirection(k % w, Math.floor(k / w), w, h), 3 * g));
    const own = await planetSurface(app, unit, { signal: options.signal });
    gaps.forEach((k, g) => rgb.set(own.color.subarray(3 * g, 3 * g + 3), 3 * k));
  }
  return srgbBytes(rgb);
}

/** The .glb of the planet at `detail`: an indexed mesh with positions, normals, its colour (a texture or linear vertex colours), and its sea and heights. */
export async function exportPlanet(app: NoiseLab, options: ExportPlanetOptions = {}): Promise<Blob> {
  const own = app.store.params.export;
  const detail = options.detail ?? (own.detail as number);
  if (typeof detail !== 'number' || !Number.isInteger(detail) || detail < 1 || detail > MAX_MESH_DETAIL)
    throw new RangeError(
      `exportPlanet: detail must be a whole number from 1 to ${MAX_MESH_DETAIL} (${meshVertices(MAX_MESH_DETAIL).toLocaleString('en')} vertices), not ${String(detail)}`,
    );
  const colour = options.colour ?? (own.colour as (typeof MESH_COLOURS)[number]);
  if (!MESH_COLOURS.includes(colour))
    throw new RangeError(`exportPlanet: colour must be 'texture' or 'vertex', not ${JSON.stringify(colour)}`);
  const size = options.size ?? textureWidth(detail);
  const textured = colour === 'texture';
  if (textured && !isPixelSize(size, 2))
    throw new RangeError(
      `exportPlanet: the texture's size must be an even whole number of pixels from 64 to 4096, not ${String(size)}`,
    );
  let geometry: THREE.BufferGeometry;
  try {
    geometry = icosphere(detail);
  } catch (err) {
    if (err instanceof RangeError)
      throw new RangeError(
        `exportPlanet: this page cannot hold a mesh of ${meshVertices(detail).toLocaleString('en')} vertices: choose a lower detail`,
      );
    throw err;
  }
  const progress = options.onProgress;
  try {
    const unit = geometry.getAttribute('position').array as Float32Array;
    const [w, h] = [size, size / 2];
    // The surface is most of the work, with the texture's bake after it; the writing, the rest.
    const share = textured ? 0.6 : 0.9;
    const surface = await planetSurface(app, unit, {
      signal: options.signal,
      onProgress: (f) => progress?.(share * f),
    });
    const { Document, TextureInfo, WebIO } = await import('@gltf-transform/core');
    options.signal?.throwIfAborted();
    const doc = new Document();
    doc.getRoot().getAsset().generator = 'Noise Lab';
    const buffer = doc.createBuffer();
    const accessor = (type: 'SCALAR' | 'VEC2' | 'VEC3', array: Float32Array | Uint32Array) =>
      doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
    const material = doc.createMaterial('planet').setRoughnessFactor(1).setMetallicFactor(0);
    const primitive = doc.createPrimitive().setMaterial(material);
    const vertex = {
      POSITION: [surface.position, 3],
      NORMAL: [surface.normal, 3],
      COLOR_0: [surface.color, 3],
      _SEA: [surface.sea, 1],
      _HEIGHT: [surface.height, 1],
    } as const;
    if (textured) {
      // The date line and the poles split their vertices (model/map-directions.ts).
      const split = seamlessUvs(unit, geometry.getIndex()!.array);
      for (const [name, [array, k]] of Object.entries(vertex)) {
        if (name === 'COLOR_0') continue;
        const out = new Float32Array(k * split.from.length);
        split.from.forEach((v, i) => out.set(array.subarray(k * v, k * v + k), k * i));
        primitive.setAttribute(name, accessor(k === 3 ? 'VEC3' : 'SCALAR', out));
      }
      primitive.setIndices(accessor('SCALAR', split.index)).setAttribute('TEXCOORD_0', accessor('VEC2', split.uv));
      const mesh = { unit, height: surface.height, ...split };
      const rgb = await bakedTexture(app, mesh, surface.frame, [w, h], {
        signal: options.signal,
        onProgress: (f) => progress?.(0.6 + 0.3 * f),
      });
      const text = {
        Software: 'Noise Lab',
        Description: 'Noise Lab planet: the albedo planet.frag lights, sRGB-encoded',
      };
      const png = (await encodePng({ width: w, height: h, bits: 8, topFirst: true, rgb, text }, 'exportPlanet')).png;
      options.signal?.throwIfAborted();
      material.setBaseColorTexture(doc.createTexture('planet').setImage(png).setMimeType('image/png'));
      // Around the longitudes it repeats; from pole to pole it does not.
      material
        .getBaseColorTextureInfo()!
        .setWrapS(TextureInfo.WrapMode.REPEAT!)
        .setWrapT(TextureInfo.WrapMode.CLAMP_TO_EDGE!);
    } else {
      primitive.setIndices(accessor('SCALAR', geometry.getIndex()!.array as Uint32Array));
      for (const [name, [array, k]] of Object.entries(vertex))
        primitive.setAttribute(name, accessor(k === 3 ? 'VEC3' : 'SCALAR', array));
    }
    const s = objectNoise(app.store.params, 'planet').settings;
    const mesh = doc
      .createMesh('planet')
      .addPrimitive(primitive)
      .setExtras({
        noiseLab: {
          detail,
          colour: textured ? `texture ${w} × ${h}` : 'vertex',
          heights: surface.source,
          frame: surface.frame,
          noise: `${s.basis} ${s.fractal}, ${s.octaves} octaves, frequency ${s.frequency}, seed ${s.seed}`,
        },
      });
    doc.createScene('planet').addChild(doc.createNode('planet').setMesh(mesh));
    const glb = await new WebIO().writeBinary(doc);
    options.signal?.throwIfAborted();
    progress?.(1);
    return new Blob([glb as Uint8Array<ArrayBuffer>], { type: 'model/gltf-binary' });
  } finally {
    geometry.dispose();
  }
}
