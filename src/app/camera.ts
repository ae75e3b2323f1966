import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { frameScene, type Extent, type Framing, type Rect } from './framing';
import type { CloudVolume } from '../cloud/volume';

export const CAMERA_START = new THREE.Vector3(0, 0.35, 3.7);
const FOV = 40;
const UP = new THREE.Vector3(0, 1, 0);
/** Bounds of what the framing keeps in view: the planet, a little displaced, and the cloud's body. */
const PLANET_BOUND = 1.15;
const CLOUD_WALLS = 0.95; // of the cloud box's half-size: cloud.frag fades its density to zero there

/**
 * The camera and the orbit about the planet's centre. The scene is framed in the part of the
 * canvas the panels leave free, with three's view offset: the orbit centre stays put on screen,
 * so orbiting still turns about the planet.
 */
export class ViewCamera {
  readonly camera = new THREE.PerspectiveCamera(FOV, 1, 0.1, 100);
  readonly controls: OrbitControls;
  /** Where the orbit centre is drawn and at what scale; tests read it. */
  framing: Framing = { x: 0, y: 0, scale: 1 };
  private extent: Extent;
  private obstacles: readonly Element[] = [];
  private observer: ResizeObserver | null = null;
  private size = { w: 1, h: 1 };

  constructor(
    private readonly canvas: HTMLCanvasElement,
    cloud: CloudVolume,
    private readonly onChange: () => void,
  ) {
    this.extent = sceneExtent(cloud);
    this.camera.position.copy(CAMERA_START);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.minDistance = 1.8;
    this.controls.maxDistance = 12;
    this.controls.enablePan = false;
    this.controls.addEventListener('change', onChange);
  }

  /** Keep the scene clear of these elements (the panel, the analysis overlay) as they open, close and resize. */
  avoid(elements: readonly Element[]): void {
    this.obstacles = elements;
    this.observer?.disconnect();
    this.observer = new ResizeObserver(() => this.reframe());
    for (const el of elements) this.observer.observe(el);
    this.reframe();
  }

  /** The cloud moved into its box or its layer, or the layer's top changed: frame what it fills. */
  setCloud(cloud: CloudVolume): void {
    this.extent = sceneExtent(cloud);
    this.reframe();
  }

  /** The canvas's CSS size changed. */
  resize(w: number, h: number): void {
    this.size = { w, h };
    this.reframe();
  }

  reframe(): void {
    const { w, h } = this.size;
    const origin = this.canvas.getBoundingClientRect();
    const rects: Rect[] = this.obstacles.map((el) => {
      const r = el.getBoundingClientRect();
      return {
        left: r.left - origin.left,
        top: r.top - origin.top,
        right: r.right - origin.left,
        bottom: r.bottom - origin.top,
      };
    });
    const f = frameScene(w, h, this.extent, rects);
    // A panel that changed size without moving the scene (a ResizeObserver's first call, a longer
    // summary) leaves the picture as it is: no redraw over a frame a caller drew (renderSequence).
    const view = this.camera.view;
    const same =
      view !== null &&
      view.fullWidth === w &&
      view.fullHeight === h &&
      f.x === this.framing.x &&
      f.y === this.framing.y &&
      f.scale === this.framing.scale;
    if (same) return;
    this.framing = f;
    // The full view is the plain w×h one; the window onto it is moved and scaled so that its
    // centre (the orbit centre) lands at (f.x, f.y) at f.scale.
    this.camera.setViewOffset(w, h, w / 2 - f.x / f.scale, h / 2 - f.y / f.scale, w / f.scale, h / f.scale);
    this.onChange();
  }

  reset(): void {
    this.lookFrom(CAMERA_START.toArray());
  }

  /** Put the camera at `position`, looking at the planet, within the zoom limits. */
  lookFrom(position: readonly number[]): void {
    const v = new THREE.Vector3().fromArray(position as number[]);
    v.setLength(THREE.MathUtils.clamp(v.length(), this.controls.minDistance, this.controls.maxDistance));
    this.camera.position.copy(v);
    this.controls.target.set(0, 0, 0);
    this.controls.update();
    this.onChange();
  }

  /** Turn the camera `degrees` about the planet's vertical axis, as a horizontal drag does. */
  orbit(degrees: number): void {
    this.camera.position.applyAxisAngle(UP, THREE.MathUtils.degToRad(degrees));
    this.controls.update();
    this.onChange();
  }

  /** The camera's position, or null while it is where it starts. */
  get position(): number[] | null {
    return this.camera.position.distanceTo(CAMERA_START) < 1e-4 ? null : this.camera.position.toArray();
  }

  dispose(): void {
    this.observer?.disconnect();
    this.controls.dispose();
  }
}

/** The scene's extent seen from the start position, on a square view: units of half the height. */
function sceneExtent(cloud: CloudVolume): Extent {
  const probe = new THREE.PerspectiveCamera(FOV, 1, 0.1, 100);
  probe.position.copy(CAMERA_START);
  probe.lookAt(0, 0, 0);
  probe.updateMatrixWorld();
  const points: THREE.Vector3[] = [];
  // The planet's silhouette: the outline of a sphere seen from the camera, drawn in the plane
  // through its centre (where it is d / sqrt(d² − R²) times the sphere's radius).
  // The layer wraps the planet: its top is the outline then.
  const bound = cloud.shape === 'layer' ? Math.max(PLANET_BOUND, cloud.top) : PLANET_BOUND;
  const d = CAMERA_START.length();
  const r = (bound * d) / Math.sqrt(d * d - bound * bound);
  const toCamera = CAMERA_START.clone().normalize();
  const u = new THREE.Vector3(0, 1, 0).cross(toCamera).normalize();
  const v = toCamera.clone().cross(u);
  for (let i = 0; i < 32; i++) {
    const a = (i / 32) * Math.PI * 2;
    points.push(
      u
        .clone()
        .multiplyScalar(Math.cos(a) * r)
        .addScaledVector(v, Math.sin(a) * r),
    );
  }
  // The cloud's body: an ellipsoid in its box, cut off where the density fades at the walls.
  for (let i = 0; cloud.shape === 'box' && i < 64; i++) {
    const y = 1 - (2 * (i + 0.5)) / 64,
      ring = Math.sqrt(1 - y * y),
      a = i * 2.39996;
    const q = new THREE.Vector3(Math.cos(a) * ring, y, Math.sin(a) * ring);
    q.multiplyScalar(Math.min(1, CLOUD_WALLS / Math.max(Math.abs(q.x), Math.abs(q.y), Math.abs(q.z))));
    points.push(q.multiply(cloud.halfSize).add(cloud.center));
  }
  const e = { left: Infinity, top: Infinity, right: -Infinity, bottom: -Infinity };
  for (const p of points) {
    p.project(probe);
    e.left = Math.min(e.left, p.x);
    e.right = Math.max(e.right, p.x);
    e.top = Math.min(e.top, -p.y);
    e.bottom = Math.max(e.bottom, -p.y);
  }
  return e;
}
