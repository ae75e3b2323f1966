/**
 * A code editor for the custom GLSL basis: a CodeMirror 6 view in a fixed panel, with a template
 * list, a Run button, a compare list, a status line and the functions the user's code may call.
 *
 * Everything lives in an open shadow root. The page's CSP (`style-src 'self'`) blocks <style>
 * elements and style attributes; in a shadow root CodeMirror's style-mod and this panel's own
 * stylesheet both go in as constructed stylesheets (adoptedStyleSheets), which the CSP allows.
 */
import { Annotation, EditorState, type Extension, type Transaction } from '@codemirror/state';
import {
  Decoration,
  EditorView,
  MatchDecorator,
  ViewPlugin,
  drawSelection,
  highlightActiveLine,
  highlightActiveLineGutter,
  highlightSpecialChars,
  keymap,
  lineNumbers,
  type DecorationSet,
  type ViewUpdate,
} from '@codemirror/view';
import {
  HighlightStyle,
  StreamLanguage,
  bracketMatching,
  indentOnInput,
  syntaxHighlighting,
  syntaxTree,
} from '@codemirror/language';
import { defaultKeymap, history, historyKeymap, indentWithTab, isolateHistory } from '@codemirror/commands';
import { lintGutter, setDiagnostics as lintDiagnostics, type Diagnostic as LintDiagnostic } from '@codemirror/lint';
import { shader } from '@codemirror/legacy-modes/mode/clike';
// @codemirror/language's own dependency: HighlightStyle is defined in terms of its tags.
import { tags as t } from '@lezer/highlight';
import panelCss from './editor.css?raw';
import type { Template } from './templates';
import { EDITOR_CLASS } from './editor-dom';

export interface Diagnostic {
  /** 1-based line in the user's text. */
  line: number;
  message: string;
}
export type StatusKind = 'ok' | 'error' | 'warning' | 'info';
export interface EditorOptions {
  title: string;
  code: string;
  templates: readonly Template[];
  reference: readonly string[];
  compareOptions: readonly string[];
  onChange(code: string): void;
  onRun(): void;
  onCompare(choice: string): void;
  onClose(): void;
}

/** How long the document must rest before onChange hears of it. */
const DEBOUNCE_MS = 300;

/** Marks the transactions of setCode, which the app already knows about. */
const fromApp = Annotation.define<boolean>();

/** Every live editor, in construction order: the open ones share the dock in this order. */
const editors: CodeEditor[] = [];

let sharedSheet: CSSStyleSheet | null = null;
/** One constructed sheet serves every panel; made on first use so importing this file needs no DOM. */
function panelSheet(): CSSStyleSheet {
  if (!sharedSheet) {
    sharedSheet = new CSSStyleSheet();
    sharedSheet.replaceSync(panelCss);
  }
  return sharedSheet;
}

export class CodeEditor {
  readonly element: HTMLElement;
  private readonly options: EditorOptions;
  private readonly view: EditorView;
  private readonly statusLine: HTMLElement;
  private readonly readout: HTMLElement;
  private readonly templateSelect: HTMLSelectElement;
  private readonly compareSelect: HTMLSelectElement;
  private timer: ReturnType<typeof setTimeout> | null = null;
  /** The code the app last heard of (from onChange or setCode); an edit back to it is no change. */
  private known: string;
  private disposed = false;

