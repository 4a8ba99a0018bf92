#version 450
// glTF 2.0's metallic-roughness BRDF (its Appendix B) written by hand for one point light: the
// model of graphs/pbr.json (pbr_metallic_roughness with a hemisphere_ambient, up +y) rendered with
// bench/pbr_point.scene.json's light. bench/code_quality.py compiles it with
//   glslangValidator -V --target-env vulkan1.1 -S frag pbr_point.glsl
//   spirv-opt -O
// and counts the instructions in its function bodies against fenyx's fragment SPIR-V. It computes
// what docs/formats.md ("Lighting models") says the model computes, in the order an engineer would
// write it: one distance, the fifth power by multiplies, occlusion 1 and no emission folded away.

layout(std140, set = 0, binding = 0) uniform Material {
  vec4 baseColor;
  float metallic;
  float roughness;
  vec3 sky;
  vec3 ground;
};

layout(std140, set = 0, binding = 1) uniform Scene {
  vec3 eyePosition;
  vec3 lightPosition;
  vec3 lightAttenuation;  // constant, linear, quadratic
  vec3 lightDiffuse;
  vec3 lightSpecular;
};

layout(location = 0) in vec3 worldPos;
layout(location = 1) in vec3 worldNormal;
layout(location = 0) out vec4 fragColor;

const float kPi = 3.14159265;

void main() {
  vec3 n = normalize(worldNormal);
  vec3 v = normalize(eyePosition - worldPos);
  vec3 surfaceToLight = lightPosition - worldPos;
  float d = length(surfaceToLight);
  vec3 l = surfaceToLight / d;
  vec3 h = normalize(l + v);
  float nDotL = clamp(dot(n, l), 0.0, 1.0);
  float nDotV = clamp(dot(n, v), 0.0, 1.0);
  float nDotH = clamp(dot(n, h), 0.0, 1.0);
  float vDotH = clamp(dot(v, h), 0.0, 1.0);

  float r = clamp(roughness, 0.045, 1.0);
  float a2 = r * r * r * r;
  vec3 diffuseColor = baseColor.rgb * (1.0 - metallic);
  vec3 f0 = mix(vec3(0.04), baseColor.rgb, metallic);

  float m = 1.0 - vDotH;
  float m2 = m * m;
  vec3 fresnel = f0 + (1.0 - f0) * (m2 * m2 * m);
  float k = nDotH * nDotH * (a2 - 1.0) + 1.0;
  float distribution = nDotH > 0.0 ? a2 / (kPi * k * k) : 0.0;
  float denominator = nDotL * sqrt(nDotV * nDotV * (1.0 - a2) + a2) + nDotV * sqrt(nDotL * nDotL * (1.0 - a2) + a2);
  float visibility = denominator > 0.0 ? 0.5 / denominator : 0.0;
  float attenuation = 1.0 / (lightAttenuation.x + lightAttenuation.y * d + lightAttenuation.z * d * d);

  vec3 diffuse = (1.0 - fresnel) * diffuseColor / kPi;
  vec3 specular = fresnel * (distribution * visibility);
  vec3 ambient = mix(ground, sky, 0.5 + 0.5 * n.y);
  vec3 rgb = ambient * diffuseColor + attenuation * nDotL * (diffuse * lightDiffuse + specular * lightSpecular);
  fragColor = vec4(rgb, baseColor.a);
}
