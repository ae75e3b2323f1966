// Builds the planet's surface off the main thread (src/exports/planet.ts): for a built-in basis,
// each vertex's height and gradient from the float64 twins; for the user's GLSL, those the GPU
// computed. Then planet.vert's displacement, normal and the palette's colour, by the twins of
// src/model/planet-surface.ts. It bakes the .glb's texture too (src/model/planet-texture.ts).
// The page stays responsive, and a cancelled export ends the worker.
import { fbmD, type Fbm } from '../noise/fbm';
import { permutationTable } from '../noise/perlin';
import { displace, linearAlbedo, planetAlbedo, type SurfaceFrame } from '../model/planet-surface';
import { bakeTexture, type BakeMesh } from '../model/planet-texture';

/** The texture to bake from a surface already made: its mesh, frame and size. */
export interface BakeRequest {
  bake: { mesh: BakeMesh; frame: SurfaceFrame; width: number; height: number };
}

export interface SurfaceRequest {
  /** The icosphere's unit vertices, as the vertex shader reads them (float32). */
  unit: Float32Array;
  frame: SurfaceFrame;
  /** A built-in basis: its fractal's settings, for the twins. */
  settings?: Omit<Fbm, 'perm'>;
  /** The user's GLSL: (h, ∂h/∂x, ∂h/∂y, ∂h/∂z) a vertex, from the GPU. */
  jets?: Float32Array;
}

export interface SurfaceResult {
  /** How far it is, 0 to 1, while it works. */
  progress?: number;
  position?: Float32Array;
  normal?: Float32Array;
  /** Linear RGB, as glTF's COLOR_0 is. */
  color?: Float32Array;
  /** 1 where the terrain's sea covers the vertex, else 0. */
  sea?: Float32Array;
  /** The heights before the sea is flattened, for the maps. */
  height?: Float32Array;
  /** A bake's linear colours, NaN where no triangle holds the texel. */
  texture?: Float32Array;
  error?: string;
}

/** Vertices between progress reports. */
const CHUNK = 1 << 14;

self.onmessage = (e: MessageEvent<SurfaceRequest | BakeRequest>) => {
  const post = (r: SurfaceResult, transfer: Transferable[] = []): void =>
    (self as unknown as Worker).postMessage(r, transfer);
  try {
    if ('bake' in e.data) {
      const { mesh, frame, width, height } = e.data.bake;
      const texture = bakeTexture(mesh, frame, width, height, (progress) => post({ progress }));
      post({ texture }, [texture.buffer]);
      return;
    }
    const { unit, frame, settings, jets } = e.data;
    const count = unit.length / 3;
    const fbm = settings ? { ...settings, perm: permutationTable(settings.seed ?? 0) } : null;
    const [position, normal, color] = [0, 0, 0].map(() => new Float32Array(3 * count)) as [
      Float32Array,
      Float32Array,
      Float32Array,
    ];
    const sea = new Float32Array(count);
    const height = new Float32Array(count);
    const n = [0, 0, 0];
    for (let start = 0; start < count; start += CHUNK) {
      for (let v = start; v < Math.min(count, start + CHUNK); v++) {
        // planet.vert normalises the attribute; the unit vertices are already unit, to float32.
        const length = Math.hypot(unit[3 * v]!, unit[3 * v + 1]!, unit[3 * v + 2]!);
        for (let i = 0; i < 3; i++) n[i] = unit[3 * v + i]! / length;
        const jet = fbm ? fbmD(n[0]!, n[1]!, n[2]!, fbm) : Array.from(jets!.subarray(4 * v, 4 * v + 4));
        const point = displace(n, jet, frame);
        position.set(point.position, 3 * v);
        normal.set(point.normal, 3 * v);
        color.set(linearAlbedo(planetAlbedo(jet[0]!, n, frame)), 3 * v);
        sea[v] = point.sea ? 1 : 0;
        height[v] = jet[0]!;
      }
      post({ progress: Math.min(count, start + CHUNK) / count });
    }
    post({ position, normal, color, sea, height }, [
      position.buffer,
      normal.buffer,
      color.buffer,
      sea.buffer,
      height.buffer,
    ]);
  } catch (err) {
    post({ error: err instanceof Error ? err.message : String(err) });
  }
};
