// A cloud target read back as bytes, whatever its texel type: how the tests see the march.
import * as THREE from 'three';

/** The target's first colour attachment as RGBA bytes (0–255, clamped), bottom row first. */
export function readBytes(
  renderer: THREE.WebGLRenderer,
  target: THREE.WebGLRenderTarget,
): { width: number; height: number; data: Uint8Array } {
  const { width, height } = target;
  const data = new Uint8Array(width * height * 4);
  if (target.texture.type === THREE.UnsignedByteType) {
    renderer.readRenderTargetPixels(target, 0, 0, width, height, data);
  } else {
    const half = new Uint16Array(width * height * 4);
    renderer.readRenderTargetPixels(target, 0, 0, width, height, half);
    for (let i = 0; i < half.length; i++)
      data[i] = Math.round(Math.min(1, Math.max(0, THREE.DataUtils.fromHalfFloat(half[i]!))) * 255);
  }
  return { width, height, data };
}
