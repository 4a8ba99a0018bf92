#version 440
// Positions are already in clip space (w = 1). The locations are deliberately not in Vertex field
// order, so a renderer that maps attributes by position instead of by layout name fails.
layout(location = 2) in vec3 inPosition;
layout(location = 0) in vec2 inUv;
layout(location = 1) in vec3 inNormal;

layout(location = 0) out vec2 outUv;
layout(location = 1) out vec3 outNormal;

void main() {
  gl_Position = vec4(inPosition, 1.0);
  outUv = inUv;
  outNormal = inNormal;
}
