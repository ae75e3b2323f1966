import type { Fbm } from '../noise/fbm';
import { NOISE_PATHS, SCHEMA } from '../model/params';
import { objectNoise, type ObjectNoise, type Source } from '../model/object-noise';
import { gpuNoise } from '../gpu/gpu-noise';
import { slicePoints } from './slice';
import { HISTOGRAM_HEIGHT as HIST_H, SPECTRUM_SIZE } from './shell';
import { COLOURS, bars, plotSpectrum } from './plots';
import { all, type ParamStore, type Unsubscribe } from '../model/store';
import type { Analysis } from './spectrum';
import type { AnalysisRequest } from './worker';
import type { GpuSampler } from '../gpu/sampler';
import type { ReportView } from './report-view';

// The planet samples fBm on the unit sphere: a slice through it, 2 units wide, is what it sees.
const EXTENT = 2;
const [W, H] = SPECTRUM_SIZE;

/**
 * A small overlay: the radially averaged power spectrum of a slice of noise on log–log axes with
 * its fitted and predicted slopes, and a histogram of the values. In the scene, a slice of what the
 * planet sees; in the noise view, the slice on screen. It fills the panel that analysisShell made
 * at boot (./shell.ts), and is loaded after the first frame: no first frame needs it.
 */
export class AnalysisPanel {
  private readonly spectrum: HTMLCanvasElement;
  private readonly hist: HTMLCanvasElement;
  private readonly text: HTMLElement;
  private readonly stats: HTMLElement;
  /** Made with the first request that the open panel makes. */
  private worker: Worker | null = null;
  private sent = 0;
  private busy = false;
  private pending = false;
  /** Parameters changed while the panel was closed. */
  private stale = false;
  private changedAt = 0;
  private readonly stopListening: Unsubscribe;
  private readonly summary: HTMLElement;
  /** The slice's width in units, of the request shown. */
  private extent = EXTENT;

  /** The Report view (./report-view.ts), fetched when first opened. */
  private report: ReportView | null = null;
  private readonly spectrumParts: HTMLElement[];

  constructor(
    private readonly store: ParamStore,
    readonly element: HTMLDetailsElement,
    private readonly timeNow: () => number = () => 0,
    private readonly sampler: GpuSampler | null = null,
  ) {
    this.spectrum = this.element.querySelector('.spectrum')!;
    this.hist = this.element.querySelector('.histogram')!;
    this.text = this.element.querySelector('.slope')!;
    this.stats = this.element.querySelector('.stats')!;
    this.summary = this.element.querySelector('summary')!;
    this.spectrumParts = [this.spectrum, this.text, this.hist, this.stats];
    if (sampler) this.addViews();

    const inputs = [
      ...NOISE_PATHS,
      'view.mode',
      ...SCHEMA.filter((s) => s.path.startsWith('explorer.')).map((s) => s.path),
    ];
    this.stopListening = all(inputs.map((path) => store.on(path, () => this.request(true))));
    // Closed, it costs nothing (a phone starts so): it analyses again when opened.
    this.element.addEventListener('toggle', () => this.element.open && this.stale && this.request(true));
    this.request(true);
  }

