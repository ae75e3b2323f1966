// The custom basis: the user's GLSL for the planet and the cloud. A code reaches the shaders only
// through the store, and the store takes it only once it compiles (the guard below), so the last
// working code stays on screen while the user types. A GPU that gives up on it falls back.
import type * as THREE from 'three';
import { SPEC_BY_PATH } from '../model/params';
import { SOURCES, type Source } from '../model/object-noise';
import { all, type ParamStore, type Unsubscribe } from '../model/store';
import { checkCode, parseLog, userBlock, type CodeError } from './user-code';
import { DEFAULT_CODE } from '../model/default-code';

export { DEFAULT_CODE } from '../model/default-code';
export { decodeCode, encodeCode, MAX_CODE_BYTES } from '../model/codec';

/** What became of the latest code given to an object. */
export interface CodeReport {
  source: Source;
  /** The code it was about: running now when ok, else refused (the last working code runs). */
  code: string;
  ok: boolean;
  errors: readonly CodeError[];
  /** One line for the editor's status. */
  message: string;
  /** The GPU gave up on it: it runs again only when the user asks. */
  lost?: boolean;
}

/** The basis an object goes back to when the GPU gives up on its code. */
const FALLBACK_BASIS = SPEC_BY_PATH.get('planet.basis')!.default as string;
const GAVE_UP_KEY = 'noise-lab:gave-up';
const RUNNING = 'Compiled: your noise is running.';

/** An error as the status line says it: its line first, where it has one. */
const located = (e: CodeError): string => `${e.line === null ? '' : `Line ${e.line}: `}${e.message}`;

export class CustomBasis {
  /** The latest report for each object, for an editor opened later. */
  readonly reports: Partial<Record<Source, CodeReport>> = {};
  onReport: (report: CodeReport) => void = () => {};
  private readonly stop: Unsubscribe;
  private readonly running: Record<Source, string> = { planet: '', cloud: '' };
  private readonly previous: Record<Source, string> = { planet: DEFAULT_CODE, cloud: DEFAULT_CODE };
  /** True while the store goes back to an earlier code, which the editors must not take as the user's. */
  reverting = false;
  private readonly loseContext: WEBGL_lose_context | null;
  /** The code the guard last checked. */
  private checked: string | null = null;

  constructor(
    private readonly store: ParamStore,
    private readonly renderer: THREE.WebGLRenderer,
  ) {
    const listening: Unsubscribe[] = [];
    for (const source of SOURCES) {
      listening.push(store.guard(`${source}.code`, (code) => this.check(source, code as string)));
      this.running[source] = store.params[source].code as string;
      listening.push(
        store.on(`${source}.code`, (code) => {
          this.previous[source] = this.running[source];
          this.running[source] = code as string;
          this.report({ source, code: code as string, ok: true, errors: [], message: RUNNING });
        }),
      );
    }
    // Asked for now: a lost context offers no extensions.
    this.loseContext = renderer.getContext().getExtension('WEBGL_lose_context');
    const canvas = renderer.domElement;
    canvas.addEventListener('webglcontextlost', this.onLost);
    canvas.addEventListener('webglcontextrestored', this.onRestored);
    listening.push(() => {
      canvas.removeEventListener('webglcontextlost', this.onLost);
      canvas.removeEventListener('webglcontextrestored', this.onRestored);
    });
    this.stop = all(listening);
  }

  /**
   * Give an object a code: it runs if it compiles, else it is refused with its errors reported.
   * Returns whether it runs. `run` also chooses the custom basis (the editor's Run).
   */
  submit(source: Source, code: string, run = false): boolean {
    this.checked = null;
    const r = this.store.set(`${source}.code`, code);
    // Refused before the guard (too long): say so. Unchanged (back to the running code): it runs.
    if (!r.ok && this.checked !== code)
      this.report({
        source,
        code,
        ok: false,
        errors: [{ line: null, message: r.warning ?? 'refused' }],
        message: `${r.warning ?? 'refused'}.`,
      });
    if (r.ok && !r.changed) this.report({ source, code, ok: true, errors: [], message: RUNNING });
    if (r.ok && run) {
      forgetGaveUp(source, code);
      this.store.set(`${source}.basis`, 'custom');
    }
    return r.ok;
  }

