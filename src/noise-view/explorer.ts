import * as THREE from 'three';
import { COMPARES, NOISE_INPUTS, tilePeriod } from '../model/params';
import { paletteLevels } from '../gpu/palette-levels';
import { PermTextures, setDefine } from '../gpu/perm-texture';
import { followNoise, noiseUniforms } from '../gpu/material';
import { MAX_OCTAVES } from '../noise/glsl';
import { SOURCES, type Source } from '../model/object-noise';
import { layerShell } from '../model/cloud-shape';
import { shaders } from '../shaders';
import { all, type ParamStore, type Unsubscribe } from '../model/store';

/** The largest stored slice a side, in texels (64 texels a cell × 32 cells would be 2048). */
const MAX_STORED = 2048;

/** The cloud's uniforms the noise view reads with its noise. */
export interface CloudShared {
  uOctaveOffset: { value: THREE.Vector3[] };
  uNoiseMean: { value: number };
  uNoiseSpread: { value: number };
  uClimate: { value: number[] };
}

/** The view's own uniforms, which both sources' materials share. */
function viewUniforms(store: ParamStore) {
  return {
    ...store.uniforms('explorer'),
    uResolution: { value: new THREE.Vector2(1, 1) },
    uCentre: { value: new THREE.Vector2() },
    uStored: { value: null as THREE.Texture | null },
    uStoredCells: { value: 1 },
    uRegionOrigin: { value: new THREE.Vector2() },
    uRegionStep: { value: 1 },
    uSurfaceRadius: { value: 1 },
  };
}

/** What storing the slice costs and loses, for the readout; null when nothing is stored. */
export interface StoredInfo {
  texels: number;
  bytes: number;
  maxError: number;
}

/**
 * The noise view: a 2D slice of the planet's or the cloud's noise, drawn by explorer.frag with
 * that object's own uniforms, defines, period and Perlin tables, so it is exactly that noise. The
 * cloud's drifts with time: its material reads the cloud's octave offsets.
 *
 * With Storage `baked` and a period set, the slice over one period is stored in a float texture
 * (explorer.texels a cell) and read back filtered, and its largest error is measured once a bake.
 */
export class Explorer {
  private readonly materials: Record<Source, THREE.ShaderMaterial>;
  private readonly perms: PermTextures[] = [];
  private readonly mesh: THREE.Mesh<THREE.PlaneGeometry, THREE.ShaderMaterial>;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.Camera();
  private readonly shared: ReturnType<typeof viewUniforms>;
  private readonly listening: Unsubscribe[] = [];
  private storedTarget: THREE.WebGLRenderTarget | null = null;
  private storeDirty = true;
  /** The stored slice's size and error, once measured. */
  stored: StoredInfo | null = null;
  onStored: ((info: StoredInfo) => void) | null = null;
  private lastTime = NaN;
  private readonly prepareLevels = {} as Record<Source, () => void>;

