#include "layout/read_json.h"

#include <iterator>
#include <nlohmann/json.hpp>
#include <set>

namespace fenyx {

namespace {

using Json = nlohmann::json;

// Thrown by Reader::fail and caught by readLayoutJson alone: the document is read top-down and
// stops at its first problem, so each check stays one line instead of a chain of returns.
struct ReadFailure {
  std::string message;
};

std::string at(const std::string& pointer, const std::string& key) {
  return pointer + "/" + key;
}
std::string at(const std::string& pointer, size_t index) {
  return pointer + "/" + std::to_string(index);
}

[[noreturn]] void fail(const std::string& pointer, const std::string& message) {
  throw ReadFailure{"layout " + (pointer.empty() ? std::string("/") : pointer) + ": " + message};
}

const Json& field(const Json& object, const char* key, const std::string& pointer, const char* what) {
  auto it = object.find(key);
  if (it == object.end()) fail(at(pointer, key), std::string("missing required ") + what);
  return *it;
}

const Json& object(const Json& parent, const char* key, const std::string& pointer) {
  const Json& v = field(parent, key, pointer, "object");
  if (!v.is_object()) fail(at(pointer, key), "expected an object");
  return v;
}

const Json& array(const Json& parent, const char* key, const std::string& pointer) {
  const Json& v = field(parent, key, pointer, "array");
  if (!v.is_array()) fail(at(pointer, key), "expected an array");
  return v;
}

void requireObject(const Json& v, const std::string& pointer) {
  if (!v.is_object()) fail(pointer, "expected an object");
}

std::string string(const Json& parent, const char* key, const std::string& pointer) {
  const Json& v = field(parent, key, pointer, "string");
  if (!v.is_string() || v.get_ref<const std::string&>().empty())
    fail(at(pointer, key), "expected a non-empty string");
  return v.get<std::string>();
}

void expectString(const Json& parent, const char* key, const std::string& pointer,
                  const std::string& expected) {
  if (string(parent, key, pointer) != expected) fail(at(pointer, key), "expected \"" + expected + "\"");
}

uint32_t integer(const Json& parent, const char* key, const std::string& pointer) {
  const Json& v = field(parent, key, pointer, "integer");
  if (!v.is_number_unsigned() || v.get<uint64_t>() > UINT32_MAX)
    fail(at(pointer, key), "expected a non-negative integer");
  return v.get<uint32_t>();
}

double number(const Json& parent, const char* key, const std::string& pointer) {
  const Json& v = field(parent, key, pointer, "number");
  if (!v.is_number()) fail(at(pointer, key), "expected a number");
  return v.get<double>();
}

bool boolean(const Json& parent, const char* key, const std::string& pointer) {
  const Json& v = field(parent, key, pointer, "boolean");
  if (!v.is_boolean()) fail(at(pointer, key), "expected true or false");
  return v.get<bool>();
}

// "b2", "t0"...: the letter of the register class and its number.
uint32_t hlslRegister(const Json& parent, const std::string& pointer, char letter) {
  const std::string r = string(parent, "hlsl_register", pointer);
  const bool digits =
      r.size() > 1 && r.size() <= 10 && r.find_first_not_of("0123456789", 1) == std::string::npos;
  if (r[0] != letter || !digits)
    fail(at(pointer, "hlsl_register"), std::string("expected ") + letter + "<N>");
  return uint32_t(std::stoul(r.substr(1)));
}

// "stages": the names of the stages that declare a resource; `allowed` are the ones that may.
struct StageFlags {
  bool vertex = false, fragment = false, compute = false, tessControl = false, tessEvaluation = false,
       geometry = false;
};
StageFlags stages(const Json& parent, const std::string& pointer, std::initializer_list<Stage> allowed) {
  const Json& list = array(parent, "stages", pointer);
  StageFlags out;
  for (size_t i = 0; i < list.size(); ++i) {
    const Json& s = list[i];
    bool known = false;
    for (Stage stage : allowed) {
      if (s != stageInfo(stage).name) continue;
      known = true;
      (stage == Stage::Vertex           ? out.vertex
       : stage == Stage::Fragment       ? out.fragment
       : stage == Stage::Compute        ? out.compute
       : stage == Stage::TessControl    ? out.tessControl
       : stage == Stage::TessEvaluation ? out.tessEvaluation
                                        : out.geometry) = true;
    }
    if (!known) {
      std::string names;
      for (Stage stage : allowed)
        names += std::string(names.empty() ? "" : ", ") + "\"" + stageInfo(stage).name + "\"";
      fail(at(at(pointer, "stages"), i), "expected one of " + names);
    }
  }
  return out;
}

void readLights(const Json& doc, Layout& layout) {
  const Json& lights = object(doc, "lights", "");
  const std::string mode = string(lights, "mode", "/lights");
  if (mode == "dynamic") {
    layout.lights.dynamic = true;
    layout.lights.maxLights = integer(lights, "max_lights", "/lights");
  } else if (mode == "static") {
    layout.lights.dynamic = false;
    const Json& types = array(lights, "types", "/lights");
    for (size_t i = 0; i < types.size(); ++i) {
      const Json& t = types[i];
      const int code = t == "directional" ? lightTypeCode(LightType::Directional)
                       : t == "point"     ? lightTypeCode(LightType::Point)
                       : t == "spot"      ? lightTypeCode(LightType::Spot)
                                          : -1;
      if (code < 0) fail(at("/lights/types", i), "expected \"directional\", \"point\" or \"spot\"");
      layout.lights.staticTypes.push_back(code);
    }
  } else {
    fail("/lights/mode", "expected \"dynamic\" or \"static\"");
  }
}

void readTessellation(const Json& doc, Layout& layout) {
  const Json& t = object(doc, "tessellation", "");
  const std::string p = "/tessellation";
  TessellationConfig& config = layout.tessellation;
  config.enabled = true;
  expectString(t, "patch", p, "triangles");
  if (integer(t, "control_points", p) != 3) fail(at(p, "control_points"), "expected 3");
  expectString(t, "partitioning", p, "integer");
  config.lod = t.contains("lod");
  if (config.lod) {
    const Json& lod = object(t, "lod", p);
    config.near = number(lod, "near", p + "/lod");
    config.far = number(lod, "far", p + "/lod");
    config.maxFactor = number(lod, "max", p + "/lod");
    config.minFactor = number(lod, "min", p + "/lod");
  } else {
    config.factor = number(t, "factor", p);
  }
  config.displaced = boolean(t, "displaced", p);
}

// The stage list decides which stages run; it must be the list the model gives, each stage's files
// named after the first one's.
void readStages(const Json& doc, Layout& layout, std::string& fileBase) {
  const Json& list = array(doc, "stages", "");
  bool seen[6] = {};
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string p = at("/stages", i);
    requireObject(list[i], p);
    const std::string kind = string(list[i], "stage", p);
    bool known = false;
    for (int s = 0; s < 6; ++s)
      if (kind == stageInfo(Stage(s)).name) {
        if (seen[s]) fail(p, "a second " + kind + " stage");
        seen[s] = known = true;
      }
    if (!known) fail(at(p, "stage"), "unknown stage \"" + kind + "\"");
  }
  layout.postProcess = seen[int(Stage::Compute)];
  layout.geometry = seen[int(Stage::Geometry)];
  layout.tessellation.enabled = seen[int(Stage::TessControl)] || seen[int(Stage::TessEvaluation)];
  const std::vector<Stage> expected = layout.stages();
  std::string names;
  for (Stage s : expected) names += std::string(names.empty() ? "" : ", ") + stageInfo(s).name;
  if (list.size() != expected.size()) fail("/stages", "expected the stages " + names);
  for (size_t i = 0; i < expected.size(); ++i) {
    const std::string p = at("/stages", i);
    const StageInfo& info = stageInfo(expected[i]);
    if (list[i]["stage"] != info.name)
      fail(at(p, "stage"), "expected the stages " + names + ", in that order");
    expectString(list[i], "entry_point", p, kEntryPoint);
    if (i == 0) {
      const std::string glsl = string(list[i], "glsl", p), suffix = info.glslSource;
      if (glsl.size() <= suffix.size() ||
          glsl.compare(glsl.size() - suffix.size(), suffix.size(), suffix) != 0)
        fail(at(p, "glsl"), "expected NAME" + suffix);
      fileBase = glsl.substr(0, glsl.size() - suffix.size());
    }
    if (expected[i] == Stage::Compute) {
      const Json& size = array(list[i], "local_size", p);
      if (size != Json::array({kPostLocalSize, kPostLocalSize, 1}))
        fail(at(p, "local_size"),
             "expected [" + std::to_string(kPostLocalSize) + ", " + std::to_string(kPostLocalSize) + ", 1]");
    }
    expectString(list[i], "glsl", p, fileBase + info.glslSource);
    expectString(list[i], "hlsl", p, fileBase + info.hlslSource);
    expectString(list[i], "spirv_glsl", p, fileBase + info.glslSpirv);
    expectString(list[i], "spirv_hlsl", p, fileBase + info.hlslSpirv);
  }
}

// A material's vertex inputs are the mesh's three fields, the same in every layout; a
// post-process has none.
void readVertexInputs(const Json& doc, const Layout& layout) {
  const Json& list = array(doc, "vertex_inputs", "");
  const size_t count = layout.postProcess ? 0 : std::size(kVertexInputs);
  if (list.size() != count)
    fail("/vertex_inputs", layout.postProcess ? "expected none" : "expected position, normal and uv");
  for (size_t i = 0; i < count; ++i) {
    const std::string p = at("/vertex_inputs", i);
    const VertexInputInfo& v = kVertexInputs[i];
    requireObject(list[i], p);
    expectString(list[i], "name", p, v.name);
    if (integer(list[i], "location", p) != v.location)
      fail(at(p, "location"), "expected " + std::to_string(v.location));
    expectString(list[i], "type", p, v.type);
    expectString(list[i], "semantic", p, v.semantic);
  }
}

void readVaryings(const Json& doc, Layout& layout) {
  const Json& list = array(doc, "varyings", "");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string p = at("/varyings", i);
    requireObject(list[i], p);
    const uint32_t location = integer(list[i], "location", p);
    if (location >= uint32_t(kVaryingCount))
      fail(at(p, "location"), "no varying has location " + std::to_string(location));
    if (layout.varyings[location])
      fail(at(p, "location"), "location " + std::to_string(location) + " is used twice");
    expectString(list[i], "name", p, varyingName(int(location)));
    expectString(list[i], "type", p, varyingType(int(location)));
    layout.varyings[location] = true;
  }
  if (layout.geometry) array(doc, "geometry_inputs", "");  // what surfaceWrites gives back
}