  /**
   * three's report of a shader that failed: if it holds an object's code (which compiled on its
   * own but not in this material, a name the material uses), that object goes back to its code
   * before, with the errors reported. Returns whether it was the user's code.
   */
  shaderFailed(gl: WebGLRenderingContext, vertex: WebGLShader, fragment: WebGLShader): boolean {
    const text = `${gl.getShaderSource(vertex) ?? ''}${gl.getShaderSource(fragment) ?? ''}`;
    const source = SOURCES.find(
      (s) => this.store.params[s].basis === 'custom' && text.includes(userBlock(this.running[s])),
    );
    if (!source) return false;
    const failed = this.running[source];
    const log = [vertex, fragment]
      .filter((sh) => !gl.getShaderParameter(sh, gl.COMPILE_STATUS))
      .map((sh) => gl.getShaderInfoLog(sh) ?? '')
      .join('\n');
    const errors = parseLog(log || "the program did not link with the app's shader");
    const back = this.previous[source] !== failed ? this.previous[source] : DEFAULT_CODE;
    this.reverting = true;
    try {
      this.store.set(`${source}.code`, back);
    } finally {
      this.reverting = false;
    }
    this.report({
      source,
      code: failed,
      ok: false,
      errors,
      message: `${located(errors[0]!)} (in the app's ${source} shader: a name there may clash with yours); the code before runs.`,
    });
    return true;
  }

  /** Say why an object's code was not taken (a link's that does not decode, say), for its editor. */
  warn(source: Source, message: string): void {
    this.report({ source, code: this.store.params[source].code as string, ok: false, errors: [], message });
  }

  /**
   * A link's code, once the app can compile it. Code that made the GPU give up earlier in this
   * tab's session is kept but not run: the object stays on the built-in basis until Run.
   */
  load(source: Source, code: string): void {
    const gaveUp = readGaveUp()[source] === code;
    if (gaveUp) this.store.set(`${source}.basis`, FALLBACK_BASIS);
    this.submit(source, code);
    if (gaveUp)
      this.warn(
        source,
        'This code made the GPU give up earlier in this tab, so it is not running: press Run to try it again.',
      );
  }

  private check(source: Source, code: string): string | null {
    this.checked = code;
    const gl = this.renderer.getContext() as WebGL2RenderingContext;
    const errors = checkCode(gl, code);
    if (errors.length === 0) return null;
    const message = located(errors[0]!);
    this.report({
      source,
      code,
      ok: false,
      errors,
      message: `${message}${errors.length > 1 ? ` (and ${errors.length - 1} more)` : ''}; the last working code runs.`,
    });
    return `the code does not compile: ${message}`;
  }

  private report(r: CodeReport): void {
    this.reports[r.source] = r;
    this.onReport(r);
  }

  /** The GPU gave up (an endless or huge loop, most likely): back to the built-in basis, the code kept. */
  private readonly onLost = (): void => {
    const given: Partial<Record<Source, string>> = readGaveUp();
    for (const source of SOURCES) {
      const values = this.store.params[source];
      if (values.basis !== 'custom') continue;
      given[source] = values.code as string;
      this.store.set(`${source}.basis`, FALLBACK_BASIS);
      this.report({
        source,
        code: values.code as string,
        ok: false,
        errors: [],
        lost: true,
        message: `The GPU gave up on this code (the WebGL context was lost), so the ${source} went back to ${FALLBACK_BASIS}. Your code is kept: press Run to try it again.`,
      });
    }
    try {
      sessionStorage.setItem(GAVE_UP_KEY, JSON.stringify(given));
    } catch {
      // Storage can be off; the fallback still holds for this page.
    }
    // A context lost by WEBGL_lose_context comes back only when asked; a real loss comes back by itself.
    setTimeout(() => this.renderer.getContext().isContextLost() && this.loseContext?.restoreContext(), 500);
  };

  private readonly onRestored = (): void => {
    for (const source of SOURCES) {
      const r = this.reports[source];
      if (r?.lost) this.onReport({ ...r, message: `${r.message} The WebGL context is back.` });
    }
  };

  dispose(): void {
    this.stop();
  }
}

function readGaveUp(): Partial<Record<Source, string>> {
  try {
    return JSON.parse(sessionStorage.getItem(GAVE_UP_KEY) ?? '{}') as Partial<Record<Source, string>>;
  } catch {
    return {};
  }
}

function forgetGaveUp(source: Source, code: string): void {
  const given = readGaveUp();
  if (given[source] !== code) return;
  delete given[source];
  try {
    sessionStorage.setItem(GAVE_UP_KEY, JSON.stringify(given));
  } catch {
    // As above.
  }
}
