#version 450
// The seed's Phong model over a dynamic light array, written by hand: the model of
// graphs/seed_phong.json compiled without --scene (up to 8 lights of any type, chosen at run time),
// with fenyx's own light uniforms (docs/formats.md, "Light uniforms": lightParams.x the type, 0
// directional, 1 point, 2 spot; .y and .z the cone's cosines). bench/code_quality.py compiles it
// with
//   glslangValidator -V --target-env vulkan1.1 -S frag seed_dynamic.glsl
//   spirv-opt -O
// and counts the instructions in its function bodies against fenyx's dynamic-light fragment SPIR-V
// (issue 17, target 3: within 1.3x). Written the way a shader programmer would: one loop, a branch
// on the light's type, the attenuation only where it applies.

layout(std140, set = 0, binding = 0) uniform Frame {
  layout(row_major) mat4 world;
  layout(row_major) mat4 worldViewProjection;
  layout(row_major) mat4 normalMatrix;
  vec3 eyePosition;
  vec4 ambientLight;
};

layout(std140, set = 0, binding = 1) uniform Lights {
  uint lightCount;
  vec4 lightPosition[8];
  vec4 lightDirection[8];
  vec4 lightDiffuse[8];
  vec4 lightSpecular[8];
  vec4 lightAttenuation[8];
  vec4 lightParams[8];
};

layout(std140, set = 0, binding = 2) uniform Material {
  vec4 ambientColor;
  vec4 diffuseColor;
  vec4 specularColor;
  float specularPower;
};

layout(location = 0) in vec3 worldPos;
layout(location = 1) in vec3 worldNormal;
layout(location = 0) out vec4 fragColor;

void main() {
  vec3 n = normalize(worldNormal);
  vec3 v = normalize(eyePosition - worldPos);
  vec4 color = ambientColor * ambientLight;
  for (uint i = 0u; i < min(lightCount, 8u); ++i) {
    vec3 l;
    float factor = 1.0;
    if (lightParams[i].x == 0.0) {
      l = -lightDirection[i].xyz;
    } else {
      vec3 toLight = lightPosition[i].xyz - worldPos;
      float d = length(toLight);
      l = toLight / d;
      vec3 k = lightAttenuation[i].xyz;
      factor = 1.0 / (k.x + k.y * d + k.z * d * d);
      if (lightParams[i].x == 2.0) factor *= smoothstep(lightParams[i].y, lightParams[i].z, dot(lightDirection[i].xyz, -l));
    }
    float diffuse = clamp(dot(n, l), 0.0, 1.0);
    float specular = diffuse <= 0.0 ? 0.0 : pow(clamp(dot(reflect(-l, n), v), 0.0, 1.0), specularPower);
    color += factor * (diffuse * diffuseColor * lightDiffuse[i] + specular * specularColor * lightSpecular[i]);
  }
  fragColor = vec4(color.rgb, diffuseColor.a);
}