void readMember(const Json& m, const std::string& p, const UniformBlock& block, BlockMember& out) {
  requireObject(m, p);
  out.name = string(m, "name", p);
  out.symbol = string(m, "symbol", p);
  out.type = string(m, "type", p);
  static const std::set<std::string> kTypes = {"float", "float2", "float3", "float4", "float4x4", "uint"};
  if (!kTypes.count(out.type))
    fail(at(p, "type"),
         "unsupported member type '" + out.type + "' (float, float2, float3, float4, float4x4, uint)");
  out.offset = integer(m, "offset", p);
  out.size = integer(m, "size", p);
  if (out.type == "float4x4") expectString(m, "matrix_layout", p, "row_major");
  if (m.contains("array_size")) {
    out.arraySize = integer(m, "array_size", p);
    out.arrayStride = integer(m, "array_stride", p);
    if (out.arraySize == 0) fail(at(p, "array_size"), "array_size must be at least 1");
  }
  if (uint64_t(out.offset) + out.size > block.size)
    fail(p, "member '" + out.name + "' ends at byte " + std::to_string(uint64_t(out.offset) + out.size) +
                ", past the end of block '" + block.name + "' (" + std::to_string(block.size) + " bytes)");
}

void readBlocks(const Json& doc, Layout& layout) {
  const Json& list = array(doc, "uniform_blocks", "");
  std::set<std::string> names;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string p = at("/uniform_blocks", i);
    requireObject(list[i], p);
    UniformBlock b;
    b.name = string(list[i], "name", p);
    if (!names.insert(b.name).second) fail(at(p, "name"), "uniform block '" + b.name + "' appears twice");
    b.set = integer(list[i], "set", p);
    b.binding = integer(list[i], "binding", p);
    b.hlslRegister = hlslRegister(list[i], p, 'b');
    b.size = integer(list[i], "size", p);
    const StageFlags s = stages(list[i], p,
                                {Stage::Vertex, Stage::TessControl, Stage::TessEvaluation, Stage::Geometry,
                                 Stage::Fragment, Stage::Compute});
    b.vertex = s.vertex, b.fragment = s.fragment, b.compute = s.compute, b.tessControl = s.tessControl,
    b.tessEvaluation = s.tessEvaluation, b.geometry = s.geometry;
    const Json& members = array(list[i], "members", p);
    std::set<std::string> memberNames;
    for (size_t j = 0; j < members.size(); ++j) {
      const std::string mp = at(at(p, "members"), j);
      BlockMember m;
      readMember(members[j], mp, b, m);
      if (!memberNames.insert(m.name).second) fail(at(mp, "name"), "member '" + m.name + "' appears twice");
      b.members.push_back(std::move(m));
    }
    layout.blocks.push_back(std::move(b));
  }
}

