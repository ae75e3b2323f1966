// Compose the frame: space where the opaque pass drew nothing, the planet where it did, and over
// both the cloud, whose pass may run at a lower resolution (bilinear upsampling here).
precision highp float;

uniform sampler2D uSceneColor;
uniform sampler2D uSceneDepth;
uniform sampler2D uCloud;   // premultiplied

in vec2 vUv;
out vec4 fragColor;

vec3 space() {
  vec3 sky = mix(vec3(0.012, 0.016, 0.04), vec3(0.04, 0.05, 0.10), vUv.y);
  // Sparse stars from the lecture's sine hash, fixed to the pixel grid.
  vec2 cell = floor(gl_FragCoord.xy / 2.0);
  float star = fract(sin(dot(cell, vec2(12.9898, 78.233))) * 43758.5453);
  return sky + vec3(smoothstep(0.996, 1.0, star)) * 0.8;
}

void main() {
  vec3 base = texture(uSceneDepth, vUv).r < 1.0 ? texture(uSceneColor, vUv).rgb : space();
  vec4 cloud = texture(uCloud, vUv);
  fragColor = vec4(base * (1.0 - cloud.a) + cloud.rgb, 1.0);
}
