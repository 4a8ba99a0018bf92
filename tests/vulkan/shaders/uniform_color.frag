#version 440
// Outputs one colour that sits at offset 48 of its block, after members of every size.
layout(location = 0) in vec2 inUv;
layout(location = 1) in vec3 inNormal;
layout(location = 0) out vec4 outColor;

layout(std140, set = 0, binding = 1) uniform Material {
  vec4 unused0;   // offset 0
  vec3 unused1;   // offset 16
  float unused2;  // offset 28
  vec4 unused3;   // offset 32
  vec4 color;     // offset 48
};

void main() {
  // The other members take part with weight zero so that nothing is optimised out of the block.
  outColor = color + 0.0 * (unused0 + vec4(unused1, unused2) + unused3 + vec4(inUv, inNormal.xy));
}
