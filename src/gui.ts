import GUI, { type Controller } from 'lil-gui';
import { PERIODIC_BASES } from './noise/fbm';
import { GABOR_CONTROLS, SCHEMA, groupOf, keyOf, type Group, type ParamSpec } from './params';
import { PRESETS } from './presets';
import { STEPS } from './steps';
import type { ParamStore } from './store';

const FOLDERS: Record<Group, string> = { planet: 'Planet', cloud: 'Cloud', light: 'Light', animation: 'Animation', view: 'View', explorer: 'Noise view', export: 'Export' };
// Geometry rebuilds are slow: apply them when the drag ends, not on every step.
const ON_FINISH = new Set(['planet.detail']);
const STORAGE_KEY = 'noise-lab:presets';
const SHARE_FOLDER = 'Share & save';

export interface GuiActions {
  reset(): void;
  applyPreset(name: string): void;
  copyLink(): void;
  savePng(): void;
  /** The noise view's source as a PNG (export.size, .bits, .tile), and as GLSL on the clipboard. */
  exportPng(): void;
  copyGlsl(): void;
  applyStep(name: string): void;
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
export function createGui(store: ParamStore, actions: GuiActions, preset = PRESETS[0]!.name): GUI {
  // Its stylesheet is linked (main.ts imports it), not injected: the page's CSP allows no inline style.
  const gui = new GUI({ title: 'Noise Lab', injectStyles: false });
  const choice = { preset };
  gui.add(choice, 'preset', PRESETS.map((p) => p.name)).name('Preset').onChange((name: string) => actions.applyPreset(name));

  const folders = new Map<Group, GUI>();
  for (const [group, title] of Object.entries(FOLDERS) as [Group, string][]) folders.set(group, gui.addFolder(title));
  // The lecture's steps head the noise view's folder (src/steps.ts).
  const step = { step: '' };
  folders.get('explorer')!.add(step, 'step', STEPS.map((s) => s.name)).name('Step').onChange((name: string) => actions.applyStep(name));
  for (const spec of SCHEMA) addController(folders.get(groupOf(spec))!, store, spec);
  folders.get('view')!.add(actions, 'reset').name('Reset');
  folders.get('export')!.add(actions, 'exportPng').name('Save noise PNG');
  folders.get('export')!.add(actions, 'copyGlsl').name('Copy GLSL');

  // Interpolation only shapes value noise: grey it out for the others. Only a basis that tiles
  // can be baked or given a period (simplex's skewed lattice does not), and Gabor is always
  // baked: grey out the cloud's Noise source for those, and Period for simplex.
  const follow = (group: 'planet' | 'cloud', property: string, shown: (basis: string) => boolean): void => {
    const controller = folders.get(group)!.controllers.find((c) => c.property === property);
    const sync = (): void => void controller?.enable(shown(store.params[group].basis as string));
    store.on(`${group}.basis`, sync);
    sync();
  };
  for (const group of ['planet', 'cloud'] as const) {
    follow(group, 'interpolation', (basis) => basis === 'value');
    for (const property of ['worleyReturn', 'distance', 'jitter']) follow(group, property, (basis) => basis === 'worley');
    for (const property of GABOR_CONTROLS) follow(group, property, (basis) => basis === 'gabor');
    follow(group, 'period', (basis) => PERIODIC_BASES.includes(basis));
  }
  follow('cloud', 'noiseSource', (basis) => PERIODIC_BASES.includes(basis) && basis !== 'gabor');

  addShareFolder(gui, store, actions);
  // Writes from the URL, presets or the console API show in the panel too.
  store.onAny(() => gui.controllersRecursive().forEach((c) => c.updateDisplay()));
  return gui;
}

function addController(folder: GUI, store: ParamStore, spec: ParamSpec): Controller {
  const key = keyOf(spec);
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
  folder.add(actions, 'copyLink').name('Copy link');
  folder.add(actions, 'savePng').name('Save PNG (S)');
  const state = { name: 'My look', saved: '' };
  let saved = readSaved();
  const savedNames = (): string[] => Object.keys(saved);
  let picker = folder.add(state, 'saved', savedNames()).name('Saved looks');

  const refresh = (): void => {
    const names = savedNames();
    state.saved = names.includes(state.saved) ? state.saved : (names[0] ?? '');
    picker = picker.options(names).name('Saved looks');
    picker.domElement.dataset.path = 'saved';
  };
  folder.add(state, 'name').name('Look name');
  folder.add({
    save: () => {
      const name = state.name.trim().slice(0, 64);
      if (!name) return;
      saved = { ...readSaved(), [name]: snapshot(gui) };
      writeSaved(saved);
      state.saved = name;
      refresh();
    },
  }, 'save').name('Save look');
  folder.add({
    load: () => {
      const look = saved[state.saved];
      if (look) applyLook(store, look);
    },
  }, 'load').name('Load look');
  folder.add({
    remove: () => {
      if (!state.saved) return;
      saved = readSaved();
      delete saved[state.saved];
      writeSaved(saved);
      refresh();
    },
  }, 'remove').name('Delete look');
  refresh();
  folder.close();
}

/** Every parameter from the look; one it does not hold (a control added since it was saved) goes back to its default. */
function applyLook(store: ParamStore, look: Saved): void {
  const values: Record<string, unknown> = {};
  for (const spec of SCHEMA) values[spec.path] = look.folders[FOLDERS[groupOf(spec)]]?.controllers[spec.name];
  store.assign(values).forEach((w) => console.warn(`[noise-lab] saved look: ${w}`));
}

/** lil-gui's save(), without the Preset picker and this folder: a look is the parameters only. */
function snapshot(gui: GUI): Saved {
  const s = gui.save() as Saved;
  delete s.controllers['Preset'];
  delete s.folders[SHARE_FOLDER];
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
  if (typeof controllers !== 'object' || controllers === null || typeof folders !== 'object' || folders === null) return false;
  return Object.values(folders).every(isSaved);
}

function writeSaved(saved: Record<string, Saved>): void {
  try {
    localStorage.setItem(STORAGE_KEY, JSON.stringify(saved));
  } catch (err) {
    console.warn(`[noise-lab] could not save looks: ${err instanceof Error ? err.message : String(err)}`);
  }
}
