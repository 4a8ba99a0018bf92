#include "bench_graphs.h"

#include <cstdio>
#include <initializer_list>
#include <string_view>

namespace fenyx::bench {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string vec4(double a, double b, double c, double d) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "[%.4g, %.4g, %.4g, %.4g]", a, b, c, d);
  return buf;
}

// Appends the pieces (no operator+ chains: GCC 12 warns falsely about them at -O3).
void append(std::string& s, std::initializer_list<std::string_view> pieces) {
  for (std::string_view p : pieces) s.append(p);
}

std::string header(const std::string& name) {
  return "{\n  \"fenyx\": 1,\n  \"name\": \"" + name + "\",\n  \"nodes\": {\n";
}

}  // namespace

std::string batchMaterial(int index, const std::string& textureDir) {
  char name[32];
  std::snprintf(name, sizeof name, "batch_%03d", index);
  const double t = 0.1 + 0.8 * double((index * 37) % 101) / 100.0;  // a distinct constant per index
  const double k = 2 + index % 13;
  std::string s = header(name);
  switch (index % 4) {
    case 0:  // the seed's phong, every property a parameter
      s +=
          "    \"ambientColor\": {\"op\": \"parameter\", \"type\": \"float4\", \"default\": " +
          vec4(0.2, 0.05, t * 0.1, 1) +
          "},\n"
          "    \"diffuseColor\": {\"op\": \"parameter\", \"type\": \"float4\", \"default\": " +
          vec4(0.8, t, 0.1, 1) +
          "},\n"
          "    \"specularColor\": {\"op\": \"parameter\", \"type\": \"float4\", \"default\": [1, 1, 1, 1]},\n"
          "    \"specularPower\": {\"op\": \"parameter\", \"type\": \"float\", \"default\": " +
          num(8 + k) +
          "},\n"
          "    \"uv\": {\"op\": \"texcoord\"},\n"
          "    \"tint\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"uv\", \"b\": " +
          num(k) +
          "}},\n"
          "    \"tintX\": {\"op\": \"swizzle\", \"components\": \"x\", \"inputs\": {\"a\": \"tint\"}},\n"
          "    \"wave\": {\"op\": \"sin\", \"inputs\": {\"a\": \"tintX\"}},\n"
          "    \"shade\": {\"op\": \"lerp\", \"inputs\": {\"a\": " +
          num(t) +
          ", \"b\": 1, \"t\": \"wave\"}},\n"
          "    \"diffuse\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"diffuseColor\", \"b\": "
          "\"shade\"}},\n"
          "    \"surface\": {\"op\": \"phong\", \"inputs\": {\"ambientColor\": \"ambientColor\", "
          "\"diffuseColor\": \"diffuse\",\n"
          "      \"specularColor\": \"specularColor\", \"specularPower\": \"specularPower\"}}\n";
      break;
    case 1:  // graphs/procedural.json with other constants
      s +=
          "    \"colorA\": {\"op\": \"parameter\", \"type\": \"float4\", \"default\": " +
          vec4(0.95, 0.85, t, 1) +
          "},\n"
          "    \"colorB\": {\"op\": \"parameter\", \"type\": \"float4\", \"default\": [0.15, 0.3, 0.6, 1]},\n"
          "    \"cells\": {\"op\": \"parameter\", \"type\": \"float\", \"default\": " +
          num(k) +
          "},\n"
          "    \"uv\": {\"op\": \"texcoord\"},\n"
          "    \"scaled\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"uv\", \"b\": \"cells\"}},\n"
          "    \"cell\": {\"op\": \"floor\", \"inputs\": {\"a\": \"scaled\"}},\n"
          "    \"cellX\": {\"op\": \"swizzle\", \"components\": \"x\", \"inputs\": {\"a\": \"cell\"}},\n"
          "    \"cellY\": {\"op\": \"swizzle\", \"components\": \"y\", \"inputs\": {\"a\": \"cell\"}},\n"
          "    \"cellSum\": {\"op\": \"add\", \"inputs\": {\"a\": \"cellX\", \"b\": \"cellY\"}},\n"
          "    \"half\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"cellSum\", \"b\": 0.5}},\n"
          "    \"parity\": {\"op\": \"fract\", \"inputs\": {\"a\": \"half\"}},\n"
          "    \"checker\": {\"op\": \"step\", \"inputs\": {\"edge\": 0.25, \"x\": \"parity\"}},\n"
          "    \"uvSum\": {\"op\": \"dot\", \"inputs\": {\"a\": \"uv\", \"b\": [1, 1]}},\n"
          "    \"stripeArg\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"uvSum\", \"b\": " +
          num(20 + k) +
          "}},\n"
          "    \"wave\": {\"op\": \"sin\", \"inputs\": {\"a\": \"stripeArg\"}},\n"
          "    \"waveAbs\": {\"op\": \"abs\", \"inputs\": {\"a\": \"wave\"}},\n"
          "    \"shade\": {\"op\": \"lerp\", \"inputs\": {\"a\": " +
          num(0.5 + t / 4) +
          ", \"b\": 1, \"t\": \"waveAbs\"}},\n"
          "    \"mixed\": {\"op\": \"lerp\", \"inputs\": {\"a\": \"colorB\", \"b\": \"colorA\", \"t\": "
          "\"checker\"}},\n"
          "    \"diffuse\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"mixed\", \"b\": \"shade\"}},\n"
          "    \"ambient\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"mixed\", \"b\": 0.2}},\n"
          "    \"surface\": {\"op\": \"phong\", \"inputs\": {\"ambientColor\": \"ambient\", "
          "\"diffuseColor\": \"diffuse\",\n"
          "      \"specularColor\": [0.3, 0.3, 0.3, 1], \"specularPower\": " +
          num(k + 4) + "}}\n";
      break;
    case 2:  // graphs/toon.json: custom lighting inside light_sum
      s += "    \"baseColor\": {\"op\": \"parameter\", \"type\": \"float4\", \"default\": " +
           vec4(0.2, t, 0.9, 1) +
           "},\n"
           "    \"bands\": {\"op\": \"parameter\", \"type\": \"float\", \"default\": " +
           num(k) +
           "},\n"
           "    \"n\": {\"op\": \"world_normal\"},\n"
           "    \"l\": {\"op\": \"to_light\"},\n"
           "    \"ndotl\": {\"op\": \"dot\", \"inputs\": {\"a\": \"n\", \"b\": \"l\"}},\n"
           "    \"lambert\": {\"op\": \"saturate\", \"inputs\": {\"a\": \"ndotl\"}},\n"
           "    \"scaled\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"lambert\", \"b\": \"bands\"}},\n"
           "    \"stepped\": {\"op\": \"floor\", \"inputs\": {\"a\": \"scaled\"}},\n"
           "    \"quantized\": {\"op\": \"divide\", \"inputs\": {\"a\": \"stepped\", \"b\": \"bands\"}},\n"
           "    \"factor\": {\"op\": \"light_factor\"},\n"
           "    \"lit\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"quantized\", \"b\": \"factor\"}},\n"
           "    \"lightColor\": {\"op\": \"light_diffuse\"},\n"
           "    \"perLight\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"lit\", \"b\": \"lightColor\"}},\n"
           "    \"direct\": {\"op\": \"light_sum\", \"inputs\": {\"value\": \"perLight\"}},\n"
           "    \"v\": {\"op\": \"view_direction\"},\n"
           "    \"ndotv\": {\"op\": \"dot\", \"inputs\": {\"a\": \"n\", \"b\": \"v\"}},\n"
           "    \"facing\": {\"op\": \"saturate\", \"inputs\": {\"a\": \"ndotv\"}},\n"
           "    \"rimBase\": {\"op\": \"subtract\", \"inputs\": {\"a\": 1, \"b\": \"facing\"}},\n"
           "    \"rim\": {\"op\": \"smoothstep\", \"inputs\": {\"low\": " +
           num(0.5 + t / 5) +
           ", \"high\": 0.8, \"x\": \"rimBase\"}},\n"
           "    \"shaded\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"baseColor\", \"b\": \"direct\"}},\n"
           "    \"ambient\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"baseColor\", \"b\": 0.15}},\n"
           "    \"rimColor\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"rim\", \"b\": [0.4, 0.4, 0.4, "
           "0]}},\n"
           "    \"sum1\": {\"op\": \"add\", \"inputs\": {\"a\": \"shaded\", \"b\": \"ambient\"}},\n"
           "    \"sum2\": {\"op\": \"add\", \"inputs\": {\"a\": \"sum1\", \"b\": \"rimColor\"}},\n"
           "    \"rgb\": {\"op\": \"swizzle\", \"components\": \"rgb\", \"inputs\": {\"a\": \"sum2\"}},\n"
           "    \"color\": {\"op\": \"combine\", \"inputs\": {\"x\": \"rgb\", \"w\": 1}}\n";
      break;
    default:  // graphs/textured.json with a distinct tiling
      s += "    \"albedoMap\": {\"op\": \"parameter\", \"type\": \"texture2d\", \"default\": \"" +
           textureDir +
           "/checker.png\"},\n"
           "    \"specularMap\": {\"op\": \"parameter\", \"type\": \"texture2d\", \"default\": \"" +
           textureDir +
           "/specular_mask.png\"},\n"
           "    \"tiling\": {\"op\": \"parameter\", \"type\": \"float2\", \"default\": [" +
           num(k) + ", " + num(k) +
           "]},\n"
           "    \"power\": {\"op\": \"parameter\", \"type\": \"float\", \"default\": 24},\n"
           "    \"uv\": {\"op\": \"texcoord\"},\n"
           "    \"tiledUv\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"uv\", \"b\": \"tiling\"}},\n"
           "    \"albedo\": {\"op\": \"sample\", \"inputs\": {\"texture\": \"albedoMap\", \"uv\": "
           "\"tiledUv\"}},\n"
           "    \"specular\": {\"op\": \"sample\", \"inputs\": {\"texture\": \"specularMap\", \"uv\": "
           "\"uv\"}},\n"
           "    \"ambient\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"albedo\", \"b\": " +
           num(t / 2) +
           "}},\n"
           "    \"surface\": {\"op\": \"phong\", \"inputs\": {\"ambientColor\": \"ambient\", "
           "\"diffuseColor\": \"albedo\",\n"
           "      \"specularColor\": \"specular\", \"specularPower\": \"power\"}}\n";
      break;
  }
  return s + "  },\n  \"output\": \"" + (index % 4 == 2 ? "color" : "surface") + "\"\n}\n";
}

