import GUI, { type Controller } from 'lil-gui';
import { applies, inertReason, type Capabilities } from './applies';
import { narrowScreen } from './layout';
import { SCHEMA, SPEC_BY_PATH, groupOf, keyOf, type Group, type ParamSpec } from '../model/params';
import { PRESETS } from './presets';
import { STEPS } from '../model/steps';
import type { ParamStore } from '../model/store';

const FOLDERS: Record<Group, string> = {
  planet: 'Planet',
  cloud: 'Cloud',
  light: 'Light',
  animation: 'Animation',
  view: 'View',
  explorer: 'Noise view',
  export: 'Export',
};
// Geometry rebuilds are slow: apply them when the drag ends, not on every step.
const ON_FINISH = new Set(['planet.detail']);
const STORAGE_KEY = 'noise-lab:presets';
const SHARE_FOLDER = 'Share & save';
/**
 * The folders open on first load: with them the panel fits a 1280×720 window. A phone's panel
 * starts closed and scrolls, every folder open inside it, as it always has.
 */
const OPEN_FOLDERS: ReadonlySet<Group> = new Set(['planet']);

export interface GuiActions {
  reset(): void;
  applyPreset(name: string): void;
  copyLink(): void;
  savePng(): void;
  /**
   * An export to a file: the noise view's source as a PNG (export.size, .bits, .tile), the planet
   * as a .glb (export.detail), or its maps (export.size, .layout). While one runs, a click cancels it.
   */
  export(kind: 'exportPng' | 'exportPlanet' | 'exportMaps'): void;
  /** The noise view's source as GLSL on the clipboard. */
  copyGlsl(): void;
  applyStep(name: string): void;
  /** Open the custom basis's code editor of the planet or the cloud. */
  editCode(source: 'planet' | 'cloud'): void;
}

/** What lil-gui's save() returns. */
interface Saved {
  controllers: Record<string, unknown>;
  folders: Record<string, Saved>;
}

/**
 * The panel, built from the schema. Controllers bind to accessors that read the store and
 * write through store.set, so every write — a slider, lil-gui's load(), a typed value — is
 * validated like the URL, and the uniforms follow.
 */
export function createGui(store: ParamStore, actions: GuiActions, can: Capabilities, preset = PRESETS[0]!.name): GUI {
  // Its stylesheet is linked (main.ts imports it), not injected: the page's CSP allows no inline style.
  const gui = new GUI({ title: 'Noise Lab', injectStyles: false });
  const choice = { preset };
  explain(
    gui
      .add(
        choice,
        'preset',
        PRESETS.map((p) => p.name),
      )
      .name('Preset')
      .onChange((name: string) => actions.applyPreset(name)),
    'A built-in look: it sets the controls it names and returns the rest to their defaults.',
  );

  const folders = new Map<Group, GUI>();
  for (const [group, title] of Object.entries(FOLDERS) as [Group, string][])
    folders.set(group, gui.addFolder(title).open(narrowScreen() || OPEN_FOLDERS.has(group)));
  // The lecture's steps head the noise view's folder (src/model/steps.ts).
  const step = { step: '' };
  explain(
    folders
      .get('explorer')!
      .add(
        step,
        'step',
        STEPS.map((s) => s.name),
      )
      .name('Step')
      .onChange((name: string) => actions.applyStep(name)),
    "One step of the lecture: it sets the planet's noise, opens the noise view and says what to look for.",
  );
  for (const spec of SCHEMA) explain(addController(folders.get(groupOf(spec))!, store, spec, actions), spec.help);
  explain(
    folders.get('view')!.add(actions, 'reset').name('Reset'),
    'Every control back to its default, and the camera to its start.',
  );
  const exports = {
    exportPng: () => actions.export('exportPng'),
    copyGlsl: () => actions.copyGlsl(),
    exportPlanet: () => actions.export('exportPlanet'),
    exportMaps: () => actions.export('exportMaps'),
  };
  for (const [key, name, help] of [
    [
      'exportPng',
      'Save noise PNG',
      "Saves the noise view's source as a greyscale PNG, with the size, bits and tiling above.",
    ],
    ['copyGlsl', 'Copy GLSL', "Copies the source's noise as one self-contained GLSL function."],
    [
      'exportPlanet',
      'Export planet (.glb)',
      'The planet as drawn, a glTF mesh at Mesh detail in Mesh colour. Click again to cancel.',
    ],
    [
      'exportMaps',
      'Save planet maps',
      'Its height (16-bit), normal and colour maps, Size wide, zipped. Click again to cancel.',
    ],
  ] as const)
    explain(folders.get('export')!.add(exports, key).name(name), help);

  addShareFolder(gui, store, actions);
  // Show only what can change the picture now, and say why where it cannot (src/panel/applies.ts).
  const follow = (): void => {
    for (const c of gui.controllersRecursive()) {
      const path = c.domElement.dataset.path;
      const spec = path === undefined ? undefined : SPEC_BY_PATH.get(path);
      if (!spec) continue;
      c.show(applies(spec.path, store.params, can));
      // An open help line goes with its control.
      const line = c.domElement.nextElementSibling;
      if (c._hidden && line instanceof HTMLElement && line.classList.contains('help')) line.hidden = true;
      const why = inertReason(spec.path, can);
      c.enable(why === '');
      c.$name.title = why === '' ? spec.help : `${spec.help} ${why}`;
      c.domElement.dataset.inert = why;
    }
    for (const folder of folders.values()) folder.show(folder.controllers.some((c) => !c._hidden));
  };
  follow();
  // Writes from the URL, presets or the console API show in the panel too.
  store.onAny(() => {
    follow();
    gui.controllersRecursive().forEach((c) => c.updateDisplay());
  });
  return gui;
}

