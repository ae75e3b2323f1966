// Every GLSL file, imported as text. The noise library is registered as three.js shader chunks,
// so the planet and the cloud both pull it in with `#include <noise_fbm>`.
import { ShaderChunk } from 'three';
import hash from './noise/hash.glsl?raw';
import perlin from './noise/perlin.glsl?raw';
import value from './noise/value.glsl?raw';
import fbm from './noise/fbm.glsl?raw';
import planetVert from './planet/planet.vert?raw';
import planetFrag from './planet/planet.frag?raw';
import planetHeight from './planet/height.glsl?raw';
import bakeVert from './planet/bake.vert?raw';
import bakeFrag from './planet/bake.frag?raw';
import cloudVert from './cloud/cloud.vert?raw';
import cloudFrag from './cloud/cloud.frag?raw';
import screenVert from './post/screen.vert?raw';
import compositeFrag from './post/composite.frag?raw';
import sampleFrag from './sample/sample.frag?raw';

Object.assign(ShaderChunk as Record<string, string>, {
  noise_hash: hash,
  noise_perlin: perlin,
  noise_value: value,
  noise_fbm: fbm,
  planet_height: planetHeight,
});

export const shaders = {
  planet: { vertex: planetVert, fragment: planetFrag },
  bake: { vertex: bakeVert, fragment: bakeFrag },
  cloud: { vertex: cloudVert, fragment: cloudFrag },
  composite: { vertex: screenVert, fragment: compositeFrag },
  sample: { vertex: screenVert, fragment: sampleFrag },
} as const;
