// Where the cloud is: a cumulus in its box beside the planet, or a deck of weather in a shell
// about the planet's centre. The camera frames it; the march and the shadow map are set up for it.
import * as THREE from 'three';
import { layerShell } from '../model/cloud-shape';
import type { Params } from '../model/params';

/** The parameters the cloud's volume follows: its shape and radii, and whether the planet shades it. */
export const VOLUME_INPUTS: readonly string[] = ['cloud.shape', 'cloud.layerBase', 'cloud.layerTop', 'planet.enabled'];

/** The cloud's box, in the planet's frame. */
export interface CloudBox {
  center: THREE.Vector3;
  halfSize: THREE.Vector3;
}

/** Where the cloud is: its box beside the planet, or the layer's shell about the planet's centre. */
export type CloudVolume = ({ shape: 'box' } & CloudBox) | { shape: 'layer'; base: number; top: number };

const PLANET_CENTRE = new THREE.Vector3(0, 0, 0);

/** The volume as the controls set it: the box, or the deck's radii as the march uses them. */
export function cloudVolume(params: Params, box: CloudBox): CloudVolume {
  if (params.cloud.shape !== 'layer') return { shape: 'box', ...box };
  return { shape: 'layer', ...layerShell(params) };
}

/** The sphere that holds the volume, which the shadow map covers: its centre and radius. */
export function boundingSphere(volume: CloudVolume): { center: THREE.Vector3; radius: number } {
  return volume.shape === 'layer'
    ? { center: PLANET_CENTRE, radius: volume.top }
    : { center: volume.center, radius: volume.halfSize.length() };
}
