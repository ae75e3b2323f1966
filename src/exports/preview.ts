// Draw a planet read back from its .glb in place of the live one: the check that the export
// matches the view. The file is read by glTF-Transform, as the export writes it, and lit by
// planet.frag with the planet's own uniforms: only where the surface and its colours come from differs.
import * as THREE from 'three';
import type { NoiseLab } from '../app/app';
import { shaderMaterial } from '../gpu/material';
import { shaders } from '../shaders';
import importedAlbedo from '../shaders/planet/imported-albedo.glsl?raw';
import importedVertex from '../shaders/planet/imported.vert?raw';

const PREVIEW = 'planet-preview';
const ALBEDO = '#include <planet_albedo>';
/** glTF's sampler wraps (WebGL's codes) as three's. */
const WRAPS: Record<number, THREE.Wrapping> = {
  10497: THREE.RepeatWrapping,
  33071: THREE.ClampToEdgeWrapping,
  33648: THREE.MirroredRepeatWrapping,
};

/** Show the .glb's planet instead of the live one; null shows the live one again. */
export async function previewPlanet(app: NoiseLab, glb: Blob | ArrayBuffer | null): Promise<void> {
  const planet = app.planet.mesh;
  const old = planet.getObjectByName(PREVIEW) as THREE.Mesh<THREE.BufferGeometry, THREE.ShaderMaterial> | undefined;
  if (old) {
    planet.remove(old);
    old.geometry.dispose();
    old.material.uniforms.uBaseColor?.value?.dispose();
    old.material.dispose();
  }
  planet.material.visible = true;
  if (glb === null) return;
  const { WebIO } = await import('@gltf-transform/core');
  const bytes = new Uint8Array(glb instanceof Blob ? await glb.arrayBuffer() : glb);
  const primitive = (await new WebIO().readBinary(bytes)).getRoot().listMeshes()[0]?.listPrimitives()[0];
  const texture = primitive?.getMaterial()?.getBaseColorTexture();
  const geometry = new THREE.BufferGeometry();
  for (const [name, attribute] of [
    ['POSITION', 'position'],
    ['NORMAL', 'normal'],
    texture ? ['TEXCOORD_0', 'uv'] : ['COLOR_0', 'color'],
    ['_SEA', '_sea'],
  ] as const) {
    const a = primitive?.getAttribute(name);
    if (!a)
      throw new Error(
        `previewPlanet: the file holds no mesh with a ${name} attribute: is it Noise Lab's planet export?`,
      );
    geometry.setAttribute(attribute, new THREE.BufferAttribute(a.getArray()!, a.getElementSize()));
  }
  const index = primitive!.getIndices();
  if (index) geometry.setIndex(new THREE.BufferAttribute(index.getArray()!, 1));
  let map: THREE.Texture | null = null;
  if (texture) {
    const image = await createImageBitmap(new Blob([texture.getImage()!], { type: texture.getMimeType() }), {
      colorSpaceConversion: 'none',
      premultiplyAlpha: 'none',
    });
    // glTF's texture rows run from the top (no flip), sRGB-encoded, wrapped as its sampler says;
    // read at its own texels, without mip-maps, as the view colours each pixel at its own point.
    map = new THREE.Texture(image);
    map.flipY = false;
    map.colorSpace = THREE.SRGBColorSpace;
    const info = primitive!.getMaterial()!.getBaseColorTextureInfo()!;
    map.wrapS = WRAPS[info.getWrapS()] ?? THREE.RepeatWrapping;
    map.wrapT = WRAPS[info.getWrapT()] ?? THREE.RepeatWrapping;
    map.minFilter = THREE.LinearFilter;
    map.generateMipmaps = false;
    map.needsUpdate = true;
  }
  const material = shaderMaterial({
    name: PREVIEW,
    glslVersion: THREE.GLSL3,
    vertexShader: importedVertex,
    // planet.frag, with the file's albedo in place of the palette's.
    fragmentShader: shaders.planet.fragment.replace(ALBEDO, importedAlbedo),
    // The planet's own: the sun, the cloud's shadow and the palette's (declared, unused here).
    uniforms: { ...planet.material.uniforms, uBaseColor: { value: map } },
    defines: map ? { IMPORTED_TEXTURE: '' } : {},
    vertexColors: !map,
  });
  const shown = new THREE.Mesh(geometry, material);
  shown.name = PREVIEW;
  planet.add(shown);
  // The planet's own surface stops drawing; its children, the preview, still draw.
  planet.material.visible = false;
}
