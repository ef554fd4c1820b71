#version 450 core
// The camera's depth pre-pass, which the fit reduces.
layout(location = 0) in vec3 inPosition;
layout(location = 0) uniform mat4 clipFromWorld;
void main() { gl_Position = clipFromWorld * vec4(inPosition, 1.0); }