void readStorageImages(const Json& doc, Layout& layout) {
  const Json& list = array(doc, "storage_images", "");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string p = at("/storage_images", i);
    requireObject(list[i], p);
    StorageImage s;
    s.name = string(list[i], "name", p);
    s.symbol = string(list[i], "symbol", p);
    s.set = integer(list[i], "set", p);
    s.binding = integer(list[i], "binding", p);
    s.hlslRegister = hlslRegister(list[i], p, 'u');
    expectString(list[i], "format", p, "rgba8");
    const std::string access = string(list[i], "access", p);
    if (access != "read" && access != "write") fail(at(p, "access"), "expected \"read\" or \"write\"");
    s.write = access == "write";
    stages(list[i], p, {Stage::Compute});
    layout.storageImages.push_back(std::move(s));
  }
}

// Each texture has its sampler (NAME_sampler) in "samplers"; the model holds the pair as one.
void readTextures(const Json& doc, Layout& layout) {
  const Json& list = array(doc, "textures", "");
  std::set<std::string> names;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string p = at("/textures", i);
    requireObject(list[i], p);
    TextureBinding t;
    t.name = string(list[i], "name", p);
    if (!names.insert(t.name).second) fail(at(p, "name"), "texture '" + t.name + "' appears twice");
    t.symbol = string(list[i], "symbol", p);
    t.set = integer(list[i], "set", p);
    t.textureBinding = integer(list[i], "binding", p);
    t.hlslRegister = hlslRegister(list[i], p, 't');
    const StageFlags s = stages(list[i], p, {Stage::TessEvaluation, Stage::Fragment});
    t.fragment = s.fragment, t.tessEvaluation = s.tessEvaluation;
    if (list[i].contains("default")) t.defaultPath = string(list[i], "default", p);
    layout.textures.push_back(std::move(t));
  }
  const Json& samplers = array(doc, "samplers", "");
  if (samplers.size() != layout.textures.size()) fail("/samplers", "expected one sampler for each texture");
  for (size_t i = 0; i < samplers.size(); ++i) {
    const std::string p = at("/samplers", i);
    requireObject(samplers[i], p);
    TextureBinding& t = layout.textures[i];
    expectString(samplers[i], "texture", p, t.name);
    expectString(samplers[i], "name", p, t.name + "_sampler");
    t.samplerSymbol = string(samplers[i], "symbol", p);
    if (integer(samplers[i], "set", p) != t.set) fail(at(p, "set"), "expected its texture's set");
    t.samplerBinding = integer(samplers[i], "binding", p);
    if (hlslRegister(samplers[i], p, 's') != t.hlslRegister)
      fail(at(p, "hlsl_register"), "expected s" + std::to_string(t.hlslRegister) + ", its texture's number");
    expectString(samplers[i], "filter", p, "linear");
    expectString(samplers[i], "address_mode", p, "repeat");
  }
}

