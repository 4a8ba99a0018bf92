// glTF 2.0's metallic-roughness model (Appendix B) evaluated in double precision, as
// docs/formats.md ("Lighting models") states it: the expectations of the lighting-model and the
// glTF-import tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "render_support.h"

namespace fenyx::rtest {

inline constexpr double kPi = 3.14159265358979323846;

inline double squared(double x) {
  return x * x;
}
// glTF's alpha: the perceptual roughness (clamped as docs/formats.md says) squared.
inline double alphaOf(double roughness) {
  return squared(std::clamp(roughness, 0.045, 1.0));
}
inline double fresnelRef(double f0, double cosTheta) {
  return f0 + (1 - f0) * std::pow(1 - saturate(cosTheta), 5);
}
inline double ggxRef(double nDotH, double roughness) {
  const double a2 = squared(alphaOf(roughness));
  return nDotH <= 0 ? 0 : a2 / (kPi * squared(nDotH * nDotH * (a2 - 1) + 1));
}
inline double smithRef(double nDotL, double nDotV, double roughness) {
  const double a2 = squared(alphaOf(roughness));
  const double d =
      nDotL * std::sqrt(nDotV * nDotV * (1 - a2) + a2) + nDotV * std::sqrt(nDotL * nDotL * (1 - a2) + a2);
  return d <= 0 ? 0 : 0.5 / d;
}

struct PbrMaterial {
  V4 baseColor{1, 1, 1, 1};
  double metallic = 1, roughness = 1, occlusion = 1;
  V3 emissive{0, 0, 0};
};

// The metallic-roughness BRDF times the light, summed over the lights, plus emissive and the ambient
// light's diffuse share.
inline V4 pbrRef(const PbrMaterial& m, const V4& ambientLight, const std::vector<LightDesc>& lights,
                 const V3& p, const V3& normal, const V3& eye) {
  const V3 n = norm3(normal), v = norm3(sub(eye, p));
  const double nDotV = saturate(dot3(n, v));
  V4 c{};
  for (int k = 0; k < 3; ++k)
    c[k] = m.emissive[k] + ambientLight[k] * m.baseColor[k] * (1 - m.metallic) * m.occlusion;
  for (const LightDesc& l : lights) {
    const auto [toLight, factor] = lightAt(l, p);
    const V3 h = norm3(add(toLight, v));
    const double nDotL = saturate(dot3(n, toLight)), nDotH = saturate(dot3(n, h)),
                 vDotH = saturate(dot3(v, h));
    const double microfacet = ggxRef(nDotH, m.roughness) * smithRef(nDotL, nDotV, m.roughness);
    for (int k = 0; k < 3; ++k) {
      const double f = fresnelRef(0.04 + (m.baseColor[k] - 0.04) * m.metallic, vDotH);
      const double diffuse = (1 - f) * m.baseColor[k] * (1 - m.metallic) / kPi;
      c[k] += factor * nDotL * (diffuse * l.diffuse[k] + f * microfacet * l.specular[k]);
    }
  }
  c[3] = m.baseColor[3];
  return c;
}

}  // namespace fenyx::rtest
