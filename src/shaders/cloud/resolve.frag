// Temporal reuse: the cloud at full cloud-target resolution from this frame's partial march and
// the last frame's result. A pixel marched this frame takes its new value. Any other pixel finds
// where its cloud was last frame (its ray, to the depth the nearest new sample saw, through last
// frame's camera, and for the layer back through the planet's turn) and takes the history there, clamped to the range of this frame's nearby new
// samples around it, so what moved or billowed cannot linger as a ghost. When nothing changed since last
// frame the history is exact and used as it is: a still scene converges to the full march.
precision highp float;

uniform sampler2D uCurrent;       // the march: one texel per block, premultiplied
uniform sampler2D uCurrentDepth;  // its light-weighted distance from the camera
uniform sampler2D uHistory;       // last frame's result, premultiplied
uniform int uStride;
uniform ivec2 uOffset;
uniform ivec2 uBlocks;            // how many march texels are in use
uniform vec2 uResolution;
uniform mat4 uInverseViewProjection;
uniform mat4 uPreviousViewProjection;
uniform mat3 uHistoryRotation;    // the layer: where the planet's turn since last frame took a point from
uniform bool uHistoryValid;
uniform bool uStill;              // same camera, time and settings as last frame
uniform float uClipExpand;        // how far past the new samples' range the history may stay

out vec4 fragColor;

// The history at uv, through a Catmull-Rom spline over its 4×4 nearest texels: a pixel is
// resampled every frame until it is marched again (up to STRIDE² − 1 times), and bilinear
// resampling would blur fine detail a little more each time. The spline's lobes can overshoot:
// the result is clamped after.
vec4 historyAt(vec2 uv) {
  vec2 size = vec2(textureSize(uHistory, 0));
  vec2 x = uv * size - 0.5;
  vec2 i = floor(x), f = x - i;
  // Catmull-Rom weights for the texels at -1, 0, 1, 2 from i.
  vec2 w0 = f * (-0.5 + f * (1.0 - 0.5 * f));
  vec2 w1 = 1.0 + f * f * (-2.5 + 1.5 * f);
  vec2 w2 = f * (0.5 + f * (2.0 - 1.5 * f));
  vec2 w3 = f * f * (-0.5 + 0.5 * f);
  vec2 wx[4] = vec2[4](w0, w1, w2, w3);
  ivec2 last = ivec2(size) - 1;
  vec4 sum = vec4(0.0);
  for (int y = 0; y < 4; y++) {
    for (int k = 0; k < 4; k++) {
      ivec2 at = clamp(ivec2(i) + ivec2(k - 1, y - 1), ivec2(0), last);
      sum += wx[k].x * wx[y].y * texelFetch(uHistory, at, 0);
    }
  }
  return max(sum, vec4(0.0));
}

vec4 current(ivec2 block) {
  return texelFetch(uCurrent, clamp(block, ivec2(0), uBlocks - 1), 0);
}

// The range of the four new samples around the pixel, widened by uClipExpand of itself: at high
// frame rates the history is fresh, and detail finer than the samples' spacing lies outside it.
void clipBox(ivec2 block, out vec4 lo, out vec4 hi) {
  vec4 c00 = current(block), c10 = current(block + ivec2(1, 0)), c01 = current(block + ivec2(0, 1)), c11 = current(block + 1);
  lo = min(min(c00, c10), min(c01, c11));
  hi = max(max(c00, c10), max(c01, c11));
  vec4 margin = uClipExpand * (hi - lo);
  lo -= margin;
  hi += margin;
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec2 rel = pixel - uOffset;
  // floor division, also left of and below the offset
  ivec2 block = ivec2(floor(vec2(rel) / float(uStride)));
  if (rel == block * uStride) {
    fragColor = current(block);
    return;
  }
  // The nearest block's sample, and the range of the four blocks around this pixel.
  ivec2 near = ivec2(floor(vec2(rel) / float(uStride) + 0.5));
  vec4 lo, hi;
  clipBox(block, lo, hi);
  // Where no history holds this pixel: the new samples, bilinear between blocks.
  vec2 blockUv = (vec2(rel) / float(uStride) + 0.5) / vec2(textureSize(uCurrent, 0));
  vec4 fallback = texture(uCurrent, blockUv);
  if (!uHistoryValid) {
    fragColor = fallback;
    return;
  }
  // Nothing changed: the history's own texel, fetched, not filtered, so it stays exact.
  if (uStill) {
    fragColor = texelFetch(uHistory, pixel, 0);
    return;
  }
  vec2 uv = gl_FragCoord.xy / uResolution;
  vec2 previous = uv;
  {
    vec4 far = uInverseViewProjection * vec4(uv * 2.0 - 1.0, 1.0, 1.0);
    vec3 rd = normalize(far.xyz / far.w - cameraPosition);
    float depth = texelFetch(uCurrentDepth, clamp(near, ivec2(0), uBlocks - 1), 0).x;
    vec3 world = cameraPosition + rd * depth;
#ifndef HISTORY_UNTURNED
    // Test instrumentation (tests/e2e/layer.spec.ts) leaves the layer's turn out, to show what it does.
    world = uHistoryRotation * world;
#endif
    vec4 clip = uPreviousViewProjection * vec4(world, 1.0);
    previous = clip.xy / clip.w * 0.5 + 0.5;
  }
  if (any(lessThan(previous, vec2(0.0))) || any(greaterThan(previous, vec2(1.0)))) {
    fragColor = fallback;
    return;
  }
  vec4 history = historyAt(previous);
#ifdef HISTORY_UNCLAMPED
  // Test instrumentation (tests/e2e/cloud.spec.ts): the history as it is, to show what the clamp prevents.
  fragColor = history;
#else
  fragColor = clamp(history, lo, hi);
#endif
}
