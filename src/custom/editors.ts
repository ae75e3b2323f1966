// The planet's and the cloud's code editors, made when first opened: what the user types goes to
// the custom basis (src/gpu/custom-basis.ts), and what it says of the code comes back to the status
// line and the error markers. The Compare with readout is measured here, on the GPU.
// The editor itself (CodeMirror, ./editor.ts) is its own chunk, fetched the first time one opens:
// most visitors never open it, and a link's code compiles without it (src/gpu/custom-basis.ts).
import type { NoiseLab } from '../app/app';
import { SOURCES, type Source } from '../model/object-noise';
import { COMPARES } from '../model/params';
import { all, type Unsubscribe } from '../model/store';
import type { CodeEditor } from './editor';
import type { CodeReport } from '../gpu/custom-basis';

type EditorChunk = typeof import('./editor') & typeof import('./templates') & typeof import('./readout');
/** The editor's chunk (the editor and its templates), fetched once; a failed fetch is forgotten, so the next open tries again. */
let editorModule: Promise<EditorChunk> | null = null;
function loadEditor(): Promise<EditorChunk> {
  editorModule ??= Promise.all([import('./editor'), import('./templates'), import('./readout')])
    .then(([editor, templates, readout]) => ({ ...editor, ...templates, ...readout }))
    .catch((err: unknown) => {
      editorModule = null;
      throw new Error(
        `the code editor could not load (${err instanceof Error ? err.message : String(err)}); check the connection and try again`,
      );
    });
  return editorModule;
}

const TITLES: Record<Source, string> = { planet: 'Planet noise', cloud: 'Cloud noise' };
/** What moves the readout: the object's noise, its comparison, and the view it is taken over. */
const READOUT_INPUTS = [
  'code',
  'basis',
  'compare',
  'seed',
  'interpolation',
  'worleyReturn',
  'distance',
  'jitter',
  'frequency',
  'period',
];
const VIEW_INPUTS = ['explorer.x', 'explorer.y', 'explorer.z', 'explorer.width'];

export class CodeEditors {
  private readonly editors: Partial<Record<Source, CodeEditor>> = {};
  private readonly timers: Partial<Record<Source, ReturnType<typeof setTimeout>>> = {};
  private readonly stop: Unsubscribe;
  /** The editor's chunk, once an editor has opened. */
  private chunk: EditorChunk | null = null;
  /** Called when an editor is made, so the framing can keep clear of it. */
  onCreate: (editor: CodeEditor) => void = () => {};

  constructor(private readonly app: NoiseLab) {
    const { store, custom } = app;
    custom.onReport = (r) => this.show(r);
    const listening: Unsubscribe[] = [];
    for (const source of SOURCES) {
      listening.push(
        // A code from elsewhere (a preset, Reset, a saved look) shows in the editor; a revert does not overwrite what the user typed.
        store.on(`${source}.code`, (code) => {
          const e = this.editors[source];
          if (e && !custom.reverting && e.code !== code) e.setCode(code as string);
        }),
        store.on(`${source}.basis`, (basis) => void (basis === 'custom' && this.openOrSay(source))),
        store.on(`${source}.compare`, (c) => this.editors[source]?.setCompare(c as string)),
        ...[...READOUT_INPUTS.map((k) => `${source}.${k}`), ...VIEW_INPUTS].map((path) =>
          store.on(path, () => this.measureSoon(source)),
        ),
      );
    }
    this.stop = all(listening);
  }

  /** Called with a readable message when an editor cannot open. */
  onError: (message: string) => void = () => {};

  /** open(), its failure said through onError: for the app's own calls, which no one awaits. */
  openOrSay(source: Source): void {
    this.open(source).catch((err: unknown) => this.onError(err instanceof Error ? err.message : String(err)));
  }

  get(source: Source): CodeEditor | undefined {
    return this.editors[source];
  }

  /**
   * Show the object's editor, making it the first time (which fetches the editor's chunk). Rejects
   * with a readable message when the chunk cannot be had; the noise runs on either way.
   */
  async open(source: Source): Promise<CodeEditor> {
    const made = this.editors[source];
    if (made) return this.reveal(source, made);
    const chunk = (this.chunk = await loadEditor());
    // Two opens may have waited for the same fetch: the first makes the editor.
    const e = this.editors[source] ?? this.create(chunk, source);
    return this.reveal(source, e);
  }

  private create({ CodeEditor: Editor, TEMPLATES, REFERENCE }: EditorChunk, source: Source): CodeEditor {
    const { store, custom } = this.app;
    const report = custom.reports[source];
    const e = new Editor({
      title: TITLES[source],
      // A refused code (a link's that did not compile) is what the user wants to see and mend.
      code: report && !report.ok && !report.lost ? report.code : (store.params[source].code as string),
      templates: TEMPLATES,
      reference: REFERENCE,
      compareOptions: COMPARES,
      onChange: (code) => custom.submit(source, code),
      onRun: () => custom.submit(source, this.editors[source]!.code, true),
      onCompare: (choice) => store.set(`${source}.compare`, choice),
      onClose: () => {},
    });
    e.setCompare(store.params[source].compare as string);
    this.editors[source] = e;
    if (report) this.show(report);
    else e.setStatus('Your noise runs as you type: it compiles after a pause, and errors show at their lines.', 'info');
    this.onCreate(e);
    return e;
  }

  private reveal(source: Source, e: CodeEditor): CodeEditor {
    e.open = true;
    this.measureSoon(source);
    return e;
  }

  private show(r: CodeReport): void {
    const e = this.editors[r.source];
    if (!e) return;
    e.setStatus(r.message, r.ok ? 'ok' : r.errors.length > 0 ? 'error' : 'warning');
    e.setDiagnostics(r.errors.filter((x) => x.line !== null).map((x) => ({ line: x.line!, message: x.message })));
    e.element.dataset.ok = String(r.ok);
  }

  /** Measure the readout after the changes settle (a drag of the view sets many). */
  private measureSoon(source: Source): void {
    if (!this.editors[source]?.open) return;
    clearTimeout(this.timers[source]);
    this.timers[source] = setTimeout(() => this.measure(source), 120);
  }

  private measure(source: Source): void {
    const e = this.editors[source];
    const chunk = this.chunk;
    if (!e?.open || !chunk) return;
    const compare = this.app.store.params[source].compare as string;
    try {
      const d = chunk.difference(this.app, source);
      e.setCompareReadout(
        `Against ${compare} over the noise view (${d.points} points): largest difference ${chunk.format(d.largest)}, mean ${chunk.format(d.mean)}.`,
      );
      e.element.dataset.largest = String(d.largest);
      e.element.dataset.mean = String(d.mean);
    } catch (err) {
      e.setCompareReadout(`No comparison: ${err instanceof Error ? err.message : String(err)}`);
    }
  }

  dispose(): void {
    this.stop();
    for (const t of Object.values(this.timers)) clearTimeout(t);
    for (const e of Object.values(this.editors)) e.dispose();
  }
}
