#version 440
// Reads only the position: the layout's normal and uv inputs must then be left out of the pipeline.
layout(location = 2) in vec3 inPosition;

layout(location = 0) out vec2 outUv;
layout(location = 1) out vec3 outNormal;

void main() {
  gl_Position = vec4(inPosition, 1.0);
  outUv = vec2(0.0);
  outNormal = vec3(0.25, 0.5, 1.0);
}
