// Evaluate one noise function (basis, interpolation and fractal come as defines) at points read from a float texture, one point per pixel, and
// write the float's exact bits as RGBA8: the readback is bit-for-bit what the GPU computed.
precision highp float;

#include <noise_controls>
#include <noise_gabor>
#include <cloud_climate>

uniform highp sampler2D uPoints;
// SAMPLE_FUNCTION: 0 perlin, 1 value 3D, 2 value 2D, 3 fbm, 4 sine hash, 5 integer hash, 6 simplex,
// 7 worley (the raw distance, not the fractals' 2r - 1), 8 gabor, 9 the layer's climate bands
// (climate.glsl's lookup, by p's latitude)

out vec4 fragColor;

#ifdef MEDIUMP_HASH
// A mobile GPU's mediump is binary16; SwiftShader computes mediump at 32 bits, so round each
// step to binary16 to see what such a GPU computes.
mediump float half16(mediump float x) { return unpackHalf2x16(packHalf2x16(vec2(x, 0.0))).x; }
mediump float sineHashMediump(mediump vec2 p) {
  mediump float d = half16(half16(half16(p.x) * half16(12.9898)) + half16(half16(p.y) * half16(78.233)));
  mediump float s = half16(half16(sin(d)) * half16(43758.5453));
  return half16(fract(s));
}
#endif

// The function is a define, not a uniform switch: SwiftShader would run every branch.
float evaluate(vec3 p) {
#if SAMPLE_FUNCTION == 0
  return improvedNoise3(p);
#elif SAMPLE_FUNCTION == 1
  return valueNoise3(p, uSeed);
#elif SAMPLE_FUNCTION == 2
  return valueNoise2(p.xy, uSeed);
#elif SAMPLE_FUNCTION == 3
  return fbm(p, controlledFbm(uOctaves));
#elif SAMPLE_FUNCTION == 4 && defined(MEDIUMP_HASH)
  return sineHashMediump(p.xy);
#elif SAMPLE_FUNCTION == 4
  return sineHash(p.xy);
#elif SAMPLE_FUNCTION == 6
  return simplexNoise3(p);
#elif SAMPLE_FUNCTION == 7
  return worleyDistance3(p, uSeed);
#elif SAMPLE_FUNCTION == 8
  return gaborNoise3(p, uSeed);
#elif SAMPLE_FUNCTION == 9
  return climateBands(p);
#else
  return integerHash(int(p.x));
#endif
}

// Evaluations a point (the bench's and the report's timing): a uniform, so that timing at two
// counts runs one program.
uniform int uRepeat;

void main() {
  vec3 p = texelFetch(uPoints, ivec2(gl_FragCoord.xy), 0).xyz;
  float v = evaluate(p);
  // The bench's cost per sample (GpuSampler.time): more evaluations nearby, folded in too
  // faintly to change v, so the compiler cannot drop them.
  for (int k = 1; k < uRepeat; k++) v += 1e-30 * evaluate(p + float(k) * vec3(0.37, 0.53, 0.71));
  uint bits = floatBitsToUint(v);
  fragColor = vec4(uvec4(bits, bits >> 8u, bits >> 16u, bits >> 24u) & 255u) / 255.0;
}
