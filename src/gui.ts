import GUI, { type Controller } from 'lil-gui';
import { SCHEMA, groupOf, keyOf, type Group } from './params';
import type { ParamStore } from './store';

const FOLDERS: Record<Group, string> = { planet: 'Planet', cloud: 'Cloud', animation: 'Animation', view: 'View' };
// Geometry rebuilds are slow: apply them when the drag ends, not on every step.
const ON_FINISH = new Set(['planet.detail']);

/** Build the panel from the schema. Each controller writes through the store, which feeds the uniforms. */
export function createGui(store: ParamStore, actions: { reset: () => void }): GUI {
  const gui = new GUI({ title: 'Noise Lab' });
  const folders = new Map<Group, GUI>();
  for (const [group, title] of Object.entries(FOLDERS) as [Group, string][]) folders.set(group, gui.addFolder(title));

  for (const spec of SCHEMA) {
    const folder = folders.get(groupOf(spec))!;
    const target = store.params[groupOf(spec)];
    const key = keyOf(spec);
    let c: Controller;
    if (spec.kind === 'number') c = folder.add(target, key, spec.min, spec.max, spec.step);
    else if (spec.kind === 'enum') c = folder.add(target, key, [...spec.options]);
    else c = folder.add(target, key);
    c.name(spec.name);
    c.domElement.dataset.path = spec.path;
    const apply = (v: unknown): void => {
      const r = store.set(spec.path, v);
      if (r.warning) console.warn(`[noise-lab] ${r.warning}`);
    };
    if (ON_FINISH.has(spec.path)) c.onFinishChange(apply);
    else c.onChange(apply);
  }
  folders.get('view')!.add(actions, 'reset').name('Reset');

  // Interpolation only shapes value noise: grey it out for Perlin.
  for (const group of ['planet', 'cloud'] as const) {
    const interpolation = folders.get(group)!.controllers.find((c) => c.property === 'interpolation');
    const sync = (): void => void interpolation?.enable(store.params[group].basis === 'value');
    store.on(`${group}.basis`, sync);
    sync();
  }

  // Writes from the URL or the console API show in the panel too.
  store.onAny(() => gui.controllersRecursive().forEach((c) => c.updateDisplay()));
  return gui;
}
