// Cloud proxy: a box around the volume. Its back faces start one ray per pixel, so the cloud
// still draws with the camera inside the box.
out vec3 vWorld;

void main() {
  vec4 world = modelMatrix * vec4(position, 1.0);
  vWorld = world.xyz;
  gl_Position = projectionMatrix * viewMatrix * world;
}
