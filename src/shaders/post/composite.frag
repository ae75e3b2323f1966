// Compose the frame: space (stars and the sun) where the opaque pass drew nothing, the planet where
// it did, and over both the cloud, whose pass may run at a lower resolution (bilinear upsampling here).
precision highp float;

uniform sampler2D uSceneColor;
uniform sampler2D uSceneDepth;
uniform sampler2D uCloud;   // premultiplied
uniform vec3 uSunDirection;
uniform mat4 uInverseViewProjection;

in vec2 vUv;
out vec4 fragColor;

// The direction this pixel looks in, in world space.
vec3 viewRay() {
  vec4 far = uInverseViewProjection * vec4(vUv * 2.0 - 1.0, 1.0, 1.0);
  return normalize(far.xyz / far.w - cameraPosition);
}

vec3 space() {
  vec3 sky = mix(vec3(0.012, 0.016, 0.04), vec3(0.04, 0.05, 0.10), vUv.y);
  // Sparse stars from the lecture's sine hash, fixed to the pixel grid.
  vec2 cell = floor(gl_FragCoord.xy / 2.0);
  float star = fract(sin(dot(cell, vec2(12.9898, 78.233))) * 43758.5453);
  // The sun where the light comes from: a disc about 1.5° across, and a glow that fades by 20°.
  float c = max(dot(viewRay(), normalize(uSunDirection)), 0.0);
  vec3 sun = vec3(1.0, 0.95, 0.85) * (smoothstep(0.99985, 0.99993, c) + 0.5 * pow(c, 2000.0) + 0.08 * pow(c, 60.0));
  return sky + vec3(smoothstep(0.996, 1.0, star)) * 0.8 + sun;
}

void main() {
  vec3 base = texture(uSceneDepth, vUv).r < 1.0 ? texture(uSceneColor, vUv).rgb : space();
  vec4 cloud = texture(uCloud, vUv);
  fragColor = vec4(base * (1.0 - cloud.a) + cloud.rgb, 1.0);
}