/**
 * A control's help: the name's tooltip and title, and a line under the control that a tap on the
 * name shows and hides (a phone has no hover). The tap does not toggle a checkbox's value.
 */
function explain(c: Controller, help: string): Controller {
  c.$name.title = help;
  // A button's name is the button: a tap presses it, and the title stays its help.
  if (typeof (c.object as Record<string, unknown>)[c.property] === 'function') return c;
  const line = document.createElement('div');
  line.className = 'help';
  line.hidden = true;
  c.$name.addEventListener('click', (e) => {
    e.preventDefault();
    line.textContent = c.$name.title;
    line.hidden = !line.hidden;
    if (!line.hidden) c.domElement.after(line);
  });
  return c;
}

function addController(folder: GUI, store: ParamStore, spec: ParamSpec, actions: GuiActions): Controller {
  const key = keyOf(spec);
  // The code is edited in its own editor beside the scene; the panel has the button that opens it.
  if (spec.kind === 'code') {
    const c = folder
      .add({ edit: () => actions.editCode(groupOf(spec) as 'planet' | 'cloud') }, 'edit')
      .name('Edit code…');
    c.domElement.dataset.path = spec.path;
    return c;
  }
  let pending: unknown;
  const deferred = ON_FINISH.has(spec.path);
  const write = (v: unknown): void => {
    const r = store.set(spec.path, v);
    if (r.warning) console.warn(`[noise-lab] ${r.warning}`);
  };
  const binding: Record<string, unknown> = {};
  Object.defineProperty(binding, key, {
    enumerable: true,
    get: () => (deferred && pending !== undefined ? pending : store.get(spec.path)),
    set: (v: unknown) => (deferred ? (pending = v) : write(v)),
  });
  let c: Controller;
  if (spec.kind === 'number') c = folder.add(binding, key, spec.min, spec.max, spec.step);
  else if (spec.kind === 'enum') c = folder.add(binding, key, [...spec.options]);
  else c = folder.add(binding, key);
  c.name(spec.name);
  c.domElement.dataset.path = spec.path;
  if (deferred) {
    c.onFinishChange(() => {
      const v = pending;
      pending = undefined;
      if (v !== undefined) write(v);
      c.updateDisplay();
    });
  }
  return c;
}

