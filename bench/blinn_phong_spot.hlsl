// Blinn-Phong written by hand for one spot light: bench/seed_spot.hlsl with Blinn's half vector in
// place of the reflection, the model of graphs/blinn_phong.json (blinn_phong) rendered with
// bench/blinn_phong_spot.scene.json's light (graphs/seed_spot.scene.json's). bench/code_quality.py
// compiles it with
//   glslangValidator -V --target-env vulkan1.1 -D -e LightingPS -S frag blinn_phong_spot.hlsl
//   spirv-opt -O
// and counts the instructions in its function bodies against fenyx's fragment SPIR-V.

cbuffer Material : register(b0) {
  float4 ambientColor;
  float4 diffuseColor;
  float4 specularColor;
  float specularPower;
};

cbuffer Scene : register(b1) {
  float4 ambientLight;
  float3 eyePosition;
  float3 lightPosition;
  float3 lightDirection;  // normalized
  float cosInnerCone;
  float cosOuterCone;
  float3 lightAttenuation;  // constant, linear, quadratic
  float4 diffuseLight;
  float4 specularLight;
};

struct PS_INPUT {
  float3 normal : TEXCOORD1;
  float3 worldPos : TEXCOORD0;
};

float4 LightingPS(PS_INPUT input) : SV_Target0 {
  float3 normal = normalize(input.normal);
  float3 toLight = normalize(lightPosition - input.worldPos);
  float diffuseIntensity = saturate(dot(normal, toLight));
  float3 directionToEye = normalize(eyePosition - input.worldPos);
  float3 halfVector = normalize(toLight + directionToEye);
  float specularIntensity = pow(saturate(dot(normal, halfVector)), specularPower);
  if (diffuseIntensity <= 0) specularIntensity = 0;

  float spotFactor = smoothstep(cosOuterCone, cosInnerCone, dot(lightDirection, -toLight));
  float d = distance(lightPosition, input.worldPos);
  float attenuation = 1 / (lightAttenuation.x + lightAttenuation.y * d + lightAttenuation.z * d * d);

  float4 color = ambientColor * ambientLight
               + spotFactor * attenuation * (diffuseIntensity * diffuseColor * diffuseLight
                                             + specularIntensity * specularColor * specularLight);
  return float4(color.rgb, diffuseColor.a);
}