  constructor(options: EditorOptions) {
    this.options = options;
    this.known = options.code;

    const host = document.createElement('div');
    host.id = uniqueId(`editor-${slug(options.title)}`);
    host.className = EDITOR_CLASS;
    host.setAttribute('role', 'region');
    host.setAttribute('aria-label', `${options.title} code editor`);
    this.element = host;

    const root = host.attachShadow({ mode: 'open' });
    root.adoptedStyleSheets = [panelSheet()];

    const bar = el('div', 'bar');
    const title = el('h2', 'title', options.title);
    const close = el('button', 'close', '×');
    close.type = 'button';
    close.title = 'Close';
    close.setAttribute('aria-label', `Close the ${options.title} editor`);
    bar.append(title, close);

    const code = el('div', 'code');

    this.statusLine = el('p', 'status');
    this.statusLine.dataset.kind = 'info';
    this.statusLine.setAttribute('role', 'status');
    this.statusLine.setAttribute('aria-live', 'polite');

    const row = el('div', 'row');
    this.templateSelect = el('select', 'templates');
    this.templateSelect.setAttribute('aria-label', 'Replace the code with a template');
    // A placeholder first option, put back after each choice, so choosing the same template again still fires.
    this.templateSelect.append(option('', 'Template…'));
    options.templates.forEach((tpl, i) => this.templateSelect.append(option(String(i), tpl.name)));
    const run = el('button', 'run', 'Run');
    run.type = 'button';
    run.title = 'Run the code now (Ctrl+Enter)';
    const compareLabel = el('label', 'compare-label', 'Compare with');
    this.compareSelect = el('select', 'compare');
    for (const choice of options.compareOptions) this.compareSelect.append(option(choice, choice));
    compareLabel.append(this.compareSelect);
    row.append(this.templateSelect, run, compareLabel);

    this.readout = el('p', 'readout');
    this.readout.hidden = true;

    const reference = el('details', 'reference');
    const summary = el('summary', null, 'Functions you can call');
    const list = el('ul', null);
    for (const line of options.reference) list.append(el('li', null, line));
    reference.append(summary, list);

    root.append(bar, code, this.statusLine, row, this.readout, reference);

    this.view = new EditorView({
      root,
      parent: code,
      state: EditorState.create({ doc: options.code, extensions: this.extensions() }),
    });

    close.addEventListener('click', () => {
      this.open = false;
      options.onClose();
    });
    run.addEventListener('click', () => this.run());
    this.templateSelect.addEventListener('change', () => this.chooseTemplate());
    this.compareSelect.addEventListener('change', () => options.onCompare(this.compareSelect.value));

    editors.push(this);
    document.body.append(host);
    restack();
  }

  get code(): string {
    return this.view.state.doc.toString();
  }

  /** Replaces the document without telling onChange (the app set it). Undoable: an undo is the user's edit, and is reported. */
  setCode(code: string): void {
    this.cancelPending();
    this.known = code;
    if (code === this.code) return;
    this.view.dispatch({
      changes: { from: 0, to: this.view.state.doc.length, insert: code },
      selection: { anchor: 0 },
      annotations: [fromApp.of(true), isolateHistory.of('full')],
      scrollIntoView: true,
    });
  }

  /** Error markers at those lines; a line out of range clamps into the document; [] clears. */
  setDiagnostics(list: readonly Diagnostic[]): void {
    const doc = this.view.state.doc;
    const marks: LintDiagnostic[] = list.map((d) => {
      const n = Number.isFinite(d.line) ? Math.min(Math.max(1, Math.floor(d.line)), doc.lines) : doc.lines;
      const line = doc.line(n);
      return { from: line.from, to: line.to, severity: 'error', message: d.message };
    });
    this.view.dispatch(lintDiagnostics(this.view.state, marks));
  }

  setStatus(text: string, kind: StatusKind): void {
    this.statusLine.textContent = text;
    this.statusLine.dataset.kind = kind;
  }

  setCompareReadout(text: string): void {
    this.readout.textContent = text;
    this.readout.hidden = text === '';
  }

  /** Shows `choice` in the compare list without calling onCompare; an unknown choice is ignored. */
  setCompare(choice: string): void {
    if (this.options.compareOptions.includes(choice)) this.compareSelect.value = choice;
  }

  get open(): boolean {
    return !this.element.hidden;
  }

  set open(v: boolean) {
    if (this.open === v) return;
    this.element.hidden = !v;
    restack();
    // CodeMirror measured nothing while hidden.
    if (v) this.view.requestMeasure();
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.cancelPending();
    this.view.destroy();
    this.element.remove();
    editors.splice(editors.indexOf(this), 1);
    restack();
  }

  private extensions(): Extension[] {
    return [
      lineNumbers(),
      lintGutter(),
      highlightActiveLineGutter(),
      highlightSpecialChars(),
      history(),
      drawSelection(),
      indentOnInput(),
      bracketMatching(),
      highlightActiveLine(),
      StreamLanguage.define(shader),
      syntaxHighlighting(glslHighlight),
      extraWords(this.options.reference),
      darkTheme,
      EditorState.tabSize.of(4),
      EditorView.contentAttributes.of({ 'aria-label': `${this.options.title} GLSL code` }),
      keymap.of([
        { key: 'Mod-Enter', run: () => (this.run(), true) },
        ...defaultKeymap,
        ...historyKeymap,
        indentWithTab,
      ]),
      EditorView.updateListener.of((u) => this.changed(u)),
    ];
  }

