#version 450 core
// One triangle that covers the viewport; draw with 3 vertices and no attributes.
// Out: uv in [0, 1] across the viewport.
out vec2 uv;

void main() {
  vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
  uv = corner;
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
