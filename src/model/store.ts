import {
  SCHEMA,
  SPEC_BY_PATH,
  coerce,
  defaults,
  groupOf,
  keyOf,
  uniformValue,
  type Group,
  type ParamSpec,
  type Params,
  type UniformName,
  type Value,
} from './params';

type Listener = (value: Value, spec: ParamSpec) => void;
type Guard = (value: Value) => string | null;
/** A group's uniforms, by the names the schema gives them. */
export type GroupUniforms<G extends Group> = G extends Group
  ? Record<UniformName<G>, { value: number | boolean }>
  : never;
/** Call it to stop listening. */
export type Unsubscribe = () => void;

/** The live parameter values. Every write goes through the schema's validation. */
export class ParamStore {
  readonly params: Params = defaults();
  private readonly listeners = new Map<string, Set<Listener>>();
  private readonly anyListeners = new Set<Listener>();
  private readonly guards = new Map<string, Guard>();

  get(path: string): Value | undefined {
    const spec = SPEC_BY_PATH.get(path);
    return spec ? this.params[groupOf(spec)][keyOf(spec)] : undefined;
  }

  /**
   * Validate and apply. Returns the warning, if any; never throws on bad input. Listeners hear
   * only real changes: writing the value a parameter already has is not an event.
   */
  set(path: string, raw: unknown): { ok: boolean; changed: boolean; warning?: string } {
    const spec = typeof path === 'string' ? SPEC_BY_PATH.get(path) : undefined;
    if (!spec)
      return { ok: false, changed: false, warning: `unknown parameter ${JSON.stringify(String(path).slice(0, 64))}` };
    const c = coerce(spec, raw);
    if (!c.ok) return { ok: false, changed: false, warning: c.warning };
    const values = this.params[groupOf(spec)];
    if (values[keyOf(spec)] === c.value) return { ok: true, changed: false, warning: c.warning };
    const refused = this.guards.get(path)?.(c.value);
    if (refused) return { ok: false, changed: false, warning: `${path}: ${refused}; keeping the current value` };
    values[keyOf(spec)] = c.value;
    this.listeners.get(path)?.forEach((fn) => fn(c.value, spec));
    this.anyListeners.forEach((fn) => fn(c.value, spec));
    return { ok: true, changed: true, warning: c.warning };
  }

  reset(): void {
    this.assign({});
  }

  /**
   * Give every parameter `within` scope the value `values` holds for its path, or its default:
   * each written once, straight to its final value. A value that does not validate warns and
   * leaves the default. Returns the warnings. Reset, presets and saved looks all come here.
   */
  assign(values: Readonly<Record<string, unknown>>, within: (spec: ParamSpec) => boolean = () => true): string[] {
    const warnings: string[] = [];
    for (const spec of SCHEMA) {
      if (!within(spec)) continue;
      const given = Object.hasOwn(values, spec.path) ? values[spec.path] : undefined;
      const r = this.set(spec.path, given === undefined ? spec.default : given);
      if (r.warning) warnings.push(r.warning);
      if (!r.ok) this.set(spec.path, spec.default);
    }
    return warnings;
  }

  /**
   * A check a value must pass before it is applied, beyond the schema's: the custom basis's code
   * must compile. It returns why it refuses, or null.
   */
  guard(path: string, check: Guard): Unsubscribe {
    this.guards.set(path, check);
    return () => void (this.guards.get(path) === check && this.guards.delete(path));
  }

  on(path: string, fn: Listener): Unsubscribe {
    let set = this.listeners.get(path);
    if (!set) this.listeners.set(path, (set = new Set()));
    set.add(fn);
    return () => void set.delete(fn);
  }

  onAny(fn: Listener): Unsubscribe {
    this.anyListeners.add(fn);
    return () => void this.anyListeners.delete(fn);
  }

  /** How many listeners are attached, for leak tests. */
  get listenerCount(): number {
    let n = this.anyListeners.size;
    for (const set of this.listeners.values()) n += set.size;
    return n;
  }

  /** Uniforms for every schema entry of the group that names one, at their current values. */
  uniforms<G extends Group>(group: G): GroupUniforms<G> {
    const u: Record<string, { value: number | boolean }> = {};
    for (const [spec, name] of named(group, 'uniform')) u[name] = { value: this.value(spec) };
    return u as GroupUniforms<G>;
  }

  /** Defines for the group's code-path choices, at their current values. */
  defines(group: Group): Record<string, number> {
    const d: Record<string, number> = {};
    for (const [spec, name] of named(group, 'define')) d[name] = this.value(spec) as number;
    return d;
  }

  /** Keep those uniforms in step: a slider reaches its uniform in this one hop. */
  bindUniforms<G extends Group>(group: G, uniforms: GroupUniforms<G>): Unsubscribe {
    return all(
      named(group, 'uniform').map(([spec, name]) => {
        // GroupUniforms<G> has every name the schema gives the group.
        const uniform = (uniforms as Record<string, { value: unknown }>)[name] as { value: unknown };
        return this.on(spec.path, (v) => (uniform.value = uniformValue(spec, v)));
      }),
    );
  }

  /** Keep a material's defines in step; three compiles each variant once and caches it. */
  bindDefines(group: Group, material: { defines: Record<string, unknown>; needsUpdate: boolean }): Unsubscribe {
    return all(
      named(group, 'define').map(([spec, name]) =>
        this.on(spec.path, (v) => {
          material.defines[name] = uniformValue(spec, v);
          material.needsUpdate = true;
        }),
      ),
    );
  }

  private value(spec: ParamSpec): number | boolean {
    return uniformValue(spec, this.params[groupOf(spec)][keyOf(spec)]!);
  }
}

/** The group's schema entries that feed a uniform (or a define), with its name. */
function named(group: Group, field: 'uniform' | 'define'): [ParamSpec, string][] {
  return SCHEMA.filter((s) => groupOf(s) === group && s[field]).map((s) => [s, s[field]!]);
}

/** One handle for many: what a component keeps to let go of everything it listened to. */
export function all(unsubscribers: Unsubscribe[]): Unsubscribe {
  return () => unsubscribers.splice(0).forEach((off) => off());
}
