#version 450 core
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 0) uniform mat4 clipFromWorld;
out vec3 wsPosition;
out vec3 wsNormal;
void main() {
  wsPosition = inPosition;
  wsNormal = inNormal;
  gl_Position = clipFromWorld * vec4(inPosition, 1.0);
}
