// Perlin's table as a const array, PERM[512] (declared by the export, src/exports/glsl.ts, before
// this), looked up as Perlin does: corner (x, y, z) hashes to p[p[p[x] + y] + z]. The same
// hashes as perm-textures.glsl, which the app uses.
#ifndef NOISE_PERM
#define NOISE_PERM

int perlinPermutation(int i) { return PERM[i & 255]; }

int nl_permHash(int x, int y, int z) { return PERM[PERM[PERM[x] + y] + z]; }

// Corner hashes: lo = 000, 100, 010, 110 and hi = 001, 101, 011, 111.
void nl_cornerHashes(ivec3 c, out ivec4 lo, out ivec4 hi) {
#ifdef NOISE_PERIOD
  ivec3 a = nl_wrapCell(c), b = nl_wrapCell(c + 1);
#else
  // c is within 0-255 and p[256 + i] = p[i], so c + 1 needs no wrap.
  ivec3 a = c, b = c + 1;
#endif
  lo = ivec4(nl_permHash(a.x, a.y, a.z), nl_permHash(b.x, a.y, a.z), nl_permHash(a.x, b.y, a.z), nl_permHash(b.x, b.y, a.z));
  hi = ivec4(nl_permHash(a.x, a.y, b.z), nl_permHash(b.x, a.y, b.z), nl_permHash(a.x, b.y, b.z), nl_permHash(b.x, b.y, b.z));
}

#ifdef NOISE_PERIOD
#define LATTICE_CELL(cell) ivec3(cell)
#else
#define LATTICE_CELL(cell) (ivec3(cell) & 255)
#endif

#endif
