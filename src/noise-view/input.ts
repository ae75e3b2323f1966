// The noise view's hands and words: drag pans the slice, the wheel or a pinch zooms about the
// pointer, and the info box (./info.ts) says what lies under the cursor and what storing
// the slice costs. Loaded with the noise view's first showing (src/main.ts).
import type { GpuSampler } from '../gpu/sampler';
import { latticeValue } from '../noise/hash';
import { objectNoise } from '../model/object-noise';
import type { Explorer, StoredInfo } from './explorer';
import type { ExplorerInfo } from './info';
import type { ParamStore } from '../model/store';

const ZOOM_PER_WHEEL_PIXEL = 1.0015;

/** The storage line: what the stored slice holds and loses, or why nothing is stored. */
export function storageText(storage: string, period: number, canStore: boolean, info: StoredInfo | null): string {
  if (storage !== 'baked') return '';
  if (!canStore) return 'Storage: this browser cannot filter float textures, so the noise is computed.';
  if (period === 0)
    return 'Storage: baked needs a Period. Set the source’s Period above 0 (its basis must tile); until then the noise is computed.';
  if (!info) return 'Storage: baking…';
  const kib = info.bytes / 1024;
  const size = kib >= 1024 ? `${(kib / 1024).toFixed(1)} MiB` : `${kib.toFixed(0)} KiB`;
  return `Stored: ${info.texels}×${info.texels} float texels over one period, ${size}; largest error against computed ${info.maxError.toPrecision(2)}`;
}

/** What the input reads of the app: the view, the scene's time and the sampler for the readout. */
export interface ExplorerHost {
  readonly explorer: Explorer;
  readonly time: number;
  readonly sampler: GpuSampler;
}

/** Pointer and wheel input for the noise view; only while it is shown. */
export function bindExplorerInput(
  canvas: HTMLCanvasElement,
  store: ParamStore,
  app: ExplorerHost,
  info: ExplorerInfo,
): void {
  const active = (): boolean => store.params.view.mode === 'noise';
  const pointers = new Map<number, { x: number; y: number }>();
  let pinch = 0;

  const zoomAbout = (factor: number, x: number, y: number): void => {
    const e = store.params.explorer;
    const rect = canvas.getBoundingClientRect();
    const [px, py] = app.explorer.viewAt(x, y, rect.width);
    const width = Math.min(400, Math.max(0.05, (e.width as number) * factor));
    const k = width / (e.width as number);
    // Keep the point under the pointer where it is.
    store.set('explorer.width', width);
    store.set('explorer.x', px + ((e.x as number) - px) * k);
    store.set('explorer.y', py + ((e.y as number) - py) * k);
  };

  let pending: { x: number; y: number } | null = null;
  const readout = (): void => {
    const at = pending;
    pending = null;
    if (!at || !active()) return;
    const rect = canvas.getBoundingClientRect();
    const p = app.explorer.pointAt(at.x, at.y, rect.width);
    if (!p) {
      info.showCursor('beyond the poles');
      delete canvas.dataset.readout;
      return;
    }
    const source = app.explorer.source;
    const noise = objectNoise(store.params, source, app.time);
    const s = noise.settings;
    const layer = store.params.explorer.layer;
    const value =
      layer === 'hash'
        ? latticeValue(
            Math.floor(p[0] * s.frequency),
            Math.floor(p[1] * s.frequency),
            Math.floor(p[2] * s.frequency),
            s.seed ?? 0,
            noise.lattice,
          )
        : layer === 'difference'
          ? app.sampler.sampleDifference(
              noise,
              store.params[source].compare as 'perlin',
              new Float32Array(p.map((c) => c * s.frequency)),
            )[0]!
          : app.sampler.sampleNoise(noise, new Float32Array(p))[0]!;
    info.showCursor(`x ${p[0].toFixed(3)}, y ${p[1].toFixed(3)}, z ${p[2].toFixed(3)}: ${value.toFixed(4)}`);
    canvas.dataset.readout = String(value);
  };

  canvas.addEventListener('pointerdown', (e) => {
    if (!active()) return;
    // Synthetic pointers (scripts, tests) have nothing to capture.
    try {
      canvas.setPointerCapture(e.pointerId);
    } catch {
      /* keep tracking it without capture */
    }
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (pointers.size === 2) {
      const [a, b] = [...pointers.values()];
      pinch = Math.hypot(a!.x - b!.x, a!.y - b!.y);
    }
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!active()) return;
    const rect = canvas.getBoundingClientRect();
    const last = pointers.get(e.pointerId);
    if (last && pointers.size === 1) {
      const e0 = store.params.explorer;
      const perPixel = (e0.width as number) / rect.width;
      store.set('explorer.x', (e0.x as number) - (e.clientX - last.x) * perPixel);
      store.set('explorer.y', (e0.y as number) + (e.clientY - last.y) * perPixel);
    }
    if (last) pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (pointers.size === 2) {
      const [a, b] = [...pointers.values()];
      const d = Math.hypot(a!.x - b!.x, a!.y - b!.y);
      if (pinch > 0 && d > 0) zoomAbout(pinch / d, (a!.x + b!.x) / 2 - rect.left, (a!.y + b!.y) / 2 - rect.top);
      pinch = d;
    }
    if (pending === null) requestAnimationFrame(readout);
    pending = { x: e.clientX - rect.left, y: e.clientY - rect.top };
  });
  const release = (e: PointerEvent): void => {
    pointers.delete(e.pointerId);
    pinch = 0;
  };
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);
  canvas.addEventListener(
    'wheel',
    (e) => {
      if (!active()) return;
      e.preventDefault();
      const rect = canvas.getBoundingClientRect();
      zoomAbout(ZOOM_PER_WHEEL_PIXEL ** e.deltaY, e.clientX - rect.left, e.clientY - rect.top);
    },
    { passive: false },
  );

  const showInfo = (): void => {
    info.element.hidden = !active();
    const e = store.params.explorer;
    info.showStorage(storageText(e.storage as string, app.explorer.period, app.explorer.canStore, app.explorer.stored));
  };
  app.explorer.onStored = showInfo;
  store.onAny(showInfo);
  showInfo();
}