  /**
   * `centre` says where on the canvas (CSS pixels from the top left) the view's centre goes: the
   * scene's framing, clear of the panel and the overlays.
   */
  /** `cloud`: the cloud's own uniforms the view shares: its octaves' offsets, and for the layer's bands its noise's standardisation and climate table. */
  constructor(
    private readonly store: ParamStore,
    cloud: CloudShared,
    readonly canStore: boolean,
    private readonly centre: () => { x: number; y: number },
  ) {
    this.shared = viewUniforms(store);
    this.listening.push(store.bindUniforms('explorer', this.shared));
    // The palette is the planet's, whichever source is shown.
    const palette = store.uniforms('planet');
    this.listening.push(store.bindUniforms('planet', palette));
    const make = (source: Source): THREE.ShaderMaterial => {
      const perm = new PermTextures(store.params[source].seed as number);
      this.perms.push(perm);
      const noise = noiseUniforms(store, source, perm);
      const levels = paletteLevels(store, source);
      this.prepareLevels[source] = levels.prepare;
      const own = { ...noise.uniforms, ...levels.uniforms };
      this.listening.push(noise.stop, levels.stop);
      const material = new THREE.ShaderMaterial({
        name: `explorer-${source}`,
        glslVersion: THREE.GLSL3,
        vertexShader: shaders.explorer.vertex,
        fragmentShader: shaders.explorer.fragment,
        uniforms: {
          ...this.shared,
          uPalette: palette.uPalette,
          uSeaLevel: palette.uSeaLevel,
          ...own,
          ...(source === 'cloud'
            ? cloud
            : { uOctaveOffset: { value: Array.from({ length: MAX_OCTAVES }, () => new THREE.Vector3()) } }),
        },
        defines: store.defines(source),
        depthTest: false,
        depthWrite: false,
      });
      this.listening.push(followNoise(store, source, material, perm));
      return material;
    };
    this.materials = { planet: make('planet'), cloud: make('cloud') };
    this.mesh = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), this.materials.planet);
    this.mesh.frustumCulled = false;
    this.scene.add(this.mesh);
    // The difference layer compiles the function compared with into the source's material.
    const compare = (): void => {
      const on = store.params.explorer.layer === 'difference';
      for (const source of SOURCES) {
        setDefine(
          this.materials[source],
          'COMPARE_BASIS',
          on ? COMPARES.indexOf(store.params[source].compare as (typeof COMPARES)[number]) : undefined,
        );
      }
    };
    compare();
    this.listening.push(store.on('explorer.layer', compare), ...SOURCES.map((s) => store.on(`${s}.compare`, compare)));
    // The layer's sphere shows its climate bands, as the deck has them, while they are on.
    const bands = (): void => {
      const p = store.params;
      setDefine(
        this.materials.cloud,
        'CLIMATE_BANDS',
        p.cloud.shape === 'layer' && p.explorer.surface === 'sphere' && (p.cloud.bands as number) > 0 ? '' : undefined,
      );
    };
    bands();
    this.listening.push(...['cloud.shape', 'cloud.bands', 'explorer.surface'].map((path) => store.on(path, bands)));
    const restore = (): void => void (this.storeDirty = true);
    for (const source of SOURCES)
      for (const k of NOISE_INPUTS) this.listening.push(store.on(`${source}.${k}`, restore));
    for (const path of [
      'explorer.source',
      'explorer.z',
      'explorer.texels',
      'explorer.storage',
      'explorer.layer',
      'planet.compare',
      'cloud.compare',
      'animation.loop',
    ])
      this.listening.push(store.on(path, restore));
  }

  get source(): Source {
    return this.store.params.explorer.source as Source;
  }

  /** The period the source's noise tiles with, in cells; 0 when it does not tile. */
  get period(): number {
    return tilePeriod(this.store.params[this.source]);
  }

  /** Whether the slice is read from the stored texture: asked for, a period set, float targets, a plane. */
  get storing(): boolean {
    const e = this.store.params.explorer;
    return e.storage === 'baked' && e.surface === 'plane' && this.period > 0 && this.canStore;
  }

  /** The radius of the sphere the view unrolls: the planet's surface, or the middle of the cloud layer's shell. */
  get surfaceRadius(): number {
    return this.surfaceRadiusOf(this.source);
  }

  /** The same for either source. */
  surfaceRadiusOf(source: Source): number {
    if (source !== 'cloud' || this.store.params.cloud.shape !== 'layer') return 1;
    const { base, top } = layerShell(this.store.params);
    return 0.5 * (base + top);
  }

  /** The view's own coordinates under a canvas position (CSS pixels from the top left of a canvas `width` wide). */
  viewAt(x: number, y: number, width: number): [number, number] {
    const e = this.store.params.explorer;
    const perPixel = (e.width as number) / width;
    const c = this.centre();
    return [(e.x as number) + (x - c.x) * perPixel, (e.y as number) - (y - c.y) * perPixel];
  }

  /** The noise's point under a canvas position: on the slice, or on the unrolled sphere (null beyond its poles). */
  pointAt(x: number, y: number, width: number): [number, number, number] | null {
    const [u, v] = this.viewAt(x, y, width);
    const e = this.store.params.explorer;
    return e.surface === 'sphere' ? unrollSphere(u, v, this.surfaceRadius) : [u, v, e.z as number];
  }

  /** Draw the slice at scene time `time` into the current render target (the canvas), `width` × `height` pixels. */
  render(renderer: THREE.WebGLRenderer, width: number, height: number, time: number): void {
    const moving = time !== this.lastTime && !Number.isNaN(this.lastTime);
    this.lastTime = time;
    const material = this.materials[this.source];
    this.prepareLevels[this.source]();
    this.shared.uResolution.value.set(width, height);
    this.shared.uSurfaceRadius.value = this.surfaceRadius;
    // CSS pixels from the top left to drawing-buffer pixels from the bottom left.
    const c = this.centre(),
      k = width / Math.max(1, renderer.domElement.clientWidth);
    this.shared.uCentre.value.set(c.x * k, height - c.y * k);
    const storing = this.storing;
    // The cloud's noise drifts: while it moves the store follows, measured again once it stops.
    if (storing && (this.storeDirty || (moving && this.source === 'cloud')))
      this.storeSlice(renderer, material, !moving);
    if (!storing) this.stored = null;
    this.setVariant(material, storing ? 'STORED' : null);
    this.mesh.material = material;
    renderer.render(this.scene, this.camera);
  }

  /** Store one period of the slice, then measure its largest error at points between the texels. */
  private storeSlice(renderer: THREE.WebGLRenderer, material: THREE.ShaderMaterial, measure: boolean): void {
    this.storeDirty = !measure;
    const period = this.period;
    const perCell = Math.min(this.store.params.explorer.texels as number, Math.floor(MAX_STORED / period));
    const size = Math.max(1, period * perCell);
    if (!this.storedTarget || this.storedTarget.width !== size) {
      this.storedTarget?.dispose();
      this.storedTarget = new THREE.WebGLRenderTarget(size, size, {
        type: THREE.FloatType,
        format: THREE.RedFormat,
        depthBuffer: false,
        generateMipmaps: false,
        minFilter: THREE.LinearFilter,
        magFilter: THREE.LinearFilter,
        wrapS: THREE.RepeatWrapping,
        wrapT: THREE.RepeatWrapping,
      });
      this.storedTarget.texture.name = 'explorer-stored';
    }
    const u = this.shared;
    const frequency = this.store.params[this.source].frequency as number;
    u.uStoredCells.value = period;
    // Texel centres: (i + ½) / perCell cells, over one period from the origin.
    u.uRegionOrigin.value.set(0, 0);
    u.uRegionStep.value = 1 / (perCell * frequency);
    const previous = renderer.getRenderTarget();
    u.uStored.value = null;
    this.setVariant(material, 'STORE_SLICE');
    this.mesh.material = material;
    renderer.setRenderTarget(this.storedTarget);
    renderer.render(this.scene, this.camera);
    u.uStored.value = this.storedTarget.texture;
    if (!measure) {
      renderer.setRenderTarget(previous);
      return;
    }

    // The error at 3 points a texel along each axis (so between texels too), over one period.
    const perCellError = Math.min(perCell * 3, Math.floor(1024 / period));
    const errorSize = Math.max(1, period * perCellError);
    const errors = new THREE.WebGLRenderTarget(errorSize, errorSize, {
      type: THREE.FloatType,
      format: THREE.RGBAFormat,
      depthBuffer: false,
    });
    u.uRegionStep.value = 1 / (perCellError * frequency);
    this.setVariant(material, 'STORE_ERROR');
    renderer.setRenderTarget(errors);
    renderer.render(this.scene, this.camera);
    const pixels = new Float32Array(errorSize * errorSize * 4);
    renderer.readRenderTargetPixels(errors, 0, 0, errorSize, errorSize, pixels);
    errors.dispose();
    renderer.setRenderTarget(previous);
    let maxError = 0;
    for (let i = 0; i < pixels.length; i += 4) maxError = Math.max(maxError, pixels[i]!);
    this.stored = { texels: size, bytes: size * size * 4, maxError };
    this.onStored?.(this.stored);
  }

  private setVariant(material: THREE.ShaderMaterial, variant: 'STORED' | 'STORE_SLICE' | 'STORE_ERROR' | null): void {
    for (const name of ['STORED', 'STORE_SLICE', 'STORE_ERROR']) {
      if ((name === variant) === name in material.defines) continue;
      if (name === variant) material.defines[name] = '';
      else delete material.defines[name];
      material.needsUpdate = true;
    }
  }

  /**
   * The source's noise over `width` × `rows` points from `origin` (fragment centres at
   * origin + (i + ½, j + ½) × step, in view coordinates: on the slice, or on the unrolled
   * sphere), as floats, NaN where there is no point (beyond the sphere's poles): one strip of an
   * image export.
   */
  renderRegion(
    renderer: THREE.WebGLRenderer,
    source: Source,
    origin: readonly [number, number],
    step: number,
    width: number,
    rows: number,
  ): Float32Array {
    const material = this.materials[source];
    const u = this.shared;
    u.uRegionOrigin.value.set(origin[0], origin[1]);
    u.uRegionStep.value = step;
    u.uSurfaceRadius.value = this.surfaceRadiusOf(source);
    this.setVariant(material, 'STORE_SLICE');
    this.mesh.material = material;
    const target = new THREE.WebGLRenderTarget(width, rows, {
      type: THREE.FloatType,
      format: THREE.RGBAFormat,
      depthBuffer: false,
    });
    const previous = renderer.getRenderTarget();
    try {
      renderer.setRenderTarget(target);
      renderer.render(this.scene, this.camera);
      const rgba = new Float32Array(width * rows * 4);
      renderer.readRenderTargetPixels(target, 0, 0, width, rows, rgba);
      const out = new Float32Array(width * rows);
      for (let i = 0; i < out.length; i++) out[i] = rgba[i * 4 + 3]! > 0 ? rgba[i * 4]! : NaN;
      return out;
    } finally {
      renderer.setRenderTarget(previous);
      target.dispose();
    }
  }

  /** After a context loss the stored slice is gone. */
  invalidate(): void {
    this.storeDirty = true;
  }

  dispose(): void {
    all(this.listening)();
    this.mesh.geometry.dispose();
    for (const m of Object.values(this.materials)) m.dispose();
    for (const p of this.perms) p.dispose();
    this.storedTarget?.dispose();
  }
}

/**
 * The point of a sphere of radius r about the centre at view coordinates (u, v), read as arc
 * lengths: longitude u / r from +z toward +x, latitude v / r. Null beyond the poles. Mirrors
 * explorer.frag's.
 */
export function unrollSphere(u: number, v: number, r: number): [number, number, number] | null {
  const lon = u / r,
    lat = v / r;
  if (Math.abs(lat) > Math.PI / 2) return null;
  return [r * Math.cos(lat) * Math.sin(lon), r * Math.sin(lat), r * Math.cos(lat) * Math.cos(lon)];
}
