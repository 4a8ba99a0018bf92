// The lighting models of issue 14 as stdlib compounds (lambert, blinn_phong, pbr_metallic_roughness)
// and their pieces (fresnel_schlick, ggx_distribution, smith_visibility, hemisphere_ambient,
// half_vector) on the GLSL path, the HLSL path and the CPU reference. Expected values are the
// formulas of glTF 2.0's Appendix B (and of Blinn's half vector) evaluated here in double precision:
// the pieces at known angles, the models at every pixel of the plane under point, spot and
// directional lights, and the energy of the PBR model summed over a hemisphere of lights.
#include <algorithm>
#include <cmath>

#include "op_cells.h"
#include "pbr_reference.h"

namespace fenyx::rtest {
namespace {

// Phong with Blinn's half vector normalize(l + v) in place of the reflection.
V4 blinnPhongRef(const PhongMaterial& m, const V4& ambientLight, const std::vector<LightDesc>& lights,
                 const V3& p, const V3& normal, const V3& eye) {
  const V3 n = norm3(normal), v = norm3(sub(eye, p));
  V4 c{};
  for (int k = 0; k < 4; ++k) c[k] = m.ambient[k] * ambientLight[k];
  for (const LightDesc& l : lights) {
    const auto [toLight, factor] = lightAt(l, p);
    const double diffuse = saturate(dot3(n, toLight));
    const double specular = diffuse <= 0 ? 0 : std::pow(saturate(dot3(n, norm3(add(toLight, v)))), m.power);
    for (int k = 0; k < 4; ++k)
      c[k] += factor * (diffuse * m.diffuse[k] * l.diffuse[k] + specular * m.specular[k] * l.specular[k]);
  }
  c[3] = m.diffuse[3];
  return c;
}

// ---- Documents ----------------------------------------------------------------------------------

// A material whose surface is `op` with each given input a parameter (so nothing folds: the GPU
// computes the model).
Json modelGraph(const std::string& op, const std::vector<CellInput>& inputs) {
  Json nodes = Json::object(), ports = Json::object();
  for (const CellInput& in : inputs) {
    Json value = in.value.size() == 1 ? Json(in.value[0]) : Json(in.value);
    nodes["p_" + in.port] = {{"op", "parameter"}, {"type", in.type}, {"default", value}};
    ports[in.port] = "p_" + in.port;
  }
  nodes["surface"] = {{"op", op}, {"inputs", ports}};
  return {{"fenyx", 1}, {"name", op + "_test"}, {"nodes", nodes}, {"output", "surface"}};
}

std::vector<double> v3(const V3& v) {
  return {v[0], v[1], v[2]};
}
std::vector<double> v4(const V4& v) {
  return {v[0], v[1], v[2], v[3]};
}

Json pbrGraph(const PbrMaterial& m) {
  return modelGraph("pbr_metallic_roughness", {{"baseColor", "float4", v4(m.baseColor)},
                                               {"metallic", "float", {m.metallic}},
                                               {"roughness", "float", {m.roughness}},
                                               {"occlusion", "float", {m.occlusion}},
                                               {"emissive", "float3", v3(m.emissive)}});
}

Json phongFamilyGraph(const std::string& op, const PhongMaterial& m) {
  return modelGraph(op, {{"ambientColor", "float4", v4(m.ambient)},
                         {"diffuseColor", "float4", v4(m.diffuse)},
                         {"specularColor", "float4", v4(m.specular)},
                         {"specularPower", "float", {m.power}}});
}

LightDesc pointLight(const V3& position, const V4& diffuse, const V4& specular, const V3& attenuation) {
  LightDesc l;
  l.type = LightDesc::Point;
  l.position = position;
  l.diffuse = diffuse;
  l.specular = specular;
  l.attenuation = attenuation;
  return l;
}

LightDesc spotLight(const V3& position, const V3& direction, const V4& color, double cosInner,
                    double cosOuter) {
  LightDesc l;
  l.type = LightDesc::Spot;
  l.position = position;
  l.direction = direction;
  l.diffuse = color;
  l.specular = color;
  l.cosInner = cosInner;
  l.cosOuter = cosOuter;
  return l;
}

class LightingModelTest : public TermTest {
 protected:
  // Renders graph on the plane of scene s on every path (static and dynamic lights) and checks every
  // pixel against expected at the point it sees (normal +z, eye (0, 0, eyeZ)).
  void checkPlane(const Json& graph, const PlaneScene& s,
                  const std::function<V4(const V3& p, const V3& normal, const V3& eye)>& expected,
                  const std::vector<PathCase>& paths = allPathsDynamic()) {
    TempDir dir;
    dir.write("material.json", graph);
    const std::string scene = dir.write("scene.json", planeSceneJson(s));
    auto at = [&](uint32_t x, uint32_t y) {
      return expected(planePoint(s, x, y), {0, 0, 1}, {0, 0, s.eyeZ});
    };
    const uint32_t mid = s.width / 2;
    const std::vector<Image> images =
        renderAndCheck(scene, s.width, s.height, {{mid, mid, at(mid, mid), "centre"}}, paths);
    for (size_t i = 0; i < images.size(); ++i) checkEveryPixel(images[i], paths[i].name, at);
  }
};

// ---- The pieces at known angles -------------------------------------------------------------------

using LightingTermsTest = OpCellTest;

TEST_F(LightingTermsTest, FresnelSchlickIsF0AtNormalIncidenceAndOneAtGrazing) {
  const V3 f0{0.04, 0.5, 0.9};
  auto at = [&](double c) { return V4{fresnelRef(f0[0], c), fresnelRef(f0[1], c), fresnelRef(f0[2], c), 0}; };
  auto cell = [&](double c, const std::string& what) {
    return OpCell{"fresnel_schlick",
                  {{"f0", "float3", v3(f0)}, {"cosTheta", "float", {c}}},
                  at(c),
                  3,
                  {0, 0, 0, 0},
                  {1, 1, 1, 1},
                  what};
  };
  checkCells({
      cell(1, "normal incidence: f0"),
      cell(0, "grazing incidence: 1"),
      cell(0.5, "cos 0.5: f0 + (1 - f0) / 32"),
      cell(0.1, "cos 0.1: (0.9)^5 of the way to 1"),
      cell(-0.3, "a negative cosine is saturated to 0: 1"),
      OpCell{"fresnel_schlick",
             {{"f0", "float", {0.2}}, {"cosTheta", "float", {0.25}}},
             V4{fresnelRef(0.2, 0.25), fresnelRef(0.2, 0.25), fresnelRef(0.2, 0.25), fresnelRef(0.2, 0.25)},
             1,
             {0, 0, 0, 0},
             {1, 1, 1, 1},
             "a float f0 gives a float"},
  });
}

TEST_F(LightingTermsTest, GgxDistributionAtKnownAngles) {
  auto cell = [](double nDotH, double roughness, double scale, const std::string& what) {
    const double d = ggxRef(nDotH, roughness);
    return OpCell{"ggx_distribution",
                  {{"nDotH", "float", {nDotH}}, {"roughness", "float", {roughness}}},
                  V4{d, d, d, d},
                  1,
                  {0, 0, 0, 0},
                  {scale, scale, scale, scale},
                  what};
  };
  // At the peak D = 1 / (pi a^2); roughness 1 makes D = 1 / pi whatever the angle.
  ASSERT_NEAR(ggxRef(1, 0.5), 1 / (kPi * 0.0625), 1e-12);
  ASSERT_NEAR(ggxRef(0.3, 1), 1 / kPi, 1e-12);
  checkCells({
      cell(1, 0.5, 0.1, "the peak: 1 / (pi 0.25^2)"),
      cell(0.5, 0.5, 10, "60 degrees off the normal"),
      cell(0, 0.5, 10, "perpendicular: a^2 / pi"),
      cell(-0.5, 0.5, 10, "a back-facing half vector: 0"),
      cell(0.3, 1, 1, "roughness 1: 1 / pi at every angle"),
      cell(1, 0.01, 1e-5, "roughness 0.01 is clamped to 0.045 (unclamped it would be 400 times more)"),
  });
}

TEST_F(LightingTermsTest, SmithVisibilityAtKnownAngles) {
  auto cell = [](double nDotL, double nDotV, double roughness, const std::string& what) {
    const double v = smithRef(nDotL, nDotV, roughness);
    return OpCell{
        "smith_visibility",
        {{"nDotL", "float", {nDotL}}, {"nDotV", "float", {nDotV}}, {"roughness", "float", {roughness}}},
        V4{v, v, v, v},
        1,
        {0, 0, 0, 0},
        {1, 1, 1, 1},
        what};
  };
  ASSERT_NEAR(smithRef(1, 1, 0.3), 0.25, 1e-12);  // head on: G = 1, so 1 / (4 * 1 * 1)
  ASSERT_NEAR(smithRef(0, 1, 1), 0.5, 1e-12);
  checkCells({
      cell(1, 1, 0.3, "light and view along the normal: 1/4"),
      cell(1, 0.5, 0.5, "view at 60 degrees"),
      cell(0.3, 0.8, 0.7, "both off the normal"),
      cell(0, 1, 1, "a grazing light, roughness 1: 0.5"),
      cell(0, 0, 0.5, "both grazing: 0, not 0.5 / 0"),
  });
}

TEST_F(LightingTermsTest, HemisphereAmbientIsSkyAboveGroundBelowAndTheirMeanOnTheHorizon) {
  const V3 sky{0.2, 0.4, 0.9}, ground{0.5, 0.3, 0.1};
  auto cell = [&](const V3& normal, const V3& up, const std::string& what) {
    const double w = 0.5 + 0.5 * dot3(norm3(normal), up);
    V4 e{0, 0, 0, 0};
    for (int k = 0; k < 3; ++k) e[k] = ground[k] + (sky[k] - ground[k]) * w;
    return OpCell{"hemisphere_ambient",
                  {{"sky", "float3", v3(sky)},
                   {"ground", "float3", v3(ground)},
                   {"up", "float3", v3(up)},
                   {"normal", "float3", v3(normal)}},
                  e,
                  3,
                  {0, 0, 0, 0},
                  {1, 1, 1, 1},
                  what};
  };
  checkCells({
      cell({0, 1, 0}, {0, 1, 0}, "along up: the sky"),
      cell({0, -1, 0}, {0, 1, 0}, "opposite: the ground"),
      cell({1, 0, 0}, {0, 1, 0}, "on the horizon: the mean"),
      cell({0, 3, 3}, {0, 1, 0}, "45 degrees up, the normal not unit length"),
      cell({0, 0, 1}, {0, 0, 1}, "another up: +z"),
  });
}

// ---- The models on the plane ----------------------------------------------------------------------

// lambert is phong without the specular term: the seed's formula with a zero specular colour.
TEST_F(LightingModelTest, LambertUnderAPointAndADirectionalLight) {
  PhongMaterial m;
  m.ambient = {0.2, 0.1, 0.3, 1};
  m.diffuse = {0.8, 0.6, 0.4, 0.75};
  m.specular = {0, 0, 0, 0};
  PlaneScene s;
  s.ambientLight = {0.5, 0.5, 0.5, 1};
  s.lights = {pointLight({0.3, -0.2, 1.2}, {0.9, 0.8, 0.7, 1}, {1, 1, 1, 1}, {1, 0.2, 0.3})};
  LightDesc sun;
  sun.direction = {1, 0.5, -2};
  sun.diffuse = {0.3, 0.2, 0.1, 1};
  s.lights.push_back(sun);
  const Json graph = modelGraph(
      "lambert", {{"ambientColor", "float4", v4(m.ambient)}, {"diffuseColor", "float4", v4(m.diffuse)}});
  checkPlane(graph, s, [&](const V3& p, const V3& n, const V3& eye) {
    return phongRef(m, s.ambientLight, s.lights, p, n, eye);
  });
}

// A point light close to the plane: Blinn's highlight is centred where the half vector meets the
// normal, which Phong's reflection puts elsewhere; the test would fail if blinn_phong were phong.
TEST_F(LightingModelTest, BlinnPhongHighlightFollowsTheHalfVector) {
  PhongMaterial m;
  m.ambient = {0.05, 0.05, 0.05, 1};
  m.diffuse = {0.4, 0.3, 0.2, 1};
  m.specular = {0.6, 0.7, 0.8, 1};
  m.power = 12;
  PlaneScene s;
  s.ambientLight = {1, 1, 1, 1};
  s.lights = {pointLight({0.6, 0.2, 1.5}, {0.8, 0.8, 0.8, 1}, {1, 0.9, 0.8, 1}, {1, 0, 0.05}),
              spotLight({-0.5, -0.4, 1}, {0.3, 0.2, -1}, {0.5, 0.6, 0.7, 1}, 0.95, 0.8)};
  double largestDifference = 0;
  for (uint32_t y = 0; y < s.height; y += 4)
    for (uint32_t x = 0; x < s.width; x += 4) {
      const V3 p = planePoint(s, x, y), eye{0, 0, s.eyeZ};
      const V4 blinn = blinnPhongRef(m, s.ambientLight, s.lights, p, {0, 0, 1}, eye);
      const V4 phong = phongRef(m, s.ambientLight, s.lights, p, {0, 0, 1}, eye);
      for (int k = 0; k < 3; ++k)
        largestDifference = std::max(largestDifference, std::abs(blinn[k] - phong[k]));
    }
  ASSERT_GT(largestDifference, 20.0 / 255) << "the scene must tell Blinn-Phong from Phong";
  checkPlane(phongFamilyGraph("blinn_phong", m), s, [&](const V3& p, const V3& n, const V3& eye) {
    return blinnPhongRef(m, s.ambientLight, s.lights, p, n, eye);
  });
}

struct PbrCase {
  PbrMaterial material;
  const char* what;
};

// Each lobe is lit by its own light colour (diffuse and specular differ), under a point light with
// attenuation and a spot light's cone: a dielectric, a metal, a half-metal, a rough and a smooth one.
TEST_F(LightingModelTest, PbrMetallicRoughnessUnderPointAndSpotLights) {
  PlaneScene s;
  s.ambientLight = {0.2, 0.2, 0.25, 1};
  s.lights = {pointLight({0.4, 0.3, 1.2}, {2.0, 1.8, 1.6, 1}, {1.5, 1.5, 1.2, 1}, {1, 0.1, 0.2}),
              spotLight({-0.6, -0.5, 1.5}, {0.2, 0.2, -1}, {1.2, 1.4, 1.6, 1}, 0.97, 0.85)};
  const std::vector<PbrCase> cases = {
      {{{0.8, 0.3, 0.2, 1}, 0, 0.5, 1, {0, 0, 0}}, "a red dielectric"},
      {{{0.95, 0.64, 0.54, 0.5}, 1, 0.3, 1, {0, 0, 0}}, "copper, alpha 0.5"},
      {{{0.5, 0.7, 0.3, 1}, 0.5, 0.8, 0.6, {0.05, 0, 0.1}}, "half metal, rough, occluded, emissive"},
      {{{0.9, 0.9, 0.9, 1}, 0, 0.15, 1, {0, 0, 0}}, "a smooth white dielectric"},
  };
  for (const PbrCase& c : cases) {
    SCOPED_TRACE(c.what);
    checkPlane(pbrGraph(c.material), s, [&](const V3& p, const V3& n, const V3& eye) {
      return pbrRef(c.material, s.ambientLight, s.lights, p, n, eye);
    });
  }
}

// No lights: emissive plus ambient light times the diffuse colour (base * (1 - metallic)) times the
// occlusion, alpha from the base colour.
TEST_F(LightingModelTest, PbrWithoutLightsIsEmissivePlusOccludedAmbient) {
  PbrMaterial m{{0.8, 0.6, 0.4, 0.7}, 0.25, 0.5, 0.5, {0.1, 0.2, 0.05}};
  PlaneScene s;
  s.ambientLight = {0.5, 0.4, 0.3, 1};
  const V4 expected{0.1 + 0.5 * 0.8 * 0.75 * 0.5, 0.2 + 0.4 * 0.6 * 0.75 * 0.5, 0.05 + 0.3 * 0.4 * 0.75 * 0.5,
                    0.7};
  const V4 ref = pbrRef(m, s.ambientLight, {}, {0, 0, 0}, {0, 0, 1}, {0, 0, 5});
  for (int k = 0; k < 4; ++k) ASSERT_NEAR(ref[k], expected[k], 1e-12);
  checkPlane(pbrGraph(m), s, [&](const V3&, const V3&, const V3&) { return expected; });
}

// A white-furnace bound: the light reflected towards the eye, summed over a hemisphere of directional
// lights, each as bright as its share of the hemisphere's solid angle (2 pi sin(theta) dtheta: the view
// is along the normal, so the BRDF does not depend on the azimuth), is the directional albedo, which
// a BRDF without Fresnel gain keeps at or below 1. A white metal (F = 1 everywhere) and a white
// dielectric, smooth and rough; the pixel at the centre (view along the normal) on every path.
TEST_F(LightingModelTest, PbrReflectsNoMoreThanAWhiteFurnaceGives) {
  constexpr int kRings = 16;
  PlaneScene s;
  s.width = s.height = 16;
  s.eyeZ = 50;  // the view is along the normal to within 1.2 degrees at every pixel
  for (int i = 0; i < kRings; ++i) {
    const double theta = (i + 0.5) / kRings * kPi / 2,
                 weight = 2 * kPi * std::sin(theta) * (kPi / 2 / kRings);
    LightDesc l;
    l.direction = {-std::sin(theta), 0, -std::cos(theta)};
    l.diffuse = l.specular = {weight, weight, weight, 1};
    s.lights.push_back(l);
  }
  const std::vector<PbrMaterial> materials = {{{1, 1, 1, 1}, 1, 0.5, 1, {0, 0, 0}},
                                              {{1, 1, 1, 1}, 1, 1, 1, {0, 0, 0}},
                                              {{1, 1, 1, 1}, 0, 0.5, 1, {0, 0, 0}},
                                              {{1, 1, 1, 1}, 0, 1, 1, {0, 0, 0}}};
  for (const PbrMaterial& m : materials) {
    SCOPED_TRACE("metallic " + std::to_string(m.metallic) + ", roughness " + std::to_string(m.roughness));
    // The albedo by a fine quadrature of the formula, and the 16 rings the scene uses.
    double fine = 0;
    constexpr int kSteps = 20000;
    const PbrMaterial noAmbient = m;
    for (int i = 0; i < kSteps; ++i) {
      const double theta = (i + 0.5) / kSteps * kPi / 2;
      LightDesc l;
      l.direction = {-std::sin(theta), 0, -std::cos(theta)};
      const double w = 2 * kPi * std::sin(theta) * (kPi / 2 / kSteps);
      l.diffuse = l.specular = {w, w, w, 1};
      fine += pbrRef(noAmbient, {0, 0, 0, 1}, {l}, {0, 0, 0}, {0, 0, 1}, {0, 0, 1})[0];
    }
    const double rings = pbrRef(m, {0, 0, 0, 1}, s.lights, {0, 0, 0}, {0, 0, 1}, {0, 0, 1})[0];
    EXPECT_LE(fine, 1.0) << "energy conservation";
    // Single-scattering GGX loses energy as roughness grows (what multiple-scattering terms such as
    // Kulla-Conty's add back); for a rough white metal the albedo has a closed form: with a = 1,
    // D = 1 / pi and V = 0.5 / (cos + 1), so the integral is that of cos / (1 + cos), 1 - ln 2.
    EXPECT_GT(fine, 0.3) << "a white surface reflects a good part of the furnace";
    if (m.metallic == 1 && m.roughness == 1) {
      EXPECT_NEAR(fine, 1 - std::log(2.0), 1e-4);
    }
    EXPECT_NEAR(rings, fine, 0.03) << "the scene's 16 rings approximate the hemisphere";
    EXPECT_LE(rings, 1.0 + kTermTolerance / 255);
    checkPlane(
        pbrGraph(m), s,
        [&](const V3& p, const V3& n, const V3& eye) {
          return pbrRef(m, {0, 0, 0, 1}, s.lights, p, n, eye);
        },
        allPaths());
  }
}

}  // namespace
}  // namespace fenyx::rtest
