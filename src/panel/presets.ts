import type { Value } from '../model/params';

/** Built-in looks. A preset starts from the defaults and sets only what differs. */
export interface Preset {
  readonly name: string;
  readonly values: Readonly<Record<string, Value>>;
  /** Its Amplitude before Amplitude was normalised (v=2 links), for the links made then (src/panel/url.ts). */
  readonly amplitudeAsItCame?: number;
}

/** The default Amplitude before it was normalised: r = 1 + 0.24 × h, as the noise came. */
export const AMPLITUDE_AS_IT_CAME = 0.24;

export const PRESETS: readonly Preset[] = [
  { name: 'Blue marble', values: {} },
  {
    // Blue marble under a deck of broken cumulus in the climate's bands, its warp swirling it into
    // weather systems; the highest peaks stand out of it.
    name: 'Weather',
    values: {
      'cloud.shape': 'layer',
      'cloud.bands': 1,
      'cloud.coverage': 0.55,
      'cloud.profile': 0.6,
      'cloud.frequency': 1.8,
      'cloud.warp': 0.6,
      'cloud.erosion': 0.35,
      'cloud.erosionFrequency': 7,
      'cloud.density': 30,
    },
  },
  {
    name: 'Rocky moon',
    amplitudeAsItCame: 0.12,
    values: {
      'planet.palette': 'lunar',
      'planet.fractal': 'ridged',
      'planet.octaves': 6,
      'planet.persistence': 0.45,
      'planet.frequency': 1.6,
      'planet.amplitude': 0.1183,
      'planet.seed': 11,
      'planet.detail': 96,
      'cloud.enabled': false,
    },
  },
  {
    name: 'Ocean world',
    amplitudeAsItCame: 0.12,
    values: {
      'planet.seaLevel': 0.5,
      'planet.amplitude': 0.0586,
      'planet.frequency': 2.4,
      'planet.octaves': 7,
      'planet.seed': 3,
      'cloud.coverage': 0.5,
      'cloud.density': 25,
      'cloud.profile': 0.45,
      // Low, thin sheets over the sea, the islands' hills through them.
      'cloud.shape': 'layer',
      'cloud.layerBase': 1.01,
      'cloud.layerTop': 1.045,
      'cloud.frequency': 2.2,
      'cloud.warp': 0.4,
    },
  },
  {
    name: 'Gas giant',
    amplitudeAsItCame: 0,
    values: {
      'planet.palette': 'gas giant',
      'planet.amplitude': 0,
      'planet.warp': 1.8,
      'planet.frequency': 1.1,
      'planet.persistence': 0.55,
      'planet.fractal': 'turbulence',
      'cloud.enabled': false,
      'view.autoRotate': true,
    },
  },
  {
    // A box: one towering storm, lit from the side, is the bench the cloud model grew on.
    name: 'Storm cloud',
    values: {
      'cloud.density': 90,
      'cloud.coverage': 0.75,
      'cloud.profile': 1,
      'cloud.erosion': 0.3,
      'cloud.octaves': 6,
      'cloud.persistence': 0.58,
      'cloud.warp': 1.1,
      'cloud.anisotropy': 0.2,
      'cloud.frequency': 2.2,
      'cloud.sunlight': 0.15,
      'planet.palette': 'cosine',
      'animation.speed': 2.5,
    },
  },
];

/** The preset whose name matches, ignoring case and surrounding space. */
export function findPreset(name: string): Preset | undefined {
  const key = name.trim().toLowerCase();
  return PRESETS.find((p) => p.name.toLowerCase() === key);
}