/** Copy link, Save PNG, and named looks kept in localStorage in lil-gui's save() format. */
function addShareFolder(gui: GUI, store: ParamStore, actions: GuiActions): void {
  const folder = gui.addFolder(SHARE_FOLDER);
  explain(folder.add(actions, 'copyLink').name('Copy link'), 'Copies a link that opens this look, camera included.');
  explain(folder.add(actions, 'savePng').name('Save PNG (S)'), 'Saves the picture on screen as a PNG (shortcut: S).');
  const state = { name: 'My look', saved: '' };
  let saved = readSaved();
  const savedNames = (): string[] => Object.keys(saved);
  let picker = explain(
    folder.add(state, 'saved', savedNames()).name('Saved looks'),
    'The looks saved in this browser; Load look applies the one chosen.',
  );

  const refresh = (): void => {
    const names = savedNames();
    state.saved = names.includes(state.saved) ? state.saved : (names[0] ?? '');
    picker = explain(
      picker.options(names).name('Saved looks'),
      'The looks saved in this browser; Load look applies the one chosen.',
    );
    picker.domElement.dataset.path = 'saved';
  };
  explain(folder.add(state, 'name').name('Look name'), 'The name Save look keeps the current look under.');
  folder
    .add(
      {
        save: () => {
          const name = state.name.trim().slice(0, 64);
          if (!name) return;
          saved = { ...readSaved(), [name]: snapshot(gui, store) };
          writeSaved(saved);
          state.saved = name;
          refresh();
        },
      },
      'save',
    )
    .name('Save look');
  explain(folder.controllers.at(-1)!, 'Keeps every control as it is now, under the name above, in this browser.');
  folder
    .add(
      {
        load: () => {
          const look = saved[state.saved];
          if (look) applyLook(store, look);
        },
      },
      'load',
    )
    .name('Load look');
  explain(folder.controllers.at(-1)!, 'Sets every control as the chosen look had it.');
  folder
    .add(
      {
        remove: () => {
          if (!state.saved) return;
          saved = readSaved();
          delete saved[state.saved];
          writeSaved(saved);
          refresh();
        },
      },
      'remove',
    )
    .name('Delete look');
  explain(folder.controllers.at(-1)!, 'Forgets the chosen look.');
  refresh();
  folder.close();
}

/** Every parameter from the look; one it does not hold (a control added since it was saved) goes back to its default. */
function applyLook(store: ParamStore, look: Saved): void {
  const values: Record<string, unknown> = {};
  for (const spec of SCHEMA) values[spec.path] = look.folders[FOLDERS[groupOf(spec)]]?.controllers[spec.name];
  // A look saved before Amplitude was normalised has no Heights: it keeps the rule it was saved with.
  if (look.folders[FOLDERS.planet]) values['planet.heights'] ??= 'as it comes';
  store.assign(values).forEach((w) => console.warn(`[noise-lab] saved look: ${w}`));
}

/** lil-gui's save(), without the Preset picker and this folder: a look is the parameters only. The code, edited outside the panel, is added by its name. */
function snapshot(gui: GUI, store: ParamStore): Saved {
  const s = gui.save() as Saved;
  delete s.controllers.Preset;
  delete s.folders[SHARE_FOLDER];
  for (const spec of SCHEMA)
    if (spec.kind === 'code') s.folders[FOLDERS[groupOf(spec)]]!.controllers[spec.name] = store.get(spec.path);
  return s;
}

/** The saved looks; a corrupt store, or a corrupt entry, is skipped with a warning. */
function readSaved(): Record<string, Saved> {
  let raw: string | null = null;
  try {
    raw = localStorage.getItem(STORAGE_KEY);
  } catch {
    return {};
  }
  if (raw === null) return {};
  let parsed: unknown;
  try {
    parsed = JSON.parse(raw);
  } catch {
    console.warn(`[noise-lab] saved looks in localStorage["${STORAGE_KEY}"] are not JSON; ignoring them`);
    return {};
  }
  if (typeof parsed !== 'object' || parsed === null || Array.isArray(parsed)) {
    console.warn(`[noise-lab] saved looks in localStorage["${STORAGE_KEY}"] are not an object; ignoring them`);
    return {};
  }
  const out: Record<string, Saved> = {};
  for (const [name, entry] of Object.entries(parsed)) {
    const ok = isSaved(entry);
    if (ok) out[name] = entry as Saved;
    else console.warn(`[noise-lab] saved look ${JSON.stringify(name.slice(0, 64))} is corrupt; ignoring it`);
  }
  return out;
}

/** lil-gui's save() shape, all the way down: what applyLook reads. */
function isSaved(v: unknown): v is Saved {
  if (typeof v !== 'object' || v === null) return false;
  const { controllers, folders } = v as Partial<Saved>;
  if (typeof controllers !== 'object' || controllers === null || typeof folders !== 'object' || folders === null)
    return false;
  return Object.values(folders).every(isSaved);
}

function writeSaved(saved: Record<string, Saved>): void {
  try {
    localStorage.setItem(STORAGE_KEY, JSON.stringify(saved));
  } catch (err) {
    console.warn(`[noise-lab] could not save looks: ${err instanceof Error ? err.message : String(err)}`);
  }
}
