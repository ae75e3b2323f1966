import * as THREE from 'three';
import { gaborShaderValues } from '../noise/gabor';
import { all, type ParamStore, type Unsubscribe } from '../model/store';

const INPUTS = ['gaborFrequency', 'orientation', 'bandwidth', 'impulses'] as const;

/**
 * The Gabor uniforms a slider does not feed in one hop, computed from the group's controls:
 * the Poisson threshold e^-λ, the normalising scale and ω (the orientation is in degrees).
 */
export function gaborUniforms(
  store: ParamStore,
  group: 'planet' | 'cloud',
): {
  uniforms: {
    uGaborThreshold: { value: number };
    uGaborScale: { value: number };
    uGaborDirection: { value: THREE.Vector3 };
  };
  stop: Unsubscribe;
} {
  const uniforms = {
    uGaborThreshold: { value: 0 },
    uGaborScale: { value: 1 },
    uGaborDirection: { value: new THREE.Vector3(1, 0, 0) },
  };
  const update = (): void => {
    const p = store.params[group];
    const v = gaborShaderValues({
      frequency: p.gaborFrequency as number,
      bandwidth: p.bandwidth as number,
      impulses: p.impulses as number,
      orientation: ((p.orientation as number) * Math.PI) / 180,
    });
    uniforms.uGaborThreshold.value = v.threshold;
    uniforms.uGaborScale.value = v.scale;
    uniforms.uGaborDirection.value.fromArray(v.direction);
  };
  update();
  return { uniforms, stop: all(INPUTS.map((k) => store.on(`${group}.${k}`, update))) };
}
