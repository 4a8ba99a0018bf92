#version 440
// A separate texture and sampler, as the compiler's HLSL-shaped layout declares them.
layout(location = 0) in vec2 inUv;
layout(location = 1) in vec3 inNormal;
layout(location = 0) out vec4 outColor;

layout(set = 0, binding = 3) uniform texture2D albedo;
layout(set = 0, binding = 4) uniform sampler albedoSampler;

void main() { outColor = texture(sampler2D(albedo, albedoSampler), inUv) + 0.0 * vec4(inNormal, 0.0); }
