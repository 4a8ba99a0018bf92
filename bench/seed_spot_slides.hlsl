// The seed lecture's pixel shader exactly as the slides give it (seed-digest.md section 5), with
// toLight and the spot factor of section 6 for one spot light: no distance attenuation, and the
// sum's own alpha. Smaller than the model fenyx implements (seed_spot.hlsl); a reference point
// for bench/code_quality.py only.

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
  float3 lightDirection;
  float cosInnerCone;
  float cosOuterCone;
  float4 diffuseLight;
  float4 specularLight;
};

float4 LightingPS(float3 normal : TEXCOORD1, float3 worldPos : TEXCOORD0) : SV_Target0 {
  normal = normalize(normal);
  float3 toLight = normalize(lightPosition - worldPos);
  float diffuseIntensity = saturate(dot(normal, toLight));
  float3 reflection = reflect(-toLight, normal);
  float3 directionToEye = normalize(eyePosition - worldPos);
  float specularIntensity = pow(saturate(dot(reflection, directionToEye)), specularPower);
  if (diffuseIntensity <= 0) specularIntensity = 0;
  float spotFactor = smoothstep(cosOuterCone, cosInnerCone, dot(lightDirection, -toLight));
  diffuseIntensity *= spotFactor;
  specularIntensity *= spotFactor;
  return ambientColor * ambientLight
       + diffuseIntensity * diffuseColor * diffuseLight
       + specularIntensity * specularColor * specularLight;
}
