// Temporal reuse, at one texel a block: how far each new sample has moved from what the history
// holds at the same point of the cloud (the new sample less the history reprojected to it). The
// resolve adds this change, spread smoothly from the samples around, to every pixel's history:
// the history keeps its fine detail, and its coarse change since it was marched comes from this
// frame's samples instead of a clamp.
precision highp float;

#include <cloud_cycle>
#include <cloud_history>

uniform sampler2D uCurrent;       // the march: one texel per block, premultiplied
uniform sampler2D uCurrentDepth;  // its light-weighted distance from the camera
uniform bool uHistoryValid;

layout(location = 0) out vec4 fragColor;   // the sample less its history
layout(location = 1) out vec4 fragSquare;  // the sample squared

void main() {
  ivec2 block = ivec2(gl_FragCoord.xy);
  vec2 pixel = marchedPixel(block, uResolution);
  vec2 previous = reproject(pixel, texelFetch(uCurrentDepth, block, 0).x);
  vec4 c = texelFetch(uCurrent, block, 0);
  fragColor = uHistoryValid && onScreen(previous) ? c - historyAt(previous) : vec4(0.0);
  fragSquare = c * c;
}
