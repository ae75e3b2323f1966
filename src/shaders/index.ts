// Every GLSL file, imported as text. The noise library is registered as three.js shader chunks,
// so the planet and the cloud both pull it in with `#include <noise_fbm>`.
import { ShaderChunk } from 'three';
import hash from './noise/hash.glsl?raw';
import perlin from './noise/perlin.glsl?raw';
import permTextures from './noise/perm-textures.glsl?raw';
import baked from './noise/baked.glsl?raw';
import value from './noise/value.glsl?raw';
import simplex from './noise/simplex.glsl?raw';
import worley from './noise/worley.glsl?raw';
import gabor from './noise/gabor.glsl?raw';
import fbm from './noise/fbm.glsl?raw';
import controls from './noise/controls.glsl?raw';
import planetVert from './planet/planet.vert?raw';
import planetFrag from './planet/planet.frag?raw';
import planetHeight from './planet/height.glsl?raw';
import planetPalette from './planet/palette.glsl?raw';
import planetAlbedo from './planet/albedo.glsl?raw';
import planetLevels from './planet/levels.glsl?raw';
import explorerFrag from './explorer/explorer.frag?raw';
import bakeVert from './planet/bake.vert?raw';
import bakeFrag from './planet/bake.frag?raw';
import cloudDensity from './cloud/density.glsl?raw';
import cloudErosion from './cloud/erosion.glsl?raw';
import cloudClimate from './cloud/climate.glsl?raw';
import cloudMarch from './cloud/cloud.frag?raw';
import cloudResolve from './cloud/resolve.frag?raw';
import cloudCorrect from './cloud/correct.frag?raw';
import cloudCycle from './cloud/cycle.glsl?raw';
import cloudHistory from './cloud/history.glsl?raw';
import cloudShadow from './cloud/shadow.frag?raw';
import cloudBake from './cloud/bake.frag?raw';
import screenVert from './post/screen.vert?raw';
import compositeFrag from './post/composite.frag?raw';
import sampleFrag from './sample/sample.frag?raw';

Object.assign(ShaderChunk as Record<string, string>, {
  noise_hash: hash,
  noise_perlin: perlin,
  noise_perm: permTextures,
  noise_baked: baked,
  noise_value: value,
  noise_simplex: simplex,
  noise_worley: worley,
  noise_gabor: gabor,
  noise_fbm: fbm,
  noise_controls: controls,
  planet_height: planetHeight,
  planet_levels: planetLevels,
  planet_palette: planetPalette,
  planet_albedo: planetAlbedo,
  cloud_density: cloudDensity,
  cloud_erosion: cloudErosion,
  cloud_climate: cloudClimate,
  cloud_cycle: cloudCycle,
  cloud_history: cloudHistory,
});

export const shaders = {
  planet: { vertex: planetVert, fragment: planetFrag },
  bake: { vertex: bakeVert, fragment: bakeFrag },
  cloud: { march: cloudMarch, resolve: cloudResolve, correct: cloudCorrect, shadow: cloudShadow, bake: cloudBake },
  screen: { vertex: screenVert },
  composite: { vertex: screenVert, fragment: compositeFrag },
  sample: { vertex: screenVert, fragment: sampleFrag },
  explorer: { vertex: screenVert, fragment: explorerFrag },
} as const;
