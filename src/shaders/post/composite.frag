// Copy the opaque pass to the screen and paint space where nothing was drawn.
precision highp float;

uniform sampler2D uSceneColor;
uniform sampler2D uSceneDepth;

in vec2 vUv;
out vec4 fragColor;

void main() {
  if (texture(uSceneDepth, vUv).r < 1.0) {
    fragColor = vec4(texture(uSceneColor, vUv).rgb, 1.0);
    return;
  }
  vec3 sky = mix(vec3(0.012, 0.016, 0.04), vec3(0.04, 0.05, 0.10), vUv.y);
  // Sparse stars from the lecture's sine hash, fixed to the pixel grid.
  vec2 cell = floor(gl_FragCoord.xy / 2.0);
  float star = fract(sin(dot(cell, vec2(12.9898, 78.233))) * 43758.5453);
  sky += vec3(smoothstep(0.996, 1.0, star)) * 0.8;
  fragColor = vec4(sky, 1.0);
}
