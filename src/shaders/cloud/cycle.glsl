// Temporal reuse's cycle: each STRIDE×STRIDE block of the cloud target marches one of its pixels
// a frame, in a Bayer order, so every pixel is marched once in STRIDE² frames. Each block starts
// its cycle at a phase of its own (a hash of the block), so neither the pixels marched this frame
// nor their ages repeat with the block grid: a grid of fresh dots, or of equally stale ones, would
// show as one. Included by the march (cloud.frag), the correction and the resolve.
#ifndef CLOUD_CYCLE
#define CLOUD_CYCLE

uniform int uStride;  // 1: every pixel a frame; 2 or 4: one pixel of each block
uniform int uCycle;   // this frame's step in the cycle

// Each rank's place in the 2×2 and the 4×4 Bayer matrices.
const ivec2 BAYER2_AT[4] = ivec2[4](ivec2(0, 0), ivec2(1, 1), ivec2(1, 0), ivec2(0, 1));
const ivec2 BAYER4_AT[16] = ivec2[16](
  ivec2(0, 0), ivec2(2, 2), ivec2(2, 0), ivec2(0, 2), ivec2(1, 1), ivec2(3, 3), ivec2(3, 1), ivec2(1, 3),
  ivec2(1, 0), ivec2(3, 2), ivec2(3, 0), ivec2(1, 2), ivec2(0, 1), ivec2(2, 3), ivec2(2, 1), ivec2(0, 3));

uint blockPhase(ivec2 block) {
  uint h = uint(block.x) * 0x8da6b343u ^ uint(block.y) * 0xd8163841u;
  h ^= h >> 15;
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  return h >> 8;
}

// Where in its block `block` marches this frame (0 to STRIDE − 1 on each axis).
ivec2 marchedIn(ivec2 block) {
  if (uStride == 1) return ivec2(0);
  uint n = uint(uStride * uStride);
  uint rank = (uint(uCycle) + blockPhase(block)) % n;
  return uStride == 2 ? BAYER2_AT[rank] : BAYER4_AT[rank];
}

// The centre of the pixel `block` marches this frame, in pixels; a block past the target's edge
// marches its last row or column.
vec2 marchedPixel(ivec2 block, vec2 resolution) {
  return min(vec2(block * uStride + marchedIn(block)), resolution - 1.0) + 0.5;
}

#endif
