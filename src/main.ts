// Boot: check for WebGL2, build the app from the URL's state, hand the GUI its params.
import type GUI from 'lil-gui';
import { AnalysisPanel } from './analysis/panel';
import { NoiseLab } from './app';
import { createGui } from './gui';
import type { Value } from './params';
import type { SampleFunction, SampleOptions } from './sampler';
import { ParamStore } from './store';
import { parseQuery } from './url';

export interface NoiseLabApi {
  readonly params: ParamStore['params'];
  set(path: string, value: unknown): boolean;
  renderAt(t: number): Promise<void>;
  /** Evaluate a GLSL noise function on the GPU at x, y, z triples; one value per point. */
  sample(fn: SampleFunction, points: Float32Array, options?: SampleOptions): Promise<Float32Array>;
  readonly app: NoiseLab;
  readonly gui: GUI;
}

declare global {
  interface Window {
    noiseLab?: NoiseLabApi;
  }
}

function showMessage(text: string): void {
  const box = document.getElementById('message')!;
  box.textContent = text;
  box.hidden = false;
}

function hasWebGL2(): boolean {
  try {
    return !!document.createElement('canvas').getContext('webgl2');
  } catch {
    return false;
  }
}

function boot(): void {
  const canvas = document.getElementById('scene') as HTMLCanvasElement;
  if (!hasWebGL2()) {
    canvas.remove();
    showMessage('Noise Lab needs WebGL2, and this browser does not offer it. Try a current Chrome, Firefox or Safari, or turn on hardware acceleration.');
    return;
  }

  const url = parseQuery(location.search);
  const store = new ParamStore();
  for (const w of url.warnings) console.warn(`[noise-lab] ${w}`);
  for (const [path, value] of url.values) store.set(path, value as Value);

  const app = new NoiseLab(canvas, store, url.frozenTime);
  const gui = createGui(store, {
    reset: () => {
      store.reset();
      app.resetView();
    },
  });

  new AnalysisPanel(store, document.body);

  window.noiseLab = {
    params: store.params,
    app,
    gui,
    set(path, value) {
      const r = store.set(path, value);
      if (r.warning) console.warn(`[noise-lab] ${r.warning}`);
      return r.ok;
    },
    renderAt: (t) => {
      if (!Number.isFinite(t)) return Promise.reject(new TypeError(`renderAt: ${String(t)} is not a finite time`));
      return app.renderAt(t);
    },
    sample: async (fn, points, options) => app.sampler.sample(fn, points, options),
  };
  app.start();
}

try {
  boot();
} catch (err) {
  console.error(err);
  showMessage(`Noise Lab could not start: ${err instanceof Error ? err.message : String(err)}`);
}
