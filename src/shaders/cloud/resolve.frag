// Temporal reuse: the cloud at full cloud-target resolution from this frame's partial march and
// the last frame's result. A pixel marched this frame takes its new value. Any other pixel finds
// where its cloud was last frame (its ray, to the depth the new samples around it saw, through
// last frame's camera, and for the layer back through the planet's turn) and takes the history
// there, moved by the change the new samples around it saw (correct.frag) and clamped to their
// range, so what moved or billowed cannot linger as a ghost. The samples' mean, spread and change
// are read through a B-spline over the blocks, smooth across their edges, so nothing steps where
// one block meets the next. When nothing changed since last frame the history is exact and used
// as it is: a still scene converges to the full march.
precision highp float;

#include <cloud_cycle>
#include <cloud_history>

uniform sampler2D uCurrent;       // the march: one texel per block, premultiplied
uniform sampler2D uCurrentDepth;  // its light-weighted distance from the camera
uniform sampler2D uCorrection;    // correct.frag: each sample less its history
uniform sampler2D uSquare;        // correct.frag: each sample squared, for the samples' spread
uniform ivec2 uBlocks;            // how many march texels are in use
uniform bool uHistoryValid;
uniform bool uStill;              // same camera, time and settings as last frame
uniform float uClipExpand;        // how far past the new samples' range the history may stay
uniform float uCorrect;           // how much of the samples' change moves the history (0–1)

out vec4 fragColor;

// The clamp's range: the samples' mean ± this many of their standard deviations (1.5 and 3 moved
// High's motion figures by under 0.005; 1 gave 0.008 at 0.1 s a frame and lost 0.01 at 1/60 s).
const float CLIP_SIGMAS = 2.0;

// A cubic B-spline over the block texels, in four bilinear fetches (each fetch weighs two texels
// on each axis in the spline's ratio). Its kernel spans 4×4 blocks and is smooth across their
// edges, so nothing read through it steps where one block meets the next. Each sample stands at
// its block's centre: a block-sized shift of what is, at this width, a slow field.
struct Spline {
  vec2 at[4];
  float w[4];
};

Spline spline(vec2 texel) {
  vec2 x = texel - 0.5, i = floor(x), f = x - i;
  vec2 f2 = f * f, f3 = f2 * f;
  vec2 w0 = (1.0 - 3.0 * f + 3.0 * f2 - f3) / 6.0;
  vec2 w1 = (4.0 - 6.0 * f2 + 3.0 * f3) / 6.0;
  vec2 w2 = (1.0 + 3.0 * f + 3.0 * f2 - 3.0 * f3) / 6.0;
  vec2 w3 = f3 / 6.0;
  vec2 g0 = w0 + w1, g1 = w2 + w3;
  // Each pair's fetch position, between its two texels' centres; kept inside the blocks in use.
  vec2 lo = vec2(0.5), hi = vec2(uBlocks) - 0.5;
  vec2 p0 = clamp(i - 0.5 + w1 / g0, lo, hi), p1 = clamp(i + 1.5 + w3 / g1, lo, hi);
  Spline s;
  s.at[0] = vec2(p0.x, p0.y); s.w[0] = g0.x * g0.y;
  s.at[1] = vec2(p1.x, p0.y); s.w[1] = g1.x * g0.y;
  s.at[2] = vec2(p0.x, p1.y); s.w[2] = g0.x * g1.y;
  s.at[3] = vec2(p1.x, p1.y); s.w[3] = g1.x * g1.y;
  return s;
}

// One bilinear fetch at the same place: continuous, if not smooth, across the blocks.
vec4 linear(sampler2D t, vec2 texel) {
  return texture(t, clamp(texel, vec2(0.5), vec2(uBlocks) - 0.5) / vec2(textureSize(t, 0)));
}

vec4 read(sampler2D t, Spline s) {
  vec2 size = vec2(textureSize(t, 0));
  vec4 sum = vec4(0.0);
  for (int k = 0; k < 4; k++) sum += s.w[k] * texture(t, s.at[k] / size);
  return sum;
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec2 block = pixel / uStride;
  if (pixel == block * uStride + marchedIn(block)) {
    fragColor = texelFetch(uCurrent, block, 0);
    return;
  }
  // Nothing changed: the history's own texel, fetched, not filtered, so it stays exact.
  if (uHistoryValid && uStill) {
    fragColor = texelFetch(uHistory, pixel, 0);
    return;
  }
  // Block texels: the centre of block b is b + 0.5, where each sample is taken to stand.
  vec2 texel = gl_FragCoord.xy / float(uStride);
  Spline s = spline(texel);
  vec4 mean = read(uCurrent, s);
  // Where no history holds this pixel: the new samples around it.
  if (!uHistoryValid) {
    fragColor = mean;
    return;
  }
  // The depth bilinear between the samples (continuous, which is all the reprojection needs), of
  // those that hold cloud where any does: an empty sample's depth is only a stand-in.
  vec3 d = linear(uCurrentDepth, texel).xyz;
  vec2 previous = reproject(gl_FragCoord.xy, d.z > 1e-3 ? d.y / d.z : d.x);
  if (!onScreen(previous)) {
    fragColor = mean;
    return;
  }
  vec4 history = historyAt(previous);
#ifdef HISTORY_UNCLAMPED
  // Test instrumentation (tests/e2e/cloud.spec.ts): the history as it is, to show what the clamp prevents.
  fragColor = history;
#else
  if (uCorrect > 0.0) history += uCorrect * read(uCorrection, s);
#ifdef BLOCK_CLAMP
  // Test instrumentation (tests/e2e/cloud.spec.ts): a coarser clamp, to the range of the
  // four samples at the block's corners, the same over the whole block, so it steps at its edges.
  ivec2 top = min(block + 1, uBlocks - 1);
  vec4 c00 = texelFetch(uCurrent, block, 0), c11 = texelFetch(uCurrent, top, 0);
  vec4 c10 = texelFetch(uCurrent, ivec2(top.x, block.y), 0), c01 = texelFetch(uCurrent, ivec2(block.x, top.y), 0);
  vec4 lo = min(min(c00, c10), min(c01, c11)), hi = max(max(c00, c10), max(c01, c11));
  fragColor = clamp(history, lo - uClipExpand * (hi - lo), hi + uClipExpand * (hi - lo));
#else
  vec4 sigma = sqrt(max(read(uSquare, s) - mean * mean, vec4(0.0)));
  vec4 reach = CLIP_SIGMAS * (1.0 + uClipExpand) * sigma;
  fragColor = clamp(history, max(mean - reach, vec4(0.0)), mean + reach);
#endif
#endif
}