Layout readDocument(const Json& doc, std::string& fileBase) {
  if (!doc.is_object()) fail("", "expected a JSON object");
  auto version = doc.find("fenyx_layout");
  if (version == doc.end() || !version->is_number_unsigned() || *version != 1)
    fail("/fenyx_layout", "expected the integer 1");
  Layout layout;
  // The readers this one replaced took a layout without "kind" as a material's; so does this one.
  const std::string kind = doc.contains("kind") ? string(doc, "kind", "") : "material";
  if (kind != "material" && kind != "post_process")
    fail("/kind", "expected \"material\" or \"post_process\"");
  layout.material = string(doc, "material", "");
  readStages(doc, layout, fileBase);
  if (layout.postProcess != (kind == "post_process"))
    fail("/stages", layout.postProcess ? "a compute stage in a material's layout"
                                       : "a post-process has exactly one stage, compute");
  if (!layout.postProcess) readLights(doc, layout);
  if (doc.contains("sprites")) {
    const Json& sprites = object(doc, "sprites", "");
    expectString(sprites, "primitive", "/sprites", "points");
    layout.sprites = true;
    layout.spriteSize = number(sprites, "size", "/sprites");
    if (!layout.geometry) fail("/sprites", "sprites need a geometry stage");
  }
  if (layout.tessellation.enabled) readTessellation(doc, layout);
  readVertexInputs(doc, layout);
  readVaryings(doc, layout);
  readBlocks(doc, layout);
  if (layout.postProcess) readStorageImages(doc, layout);
  readTextures(doc, layout);
  return layout;
}

}  // namespace

LayoutReadResult readLayoutJson(std::string_view text) {
  LayoutReadResult result;
  const Json doc = Json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) {
    result.error = "layout /: not valid JSON";
    return result;
  }
  try {
    result.layout = readDocument(doc, result.fileBase);
  } catch (const ReadFailure& f) {
    result.error = f.message;
    result.fileBase.clear();
  }
  return result;
}

}  // namespace fenyx
