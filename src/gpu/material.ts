// Materials whose uniforms keep the type they were made with, and an object's noise as its
// materials read it: the planet, the cloud and the noise view each build theirs with these.
import * as THREE from 'three';
import type { Source } from '../model/object-noise';
import { all, type ParamStore, type Unsubscribe } from '../model/store';
import { gaborUniforms } from './gabor-uniforms';
import { followPeriod, type PermTextures } from './perm-texture';
import { followCode } from './user-code';

/** A ShaderMaterial whose `uniforms` are typed as declared: a misspelt name does not compile. */
export type TypedShaderMaterial<U extends object> = THREE.ShaderMaterial & { uniforms: U };

/** `new THREE.ShaderMaterial(parameters)`, its uniforms' types kept. */
export function shaderMaterial<U extends object>(
  parameters: Omit<THREE.ShaderMaterialParameters, 'uniforms'> & { uniforms: U },
): TypedShaderMaterial<U> {
  return new THREE.ShaderMaterial(parameters as THREE.ShaderMaterialParameters) as TypedShaderMaterial<U>;
}

/**
 * The object's noise uniforms: its controls' (the schema's), Gabor's derived ones and Perlin's
 * tables, kept in step with the store (a reseed rebuilds the tables).
 */
export function noiseUniforms<S extends Source>(store: ParamStore, source: S, perm: PermTextures) {
  const gabor = gaborUniforms(store, source);
  const uniforms = { ...store.uniforms(source), ...perm.uniforms, ...gabor.uniforms };
  const stop = all([
    store.bindUniforms(source, uniforms),
    gabor.stop,
    store.on(`${source}.seed`, (seed) => perm.reseed(seed as number)),
  ]);
  return { uniforms, stop };
}

/**
 * Keep a material that computes the object's noise on its code paths (defines) and the user's
 * code; with `perm`, on its lattice's period too (the cloud chooses its period with its bake).
 */
export function followNoise(
  store: ParamStore,
  source: Source,
  material: THREE.ShaderMaterial,
  perm?: PermTextures,
): Unsubscribe {
  return all([
    store.bindDefines(source, material),
    ...(perm ? [followPeriod(store, source, perm, material)] : []),
    followCode(store, source, material),
  ]);
}