  /** Schedules onChange after an edit of the user's (any change not from setCode). */
  private changed(update: ViewUpdate): void {
    if (!update.docChanged) return;
    const byUser = update.transactions.some((tr: Transaction) => tr.docChanged && !tr.annotation(fromApp));
    if (!byUser) return;
    this.cancelPending();
    this.timer = setTimeout(() => this.flush(), DEBOUNCE_MS);
  }

  /** Tells onChange now about the document, if it differs from what the app knows. */
  private flush(): void {
    this.cancelPending();
    const code = this.code;
    if (code === this.known) return;
    this.known = code;
    this.options.onChange(code);
  }

  private cancelPending(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
  }

  /** An edit still waiting on the debounce goes out first, so the app runs what is on screen. */
  private run(): void {
    this.flush();
    this.options.onRun();
  }

  private chooseTemplate(): void {
    const tpl = this.options.templates[Number(this.templateSelect.value)];
    this.templateSelect.selectedIndex = 0;
    if (!tpl) return;
    // A user edit, so undo brings the old code back; its own history event, not merged with typing.
    this.view.dispatch({
      changes: { from: 0, to: this.view.state.doc.length, insert: tpl.code },
      selection: { anchor: 0 },
      annotations: isolateHistory.of('full'),
      userEvent: 'input.template',
      scrollIntoView: true,
    });
    this.flush();
    this.view.focus();
  }
}

/** Gives each open editor its slot in the dock, top to bottom in construction order. */
function restack(): void {
  const shown = editors.filter((e) => e.open);
  shown.forEach((e, i) => {
    // CSSOM custom properties, which the CSP allows (a style attribute it would not).
    e.element.style.setProperty('--slot', String(i));
    e.element.style.setProperty('--slots', String(shown.length));
  });
}

/** 'Planet noise' → 'planet'. */
function slug(title: string): string {
  const first = title.trim().split(/\s+/)[0] ?? '';
  return first.toLowerCase().replace(/[^a-z0-9_-]+/g, '') || 'code';
}

/** The id, or the id with a number after it if the page has one already. */
function uniqueId(id: string): string {
  let candidate = id;
  for (let n = 2; document.getElementById(candidate); n++) candidate = `${id}-${n}`;
  return candidate;
}

function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className: string | null,
  text?: string,
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  if (className) node.className = className;
  if (text !== undefined) node.textContent = text;
  return node;
}

function option(value: string, label: string): HTMLOptionElement {
  const o = document.createElement('option');
  o.value = value;
  o.textContent = label;
  return o;
}

// GLSL ES 3.00 words the legacy shader mode (GLSL 1.x) does not know, highlighted like its own.
const ES3_TYPES =
  'uint uvec2 uvec3 uvec4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4 sampler2DArray isampler2D usampler2D';
const ES3_KEYWORDS = 'precision highp mediump lowp switch case default flat smooth centroid invariant layout';
const ES3_BUILTINS =
  'trunc round roundEven sinh cosh tanh asinh acosh atanh isnan isinf modf ' +
  'floatBitsToInt floatBitsToUint intBitsToFloat uintBitsToFloat packSnorm2x16 unpackSnorm2x16 packUnorm2x16 unpackUnorm2x16 packHalf2x16 unpackHalf2x16 ' +
  'outerProduct transpose determinant inverse texture textureLod textureOffset texelFetch textureSize textureGrad';

/**
 * Marks the app's functions (named in the reference lines, `float perlin(vec3 p)` → perlin) and
 * the GLSL ES 3.00 words, outside comments and preprocessor lines.
 */
