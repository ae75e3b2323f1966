// Perlin's table p[] in two textures (src/gpu/perm-texture.ts), so the 14 dependent lookups of a
// cell take 5 texelFetches:
//   uPermCell, 256x256 RGBA8: texel (X, Y) = p[A], p[A+1], p[B], p[B+1], A = p[X] + Y, B = p[X+1] + Y
//   uPermPair, 512x1 RG8:     texel i = p[i], p[i+1]
// The same hashes as perm-array.glsl, which exports use.
#ifndef NOISE_PERM
#define NOISE_PERM

uniform highp sampler2D uPermCell;
uniform highp sampler2D uPermPair;

// p[i & 255], for the user's own code (src/custom): texel (i, 0) is p[i] in either layout below.
int perlinPermutation(int i) { return int(texelFetch(uPermPair, ivec2(i & 255, 0), 0).r * 255.0 + 0.5); }

ivec2 nl_permPair(int i) { return ivec2(texelFetch(uPermPair, ivec2(i, 0), 0).rg * 255.0 + 0.5); }

#ifdef NOISE_PERIOD
// The same hashes with each corner's lattice point wrapped (mod NOISE_PERIOD) first, from tables
// laid out for that period (src/gpu/perm-texture.ts): uPermPair is 256xP, texel (i, Z) = p[i + Z],
// p[i + (Z + 1) mod P].
void nl_cornerHashes(ivec3 c, out ivec4 lo, out ivec4 hi) {
  ivec3 w = nl_wrapCell(c);
  ivec4 k = ivec4(texelFetch(uPermCell, w.xy, 0) * 255.0 + 0.5);
  ivec2 aa = ivec2(texelFetch(uPermPair, ivec2(k.x, w.z), 0).rg * 255.0 + 0.5);
  ivec2 ab = ivec2(texelFetch(uPermPair, ivec2(k.y, w.z), 0).rg * 255.0 + 0.5);
  ivec2 ba = ivec2(texelFetch(uPermPair, ivec2(k.z, w.z), 0).rg * 255.0 + 0.5);
  ivec2 bb = ivec2(texelFetch(uPermPair, ivec2(k.w, w.z), 0).rg * 255.0 + 0.5);
  lo = ivec4(aa.x, ba.x, ab.x, bb.x);
  hi = ivec4(aa.y, ba.y, ab.y, bb.y);
}
#define LATTICE_CELL(cell) ivec3(cell)
#else
// Corner hashes: lo = 000, 100, 010, 110 and hi = 001, 101, 011, 111.
void nl_cornerHashes(ivec3 c, out ivec4 lo, out ivec4 hi) {
  // AA, AB, BA, BB
  ivec4 k = ivec4(texelFetch(uPermCell, c.xy, 0) * 255.0 + 0.5) + c.z;
  ivec2 aa = nl_permPair(k.x), ba = nl_permPair(k.z), ab = nl_permPair(k.y), bb = nl_permPair(k.w);
  lo = ivec4(aa.x, ba.x, ab.x, bb.x);
  hi = ivec4(aa.y, ba.y, ab.y, bb.y);
}
#define LATTICE_CELL(cell) (ivec3(cell) & 255)
#endif

#endif