  /** Spectrum or Report: two buttons under the title. */
  private addViews(): void {
    const views = document.createElement('div');
    views.className = 'views';
    const button = (label: string, report: boolean): HTMLButtonElement => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = label;
      b.className = report ? 'view-report' : 'view-spectrum';
      b.setAttribute('aria-pressed', String(!report));
      b.addEventListener('click', () => void this.showReport(report));
      return b;
    };
    views.append(button('Spectrum', false), button('Report', true));
    this.summary.after(views);
    // Collapsed, the report waits too: it measures what changed when the panel opens again.
    this.element.addEventListener('toggle', () =>
      this.report?.show(this.element.open && this.element.classList.contains('reporting')),
    );
  }

  /** The Report view, or the spectrum again. */
  async showReport(on: boolean): Promise<void> {
    for (const b of this.element.querySelectorAll<HTMLButtonElement>('.views button'))
      b.setAttribute('aria-pressed', String(b.classList.contains('view-report') === on));
    for (const el of this.spectrumParts) el.hidden = on;
    this.element.classList.toggle('reporting', on);
    this.showTitle();
    if (on && !this.report) {
      const { ReportView } = await import('./report-view');
      this.report ??= new ReportView(this.store, this.element, this.sampler!, () => this.reportSource(), this.timeNow);
    }
    this.report?.show(on && this.element.open && this.element.classList.contains('reporting'));
  }

  /** What the panel shows, and how. */
  private showTitle(what = this.slice().title): void {
    this.summary.textContent = `${what}: ${this.element.classList.contains('reporting') ? 'report card' : 'spectrum and histogram'}`;
  }

  /** The object the panel shows: the noise view's source, else the planet. */
  private reportSource(): Source {
    const p = this.store.params;
    return p.view.mode === 'noise' ? (p.explorer.source as Source) : 'planet';
  }

  private get analyser(): Worker {
    if (!this.worker) {
      const worker = (this.worker = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' }));
      worker.onmessage = (e: MessageEvent<{ id: number; result?: Analysis; error?: string }>) => this.receive(e.data);
      worker.onerror = (e) => {
        this.busy = this.pending = false;
        this.text.textContent = `Analysis unavailable: ${e.message}`;
      };
    }
    return this.worker;
  }

  /** What to analyse: the planet's noise around the origin, or the noise view's slice on screen. */
  private slice(): Omit<AnalysisRequest, 'id' | 'n'> & { title: string; noise: ObjectNoise } {
    const p = this.store.params;
    if (p.view.mode !== 'noise') {
      const noise = objectNoise(p, 'planet');
      return { spec: noise.settings, extent: EXTENT, origin: [0, 0, 0], offsets: [], title: 'Planet noise', noise };
    }
    const source = p.explorer.source as Source;
    const noise = objectNoise(p, source, this.timeNow());
    const e = p.explorer;
    return {
      spec: noise.settings,
      extent: e.width as number,
      origin: [e.x as number, e.y as number, e.z as number],
      offsets: noise.offsets,
      title: `Noise view (${source})`,
      noise,
    };
  }

  /** Send the latest parameters; while a job runs, remember that newer ones wait. */
  private request(changed: boolean): void {
    // Latency counts from the change, including any wait behind the job already running.
    if (changed) this.changedAt = performance.now();
    if (this.busy) {
      this.pending = true;
      return;
    }
    const { title, noise, ...slice } = this.slice();
    this.showTitle(title);
    this.stale = !this.element.open;
    if (this.stale) return;
    this.busy = true;
    const spec = slice.spec;
    // Value noise (cubic above all) and Worley (27 cells) cost more per sample: a coarser slice keeps them quick.
    const n =
      spec.basis === 'value' ||
      spec.basis === 'worley' ||
      spec.basis === 'gabor' ||
      spec.basis === 'custom' ||
      (spec.warp ?? 0) > 0
        ? 128
        : 256;
    const message: AnalysisRequest = { id: ++this.sent, n, ...slice };
    // No twin for the user's code: the GPU samples the slice here, the worker analyses it.
    if (noise.code !== null) {
      try {
        message.samples = Float64Array.from(gpuNoise(noise)(slicePoints(n, slice.extent, slice.origin)));
      } catch (err) {
        this.busy = false;
        this.text.textContent = `Analysis failed: ${err instanceof Error ? err.message : String(err)}`;
        return;
      }
    }
    this.element.dataset.requested = JSON.stringify(spec);
    this.element.dataset.requestedExtent = String(slice.extent);
    this.analyser.postMessage(message);
  }

  private receive(msg: { id: number; result?: Analysis; error?: string }): void {
    this.busy = false;
    if (this.pending) {
      this.pending = false;
      this.request(false);
      return;
    }
    if (msg.error || !msg.result) {
      this.text.textContent = `Analysis failed: ${msg.error}`;
      return;
    }
    const spec = JSON.parse(this.element.dataset.requested ?? '{}') as Omit<Fbm, 'perm'>;
    this.extent = Number(this.element.dataset.requestedExtent ?? EXTENT);
    this.draw(msg.result, spec);
    this.element.dataset.shown = this.element.dataset.requested;
    this.element.dataset.peak = String(peakFrequency(msg.result, this.extent));
    this.element.dataset.latencyMs = String(Math.round(performance.now() - this.changedAt));
    this.element.dataset.slope = String(msg.result.slope);
  }

  private draw(a: Analysis, spec: Omit<Fbm, 'perm'>): void {
    const ctx = this.spectrum.getContext('2d')!;
    const X = plotSpectrum(ctx, W, H, a);
    const fmt = (v: number): string => v.toFixed(2).replace('-', '−');
    const fitted = document.createElement('span');
    fitted.className = 'fitted';
    fitted.textContent = `fitted slope ${Number.isFinite(a.slope) ? fmt(a.slope) : '—'}`;
    const theory = document.createElement('span');
    theory.className = 'theory';
    theory.textContent = `theory ${a.theory === null ? '— (needs persistence > 0, lacunarity > 1)' : `${fmt(a.theory)} = −(2H+2)`}`;
    this.text.replaceChildren(fitted, ' · ', theory);
    if (spec.basis === 'gabor') {
      // Gabor's spectrum is a band, not a power law: mark where its first octave's kernel puts it.
      const f0 = (spec.gaborFrequency ?? 2) * spec.frequency;
      ctx.strokeStyle = '#ffcc66';
      ctx.setLineDash([2, 2]);
      ctx.beginPath();
      ctx.moveTo(X(Math.log10(f0 * this.extent)), 0);
      ctx.lineTo(X(Math.log10(f0 * this.extent)), H);
      ctx.stroke();
      ctx.setLineDash([]);
      const band = document.createElement('span');
      band.className = 'theory';
      band.textContent = `peak ${fmt(peakFrequency(a, this.extent))} · F0 × frequency ${fmt(f0)} cycles a unit`;
      this.text.replaceChildren(band);
    }

    const hctx = this.hist.getContext('2d')!;
    hctx.clearRect(0, 0, W, HIST_H);
    hctx.fillStyle = COLOURS.curve;
    bars(hctx, Array.from(a.histogram.counts), 0, HIST_H, W, HIST_H - 2);
    const { min, max, mean } = a.histogram;
    this.stats.textContent = `min ${fmt(min)} · mean ${fmt(mean)} · max ${fmt(max)}`;
  }

  dispose(): void {
    this.stopListening();
    this.report?.dispose();
    this.worker?.terminate();
    this.element.remove();
  }
}

/** The frequency, in cycles per unit, of the strongest ring of the spectrum. */
function peakFrequency(a: Analysis, extent: number): number {
  let best = 0;
  for (let i = 1; i < a.power.length; i++) if (a.power[i]! > a.power[best]!) best = i;
  return a.k[best]! / extent;
}
