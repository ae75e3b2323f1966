// "Copy GLSL": an object's noise as one self-contained GLSL ES 3.00 function, float noiseLab(vec3 p),
// written by src/noise/glsl.ts (the package's GLSL too), with the panel's words for its settings.
// The chunks' comments are about the app (its renderer, its controls) and are left out.
import { version } from '../../package.json';
import { noiseGlsl } from '../noise/glsl';
import { objectNoise, type ObjectNoise, type Source } from '../model/object-noise';
import type { Params } from '../model/params';

export { USER_CODE_MARK } from '../noise/glsl';

/** The settings as the panel names them, only those the basis reads. */
function settingsOf(source: Source, values: Params['planet'], noise: ObjectNoise, time: number): string[] {
  const s = noise.settings;
  const basis = s.basis ?? 'perlin';
  const own =
    basis === 'value'
      ? `, interpolation ${values.interpolation}`
      : basis === 'worley'
        ? `, return ${values.worleyReturn}, distance ${values.distance}, jitter ${values.jitter}`
        : basis === 'custom'
          ? ': your own float userNoise(vec3 p), below'
          : basis === 'gabor'
            ? `, ${values.gaborDirections}, F0 ${values.gaborFrequency} cycles a cell, orientation ${values.orientation}°, bandwidth ${values.bandwidth}, impulses ${values.impulses} a cell`
            : '';
  const lines = [
    `basis ${basis}${own}`,
    `fractal ${s.fractal ?? 'fbm'}, octaves ${s.octaves}, frequency ${s.frequency}, lacunarity ${s.lacunarity}, persistence ${s.persistence}, seed ${s.seed ?? 0}`,
    s.warp ? `warp ${s.warp}: the sum f is taken at p + ${s.warp} f(p) on each axis` : 'warp 0',
    noise.tile
      ? `period ${noise.lattice} cells: repeats every ${noise.lattice} / ${s.frequency} = ${+(noise.lattice / s.frequency).toPrecision(6)} along x, y and z`
      : noise.lattice
        ? `period none (the lattice wraps every ${noise.lattice} cells, but the octaves do not tile)`
        : 'period none',
  ];
  if (source === 'cloud')
    lines.push(`each octave's drift at t = ${+time.toFixed(3)} s built in (the cloud's noise moves with time)`);
  return lines;
}

/**
 * The GLSL for `source`'s noise as `params` set it, at scene time `time` (the cloud drifts).
 * Throws if a uniform of the chunks has no constant here: then the export would not compile.
 */
export function exportGlsl(params: Params, source: Source, time = 0): string {
  const noise = objectNoise(params, source, time);
  const where =
    source === 'planet'
      ? "Noise Lab's planet evaluates it on its unit sphere, p its surface normal"
      : params[source].shape === 'layer'
        ? "Noise Lab's cloud layer evaluates it at points relative to the planet's centre, turned with the planet and its weather"
        : "Noise Lab's cloud evaluates it at points relative to its box's centre";
  return noiseGlsl(noise, {
    title: `the ${source}'s noise`,
    settings: settingsOf(source, params[source], noise, time),
    where,
    version,
  });
}