function extraWords(reference: readonly string[]): Extension {
  const kinds = new Map<string, Decoration>();
  const mark = (words: string, cls: string) => {
    const deco = Decoration.mark({ class: cls });
    for (const w of words.split(' ')) kinds.set(w, deco);
  };
  mark(ES3_TYPES, 'cm-glsl-type');
  mark(ES3_KEYWORDS, 'cm-glsl-keyword');
  mark(ES3_BUILTINS, 'cm-glsl-builtin');
  const appFn = Decoration.mark({ class: 'cm-app-function' });
  for (const line of reference) {
    const name = /([A-Za-z_]\w*)\s*\(/.exec(line)?.[1];
    if (name) kinds.set(name, appFn);
  }

  const decorator = new MatchDecorator({
    regexp: /\b[A-Za-z_]\w*\b/g,
    decoration: (match, view, pos) => {
      const deco = kinds.get(match[0]);
      if (!deco) return null;
      const token = syntaxTree(view.state).resolveInner(pos, 1).name;
      return /comment|meta|string/.test(token) ? null : deco;
    },
  });
  return ViewPlugin.fromClass(
    class {
      decorations: DecorationSet;
      constructor(view: EditorView) {
        this.decorations = decorator.createDeco(view);
      }
      update(u: ViewUpdate) {
        this.decorations = decorator.updateDeco(u, this.decorations);
      }
    },
    { decorations: (v) => v.decorations },
  );
}

const color = {
  text: '#dfe6f3',
  dim: '#6f7d96',
  keyword: '#c792ea',
  type: '#7fdbca',
  builtin: '#82aaff',
  appFunction: '#ffcb6b',
  number: '#f78c6c',
  atom: '#ff9e7a',
  operator: '#89ddff',
  meta: '#f07178',
  string: '#c3e88d',
  comment: '#7b879e',
  invalid: '#ff5370',
};

const glslHighlight = HighlightStyle.define([
  { tag: t.keyword, color: color.keyword },
  { tag: t.typeName, color: color.type },
  { tag: t.standard(t.variableName), color: color.builtin },
  { tag: t.definition(t.variableName), color: color.builtin },
  { tag: [t.number, t.bool], color: color.number },
  { tag: t.atom, color: color.atom },
  { tag: t.operator, color: color.operator },
  { tag: [t.meta, t.processingInstruction], color: color.meta },
  { tag: t.string, color: color.string },
  { tag: t.comment, color: color.comment, fontStyle: 'italic' },
  { tag: t.invalid, color: color.invalid },
]);

const mono = "ui-monospace, SFMono-Regular, Menlo, Consolas, 'DejaVu Sans Mono', 'Liberation Mono', monospace";

const darkTheme = EditorView.theme(
  {
    '&': { height: '100%', color: color.text, backgroundColor: '#0a0e18', fontSize: '12px' },
    '&.cm-focused': { outline: 'none' },
    '.cm-scroller': { fontFamily: mono, lineHeight: '1.45' },
    '.cm-content': { caretColor: '#ffcc66', padding: '4px 0' },
    '.cm-cursor, .cm-dropCursor': { borderLeftColor: '#ffcc66' },
    '&.cm-focused > .cm-scroller > .cm-selectionLayer .cm-selectionBackground, .cm-selectionBackground, .cm-content ::selection':
      {
        backgroundColor: '#2b3f66',
      },
    '.cm-activeLine': { backgroundColor: 'rgba(255, 255, 255, 0.035)' },
    '.cm-gutters': { backgroundColor: '#111729', color: color.dim, borderRight: '1px solid #1e2740' },
    '.cm-activeLineGutter': { backgroundColor: 'rgba(255, 255, 255, 0.06)', color: '#c3cde0' },
    '.cm-lineNumbers .cm-gutterElement': { padding: '0 6px 0 8px' },
    '&.cm-focused .cm-matchingBracket': { backgroundColor: 'rgba(130, 170, 255, 0.28)', color: 'inherit' },
    '&.cm-focused .cm-nonmatchingBracket': { backgroundColor: 'rgba(255, 83, 112, 0.35)' },
    '.cm-glsl-type': { color: color.type },
    '.cm-glsl-keyword': { color: color.keyword },
    '.cm-glsl-builtin': { color: color.builtin },
    '.cm-app-function': { color: color.appFunction },
    '.cm-tooltip': {
      backgroundColor: '#151b2c',
      color: color.text,
      border: '1px solid #2c3650',
      fontFamily: 'system-ui, sans-serif',
    },
    '.cm-diagnostic': { whiteSpace: 'pre-wrap' },
    '.cm-diagnostic-error': { borderLeftColor: '#ff5370' },
    '.cm-panels': { backgroundColor: '#111729', color: color.text },
    '.cm-panels.cm-panels-bottom': { borderTop: '1px solid #2c3650' },
    '.cm-panel.cm-panel-lint ul [aria-selected]': { backgroundColor: '#2b3f66' },
  },
  { dark: true },
);