std::string scaleGraph(int nodes) {
  // Fixed nodes: kd, pos, pos4, surface (4); then links of 4 nodes each (mul, add, sin, lerp);
  // padding 'add' nodes make the count exact.
  std::string s = header("scale_" + std::to_string(nodes));
  s += "    \"kd\": {\"op\": \"parameter\", \"type\": \"float4\", \"default\": [0.8, 0.2, 0.1, 1]},\n"
       "    \"pos\": {\"op\": \"world_position\"},\n"
       "    \"pos4\": {\"op\": \"combine\", \"inputs\": {\"x\": \"pos\", \"w\": 1}},\n";
  const int fixed = 4, links = (nodes - fixed) / 4, padding = (nodes - fixed) % 4;
  std::string prev = "pos4";
  for (int i = 0; i < links; ++i) {
    const std::string id = std::to_string(i);
    const std::string c = num(1.0 + double(i % 97) / 97.0);
    append(s, {"    \"m", id, "\": {\"op\": \"multiply\", \"inputs\": {\"a\": \"", prev, "\", \"b\": ", c,
               "}},\n"});
    append(s,
           {"    \"a", id, "\": {\"op\": \"add\", \"inputs\": {\"a\": \"m", id, "\", \"b\": \"pos4\"}},\n"});
    append(s, {"    \"s", id, "\": {\"op\": \"sin\", \"inputs\": {\"a\": \"a", id, "\"}},\n"});
    append(s, {"    \"l", id, "\": {\"op\": \"lerp\", \"inputs\": {\"a\": \"", prev, "\", \"b\": \"s", id,
               "\", \"t\": 0.5}},\n"});
    prev = "l" + id;
  }
  for (int i = 0; i < padding; ++i) {
    std::string id = std::to_string(i);
    id.insert(id.begin(), 'p');
    append(s, {"    \"", id, "\": {\"op\": \"add\", \"inputs\": {\"a\": \"", prev, "\", \"b\": \"kd\"}},\n"});
    prev = id;
  }
  append(s, {"    \"surface\": {\"op\": \"phong\", \"inputs\": {\"diffuseColor\": \"", prev,
             "\", \"specularPower\": 16}}\n"});
  return s + "  },\n  \"output\": \"surface\"\n}\n";
}

}  // namespace fenyx::bench
