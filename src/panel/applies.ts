// Which controls can change what is on screen now. The panel shows only those (src/panel/gui.ts), so a
// newcomer never meets a slider that does nothing: another basis's options, the cloud's light in
// the noise view, the slice's controls in the scene.
import { PERIODIC_BASES } from '../noise/fbm';
import { GABOR_CONTROLS, NOISE_INPUTS, tilePeriod, type Params } from '../model/params';
import { marchesPlain, mayBake, type Quality } from '../model/quality';

/** What the machine and the page allow, which the parameters alone do not say. */
export interface Capabilities {
  /** Float render targets: the cloud can bake its noise, the history can be kept. */
  readonly floatTargets: boolean;
  /** Linear filtering of float textures: the noise view can store its slice. */
  readonly storeSlice: boolean;
  /** Time held by the link (`?t=`): nothing runs it, so what only moves time does nothing. */
  readonly frozenTime: boolean;
}

/** The parameters each basis alone reads. */
const BASIS_OWN: Readonly<Record<string, string>> = {
  interpolation: 'value',
  worleyReturn: 'worley',
  distance: 'worley',
  jitter: 'worley',
  code: 'custom',
  ...Object.fromEntries(GABOR_CONTROLS.map((k) => [k, 'gabor'])),
};
const NOISE = new Set(NOISE_INPUTS);

/** Whether the control at `path` can change the picture in this state (the Export folder's: the export). */
export function applies(path: string, p: Params, can: Capabilities): boolean {
  const dot = path.indexOf('.');
  const group = path.slice(0, dot) as keyof Params;
  const key = path.slice(dot + 1);
  const scene = p.view.mode === 'scene';
  switch (group) {
    case 'planet':
    case 'cloud': {
      // The difference layer sets the basis beside a built-in function, in the noise view only.
      const comparing = !scene && p.explorer.source === group && p.explorer.layer === 'difference';
      if (key === 'compare') return comparing;
      if (NOISE.has(key) && !noiseApplies(key, p[group], comparing ? (p[group].compare as string) : null)) return false;
      if (!scene) {
        // The slice shows one object's noise; the planet's palette colours it on request.
        if (p.explorer.source === group && NOISE.has(key)) return true;
        return group === 'planet' && p.explorer.colormap === 'palette' && (key === 'palette' || key === 'seaLevel');
      }
      if (key === 'enabled') return true;
      if (!p[group].enabled) return false;
      if (group === 'planet') return key !== 'seaLevel' || p.planet.palette === 'terrain';
      // The user's noise is baked only where they say it repeats (Cloud.baked).
      if (key === 'noiseSource')
        return (
          can.floatTargets &&
          mayBake(p.cloud.quality as Quality) &&
          PERIODIC_BASES.includes(p.cloud.basis as string) &&
          p.cloud.basis !== 'gabor' &&
          (p.cloud.basis !== 'custom' || tilePeriod(p.cloud) > 0)
        );
      if (key === 'temporal') return can.floatTargets && !marchesPlain(p.cloud.quality as Quality);
      if (key === 'cycle')
        return can.floatTargets && !marchesPlain(p.cloud.quality as Quality) && (p.cloud.temporal as boolean);
      if (key === 'erosionFrequency') return (p.cloud.erosion as number) > 0;
      if (key === 'layerBase' || key === 'layerTop' || key === 'bands') return p.cloud.shape === 'layer';
      return true;
    }
    case 'light':
      return scene;
    case 'animation':
      // In the noise view only the cloud's noise moves with time.
      return scene || p.explorer.source === 'cloud';
    case 'view':
      if (key === 'wireframe') return scene && (p.planet.enabled as boolean);
      if (key === 'autoRotate') return scene && (p.planet.enabled as boolean);
      return true;
    case 'explorer': {
      if (scene) return false;
      // The slice is stored over one period: it needs its source's.
      const stores = can.storeSlice && tilePeriod(p[p.explorer.source as 'planet' | 'cloud']) > 0;
      // A sphere's surface has no depth to slide, no lattice lines to draw and nothing stored.
      const plane = p.explorer.surface === 'plane';
      if (key === 'storage') return plane && stores;
      if (key === 'texels') return plane && stores && p.explorer.storage === 'baked';
      if (key === 'z' || key === 'lattice') return plane;
      return true;
    }
    case 'export':
      // A tile is one period of the slice: it needs a period and the plane.
      return (
        key !== 'tile' || (p.explorer.surface === 'plane' && tilePeriod(p[p.explorer.source as 'planet' | 'cloud']) > 0)
      );
  }
}

/** A noise control applies when the object's basis reads it, or the function it is compared with (value noise's interpolation, Worley's cells). */
function noiseApplies(key: string, values: Params['planet'], compare: string | null): boolean {
  const basis = values.basis as string;
  // One octave has no next one to weigh or to scale.
  if (key === 'persistence' || key === 'lacunarity') return (values.octaves as number) > 1;
  if (key === 'period') return PERIODIC_BASES.includes(basis);
  if (key === 'orientation') return basis === 'gabor' && values.gaborDirections === 'anisotropic';
  const own = BASIS_OWN[key];
  return own === undefined || own === basis || compare === own;
}

/** What acts only as time passes: reuse between frames, the clock, the spin (which turns on or off from where the planet is). */
const TIMED = new Set(['cloud.temporal', 'cloud.cycle', 'animation.speed', 'animation.paused', 'view.autoRotate']);

/**
 * Why a shown control changes nothing now, or '' when it does: the panel puts this in its title
 * and greys it. Only time held by the link does this; everything else that cannot act is hidden.
 */
export function inertReason(path: string, can: Capabilities): string {
  if (!can.frozenTime) return '';
  if (TIMED.has(path))
    return 'The link holds time still (?t=), so this changes nothing until time runs; open the page without ?t= to use it.';
  return '';
}
