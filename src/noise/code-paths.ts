// The noise's choices that are code paths, not uniforms: the GLSL's defines and their options.
import { BASES, FRACTALS } from './fbm';
import { GABOR_DIRECTIONS } from './gabor';
import { INTERPOLATIONS } from './value';
import { WORLEY_DISTANCES, WORLEY_RETURNS } from './worley';

/**
 * The noise's code paths, each chosen by a define whose value is the choice's index in its list
 * (a software rasteriser runs every branch of a uniform switch). The panel's controls for them
 * (src/model/params.ts) set the same defines on the app's materials, and an export writes them
 * out (./glsl.ts).
 */
export const CODE_PATHS = {
  basis: { define: 'NOISE_BASIS', options: BASES },
  interpolation: { define: 'NOISE_INTERPOLATION', options: INTERPOLATIONS },
  worleyReturn: { define: 'WORLEY_RETURN', options: WORLEY_RETURNS },
  distance: { define: 'WORLEY_DISTANCE', options: WORLEY_DISTANCES },
  gaborDirections: { define: 'GABOR_DIRECTIONS', options: GABOR_DIRECTIONS },
  fractal: { define: 'NOISE_FRACTAL', options: FRACTALS },
} as const;
