// The sun's direction as the shaders read it, following the Light folder.
import * as THREE from 'three';
import { sunDirection } from '../model/light';
import { all, type ParamStore, type Unsubscribe } from '../model/store';

/** The uniform the planet, the cloud and the sky share, and what keeps it on the controls. */
export function sunUniform(store: ParamStore): { sun: { value: THREE.Vector3 }; stop: Unsubscribe } {
  const sun = { value: new THREE.Vector3() };
  const aim = (): void =>
    void sun.value.fromArray(
      sunDirection(store.params.light.azimuth as number, store.params.light.elevation as number),
    );
  aim();
  return { sun, stop: all([store.on('light.azimuth', aim), store.on('light.elevation', aim)]) };
}
