// The last frame's result, and where a point of this frame's cloud was in it: shared by the
// correction (correct.frag) and the resolve (resolve.frag).
#ifndef CLOUD_HISTORY
#define CLOUD_HISTORY

uniform sampler2D uHistory;       // last frame's result, premultiplied
uniform vec2 uResolution;         // the cloud target's, in pixels
uniform mat4 uInverseViewProjection;
uniform mat4 uPreviousViewProjection;
uniform mat3 uHistoryRotation;    // the layer: where the planet's turn since last frame took a point from

// Where the cloud seen at `pixel` (a position in pixels), `depth` along its ray, was in the last
// frame's picture (0–1; outside it, it was off screen).
vec2 reproject(vec2 pixel, float depth) {
  vec2 uv = pixel / uResolution;
  vec4 far = uInverseViewProjection * vec4(uv * 2.0 - 1.0, 1.0, 1.0);
  vec3 rd = normalize(far.xyz / far.w - cameraPosition);
  vec3 world = cameraPosition + rd * depth;
#ifndef HISTORY_UNTURNED
  // Test instrumentation (tests/e2e/layer.spec.ts) leaves the layer's turn out, to show what it does.
  world = uHistoryRotation * world;
#endif
  vec4 clip = uPreviousViewProjection * vec4(world, 1.0);
  return clip.xy / clip.w * 0.5 + 0.5;
}

bool onScreen(vec2 uv) {
  return all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)));
}

// The history at uv, through a Catmull-Rom spline over its 4×4 nearest texels: a pixel is
// resampled every frame until it is marched again (up to 15 times), and bilinear resampling would
// blur fine detail a little more each time. The spline's two middle texels on each axis have
// weights of one sign, so one bilinear fetch takes both; the four corner texels, whose weights are
// under 0.006 together, are left out and the rest renormalised: 5 fetches, not 16. The spline's
// lobes can overshoot: the result is clamped after.
vec4 historyAt(vec2 uv) {
  vec2 size = vec2(textureSize(uHistory, 0));
  vec2 x = uv * size - 0.5;
  vec2 i = floor(x), f = x - i;
  // Catmull-Rom weights for the texels at -1, 0, 1, 2 from i.
  vec2 w0 = f * (-0.5 + f * (1.0 - 0.5 * f));
  vec2 w1 = 1.0 + f * f * (-2.5 + 1.5 * f);
  vec2 w2 = f * (0.5 + f * (2.0 - 1.5 * f));
  vec2 w3 = f * f * (-0.5 + 0.5 * f);
  vec2 w12 = w1 + w2;
  vec2 at0 = (i - 0.5) / size, at3 = (i + 2.5) / size, at12 = (i + 0.5 + w2 / w12) / size;
  vec4 sum = texture(uHistory, at12) * (w12.x * w12.y)
    + texture(uHistory, vec2(at0.x, at12.y)) * (w0.x * w12.y)
    + texture(uHistory, vec2(at3.x, at12.y)) * (w3.x * w12.y)
    + texture(uHistory, vec2(at12.x, at0.y)) * (w12.x * w0.y)
    + texture(uHistory, vec2(at12.x, at3.y)) * (w12.x * w3.y);
  float total = w12.x * w12.y + w0.x * w12.y + w3.x * w12.y + w12.x * w0.y + w12.x * w3.y;
  return max(sum / total, vec4(0.0));
}

#endif
