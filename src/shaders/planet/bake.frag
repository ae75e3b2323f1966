precision highp float;

in vec4 vHeight;
out vec4 fragColor;

void main() {
  fragColor = vHeight;
}
