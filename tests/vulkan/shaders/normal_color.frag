#version 440
// The interpolated normal as the colour: lets one mesh carry a colour per quad.
layout(location = 0) in vec2 inUv;
layout(location = 1) in vec3 inNormal;
layout(location = 0) out vec4 outColor;

void main() { outColor = vec4(inNormal, 1.0) + 0.0 * vec4(inUv, 0.0, 0.0); }
