#include "layout/read_json.h"

#include <iterator>
#include <map>
#include <set>

#include "base/json.h"
#include "base/names.h"
#include "base/variant_names.h"

namespace fenyx {

namespace {

using Json = JsonValue;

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
  const Json* v = object.find(key);
  if (!v) fail(at(pointer, key), std::string("missing required ") + what);
  return *v;
}

bool has(const Json& object, std::string_view key) {
  return object.find(key) != nullptr;
}

// A value that is this string (false for a value of any other kind).
bool is(const Json& v, std::string_view text) {
  return v.isString() && v.string == text;
}

// A JSON number written as an integer, within [low, UINT32_MAX].
bool isUint32(const Json& v, double low = 0) {
  return v.isNumber() && v.isInteger && v.number >= low && v.number <= double(UINT32_MAX);
}

const Json& object(const Json& parent, const char* key, const std::string& pointer) {
  const Json& v = field(parent, key, pointer, "object");
  if (!v.isObject()) fail(at(pointer, key), "expected an object");
  return v;
}

const Json& array(const Json& parent, const char* key, const std::string& pointer) {
  const Json& v = field(parent, key, pointer, "array");
  if (!v.isArray()) fail(at(pointer, key), "expected an array");
  return v;
}

void requireObject(const Json& v, const std::string& pointer) {
  if (!v.isObject()) fail(pointer, "expected an object");
}

std::string string(const Json& parent, const char* key, const std::string& pointer) {
  const Json& v = field(parent, key, pointer, "string");
  if (!v.isString() || v.string.empty()) fail(at(pointer, key), "expected a non-empty string");
  return v.string;
}

void expectString(const Json& parent, const char* key, const std::string& pointer,
                  const std::string& expected) {
  if (string(parent, key, pointer) != expected) fail(at(pointer, key), "expected \"" + expected + "\"");
}

uint32_t integer(const Json& parent, const char* key, const std::string& pointer) {
  const Json& v = field(parent, key, pointer, "integer");
  if (!isUint32(v)) fail(at(pointer, key), "expected a non-negative integer");
  return uint32_t(v.number);
}

double number(const Json& parent, const char* key, const std::string& pointer) {
  const Json& v = field(parent, key, pointer, "number");
  if (!v.isNumber()) fail(at(pointer, key), "expected a number");
  return v.number;
}

bool boolean(const Json& parent, const char* key, const std::string& pointer) {
  const Json& v = field(parent, key, pointer, "boolean");
  if (v.kind != Json::Kind::Bool) fail(at(pointer, key), "expected true or false");
  return v.boolean;
}

// The optional fields: what fenyx writes always, a layout written by hand may leave out.
std::string optionalString(const Json& parent, const char* key, const std::string& pointer,
                           const std::string& absent) {
  return has(parent, key) ? string(parent, key, pointer) : absent;
}
uint32_t optionalInteger(const Json& parent, const char* key, const std::string& pointer, uint32_t absent) {
  return has(parent, key) ? integer(parent, key, pointer) : absent;
}

// "b2", "t0"...: the letter of the register class and its number (0 when absent).
uint32_t hlslRegister(const Json& parent, const std::string& pointer, char letter) {
  if (!has(parent, "hlsl_register")) return 0;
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
  for (size_t i = 0; i < list.items.size(); ++i) {
    const Json& s = list.items[i];
    bool known = false;
    for (Stage stage : allowed) {
      if (!is(s, stageInfo(stage).name)) continue;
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

// Absent: the default dynamic array (a layout written by hand for shaders without lights).
void readLights(const Json& doc, Layout& layout) {
  if (!has(doc, "lights")) return;
  const Json& lights = object(doc, "lights", "");
  const std::string mode = string(lights, "mode", "/lights");
  if (mode == "dynamic") {
    layout.lights.dynamic = true;
    layout.lights.maxLights = integer(lights, "max_lights", "/lights");
  } else if (mode == "static") {
    layout.lights.dynamic = false;
    const Json& types = array(lights, "types", "/lights");
    for (size_t i = 0; i < types.items.size(); ++i) {
      bool known = false;
      for (LightType t : kLightTypes)
        if (is(types.items[i], lightTypeName(t))) {
          layout.lights.staticTypes.push_back(t);
          known = true;
        }
      if (!known) fail(at("/lights/types", i), "expected \"directional\", \"point\" or \"spot\"");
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
  config.lod = has(t, "lod");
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

StaticValues staticValuesOf(const Layout& layout) {
  StaticValues values;
  for (const Layout::StaticValue& v : layout.staticValues) values.emplace_back(v.name, v.value);
  return values;
}

// A variant of a material with static parameters (docs/formats.md, "Static switches and
// variants"): "variant" is the key its "static" values make, in their order, so the two cannot
// disagree; a value is true or false, or an enum value's name.
void readVariant(const Json& doc, Layout& layout) {
  if (!has(doc, "variant") && !has(doc, "static")) return;
  const std::string key = string(doc, "variant", "");
  const Json& values = object(doc, "static", "");
  if (values.members.empty()) fail("/static", "expected one value per static parameter");
  for (const auto& [name, value] : values.members) {
    const std::string p = at("/static", name);
    if (!isIdentifier(name)) fail(p, "expected a parameter name ([A-Za-z_][A-Za-z0-9_]*)");
    Layout::StaticValue v{name, "", value.kind == Json::Kind::Bool};
    if (v.isBool)
      v.value = value.boolean ? "true" : "false";
    else if (value.isString() && isIdentifier(value.string))
      v.value = value.string;
    else
      fail(p, "expected true, false or an enum value's name");
    layout.staticValues.push_back(std::move(v));
  }
  const std::string expected = variantKey(staticValuesOf(layout));
  if (key != expected) fail("/variant", "expected \"" + expected + "\", the key of \"static\"");
  layout.variantKey = key;
}

// The stem a variant's own files have: "NAME.quality-high.use_normal_map-true".
std::string variantStem(const Layout& layout) {
  return fenyx::variantStem(layout.material, staticValuesOf(layout));
}

// The stage list decides which stages run, in pipeline order. Each stage names its entry point; the
// file names are optional (a layout written by hand for SPIR-V of its own); where the first stage
// names its GLSL file NAME.suffix, those given are checked to be named after NAME.
void readStages(const Json& doc, Layout& layout, std::string& fileBase) {
  const Json& list = array(doc, "stages", "");
  bool seen[kStageCount] = {};
  for (size_t i = 0; i < list.items.size(); ++i) {
    const std::string p = at("/stages", i);
    requireObject(list.items[i], p);
    const std::string kind = string(list.items[i], "stage", p);
    bool known = false;
    for (size_t s = 0; s < kStageCount; ++s)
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
  if (list.items.size() != expected.size()) fail("/stages", "expected the stages " + names);
  // NAME is known from the first file name the first stage gives (a layout of one target lists
  // that target's files only).
  // Each stage's file keys and the suffix after NAME each one has: the languages' sources, then
  // the SPIR-V of the Vulkan ones, then Metal's source where Metal has the stage.
  auto filesOf = [](Stage stage) {
    std::vector<std::pair<std::string, std::string>> files;
    for (Language l : kLanguages) files.push_back({languageInfo(l).target, sourceFileName("", l, stage)});
    for (Language l : {Language::Glsl, Language::Hlsl})
      files.push_back({std::string("spirv_") + languageInfo(l).target, spirvFileName("", l, stage)});
    if (stageInfo(stage).mslSource) files.push_back({kMslTarget, stageInfo(stage).mslSource});
    return files;
  };
  std::string nameKey, nameSuffix;
  for (const auto& [key, suffix] : filesOf(expected[0]))
    if (nameKey.empty() && has(list.items[0], key.c_str())) nameKey = key, nameSuffix = suffix;
  const bool named = !nameKey.empty();
  if (named) {  // the targets whose files are listed (so that layoutJson writes the same bytes again)
    layout.targets.glsl = has(list.items[0], "glsl") || has(list.items[0], "spirv_glsl");
    layout.targets.hlsl = has(list.items[0], "hlsl") || has(list.items[0], "spirv_hlsl");
    for (Language l : {Language::Glsl410, Language::Glsl330, Language::Essl300})
      layout.targets[l] = has(list.items[0], languageInfo(l).target);
    layout.targets.msl = has(list.items[0], kMslTarget);
  }
  for (size_t i = 0; i < expected.size(); ++i) {
    const std::string p = at("/stages", i);
    const StageInfo& info = stageInfo(expected[i]);
    if (string(list.items[i], "stage", p) != info.name)
      fail(at(p, "stage"), "expected the stages " + names + ", in that order");
    layout.entryPoints[size_t(expected[i])] = string(list.items[i], "entry_point", p);
    if (i == 0 && named && !layout.staticValues.empty()) {
      fileBase = variantStem(layout);  // its first file may be another variant's (shared)
    } else if (i == 0 && named) {
      const std::string file = string(list.items[i], nameKey.c_str(), p), suffix = nameSuffix;
      if (file.size() <= suffix.size() ||
          file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0)
        fail(at(p, nameKey), "expected NAME" + suffix);
      fileBase = file.substr(0, file.size() - suffix.size());
    }
    if (expected[i] == Stage::Compute) {
      const Json& size = array(list.items[i], "local_size", p);
      if (size.items.size() != 3) fail(at(p, "local_size"), "expected an array of 3 positive integers");
      for (size_t k = 0; k < 3; ++k) {
        const Json& n = size.items[k];
        if (!isUint32(n, 1)) fail(at(at(p, "local_size"), k), "expected a positive integer");
        layout.localSize[k] = uint32_t(n.number);
      }
    }
    // Each file name is optional; given, it is NAME and the stage's suffix.
    if (named && has(list.items[i], kMslTarget) && !info.mslSource)
      fail(at(p, kMslTarget),
           std::string("Metal has no ") + info.name + " stage (docs/formats.md, \"Metal (MSL)\")");
    for (const auto& [key, suffix] : filesOf(expected[i])) {
      if (!named || !has(list.items[i], key.c_str())) continue;
      if (layout.staticValues.empty()) {
        expectString(list.items[i], key.c_str(), p, fileBase + suffix);
        continue;
      }
      // A variant's file is its own, or an earlier variant's of the same bytes (Layout::sharedFiles).
      const std::string file = string(list.items[i], key.c_str(), p), own = fileBase + suffix;
      const std::string sibling = layout.material + ".";
      if (file == own) continue;
      if (file.size() <= sibling.size() + suffix.size() || !file.starts_with(sibling) ||
          !file.ends_with(suffix))
        fail(at(p, key), "expected \"" + own + "\" or another variant's " + layout.material + ".*" + suffix);
      layout.sharedFiles[own] = file;
    }
  }
}

// The render state: blend and cull by name (the factors fenyx writes beside them follow from the
// name and are checked to agree, so a hand-edited factor is not silently ignored), the flags optional.
void readRenderState(const Json& doc, Layout& layout) {
  if (!has(doc, "render_state")) return;
  if (layout.postProcess) fail("/render_state", "a post-process has no render state");
  const Json& r = object(doc, "render_state", "");
  const std::string p = "/render_state";
  RenderState state;
  const std::optional<BlendMode> blend = parseBlendMode(string(r, "blend", p));
  if (!blend) fail(at(p, "blend"), "expected \"opaque\", \"masked\", \"blend\" or \"additive\"");
  state.setBlend(*blend);
  if (has(r, "premultiplied")) state.premultiplied = boolean(r, "premultiplied", p);
  if (has(r, "alpha_cutoff")) {
    state.alphaCutoff = number(r, "alpha_cutoff", p);
    if (!(state.alphaCutoff >= 0 && state.alphaCutoff <= 1)) fail(at(p, "alpha_cutoff"), "expected 0 to 1");
  }
  if (has(r, "cull")) {
    const std::optional<CullMode> cull = parseCullMode(string(r, "cull", p));
    if (!cull) fail(at(p, "cull"), "expected \"none\", \"back\" or \"front\"");
    state.cull = *cull;
  }
  if (has(r, "front_face")) expectString(r, "front_face", p, "counter_clockwise");
  if (has(r, "depth_compare")) expectString(r, "depth_compare", p, "less");
  if (has(r, "double_sided")) state.doubleSided = boolean(r, "double_sided", p);
  if (has(r, "depth_test")) state.depthTest = boolean(r, "depth_test", p);
  if (has(r, "depth_write")) state.depthWrite = boolean(r, "depth_write", p);
  for (const char* key : {"color_blend", "alpha_blend"}) {
    if (!has(r, key)) continue;
    const BlendEquation e = std::string_view(key) == "color_blend" ? state.color() : state.alpha();
    const Json& eq = object(r, key, p);
    expectString(eq, "src", at(p, key), std::string(blendFactorName(e.src)));
    expectString(eq, "dst", at(p, key), std::string(blendFactorName(e.dst)));
    if (has(eq, "op")) expectString(eq, "op", at(p, key), "add");
  }
  layout.renderState = state;
}

// A material's vertex inputs are fields of the mesh's vertex, each at most once, at locations of
// their own, in any order (fenyx writes meshVertexInputs(layout)); a post-process has none.
void readVertexInputs(const Json& doc, Layout& layout) {
  if (!has(doc, "vertex_inputs")) return;  // none
  const Json& list = array(doc, "vertex_inputs", "");
  if (layout.postProcess && !list.items.empty()) fail("/vertex_inputs", "expected none");
  const std::vector<VertexInput>& mesh = meshAttributes();
  std::set<std::string> names;
  std::set<uint32_t> locations;
  for (size_t i = 0; i < list.items.size(); ++i) {
    const std::string p = at("/vertex_inputs", i);
    requireObject(list.items[i], p);
    VertexInput v;
    v.name = string(list.items[i], "name", p);
    const VertexInput* field = nullptr;
    for (const VertexInput& m : mesh)
      if (m.name == v.name) field = &m;
    if (!field)
      fail(at(p, "name"), "unknown vertex input '" + v.name +
                              "' (the mesh provides position, normal, uv, tangent, color and uv1)");
    v.location = integer(list.items[i], "location", p);
    const std::string type = string(list.items[i], "type", p);
    if (type != typeName(field->type))
      fail(at(p, "type"),
           "vertex input '" + v.name + "' must be " + std::string(typeName(field->type)) + ", got " + type);
    v.type = field->type;
    v.semantic = optionalString(list.items[i], "semantic", p, "");
    if (!names.insert(v.name).second) fail(p, "vertex input '" + v.name + "' appears twice");
    if (!locations.insert(v.location).second)
      fail(at(p, "location"), "location " + std::to_string(v.location) + " is used twice");
    layout.vertexInputs.push_back(std::move(v));
  }
}

// Optional: what the engine-facing description of the fragment stage's inputs says.
void readVaryings(const Json& doc, Layout& layout) {
  if (!has(doc, "varyings")) return;
  const Json& list = array(doc, "varyings", "");
  for (size_t i = 0; i < list.items.size(); ++i) {
    const std::string p = at("/varyings", i);
    requireObject(list.items[i], p);
    const uint32_t location = integer(list.items[i], "location", p);
    if (location >= uint32_t(kVaryingCount))
      fail(at(p, "location"), "no varying has location " + std::to_string(location));
    if (layout.varyings[location])
      fail(at(p, "location"), "location " + std::to_string(location) + " is used twice");
    expectString(list.items[i], "name", p, varyingName(int(location)));
    expectString(list.items[i], "type", p, varyingType(int(location)));
    layout.varyings[location] = true;
  }
  if (layout.geometry) array(doc, "geometry_inputs", "");  // what surfaceWrites gives back
}

// A member's type, offset and array fix the bytes it takes; "size", where given, is at least that.
void readMember(const Json& m, const std::string& p, const UniformBlock& block, BlockMember& out) {
  requireObject(m, p);
  out.name = string(m, "name", p);
  out.symbol = optionalString(m, "symbol", p, out.name);
  const std::string type = string(m, "type", p);
  const std::optional<Type> parsed = parseMemberTypeName(type);
  if (!parsed)
    fail(at(p, "type"), "unsupported member type '" + type +
                            "' (float, int, uint or bool scalars and 2-4 vectors, float3x3 or float4x4)");
  out.type = *parsed;
  out.offset = integer(m, "offset", p);
  if (out.offset % 4 != 0) fail(at(p, "offset"), "offset is not a multiple of 4");
  const uint32_t elementBytes = uint32_t(memberBytes(out.type));
  if (has(m, "array_size")) {
    out.arraySize = integer(m, "array_size", p);
    out.arrayStride = integer(m, "array_stride", p);
    if (out.arraySize == 0) fail(at(p, "array_size"), "array_size must be at least 1");
    if (out.arrayStride < elementBytes || out.arrayStride % 4 != 0)
      fail(at(p, "array_stride"),
           "array_stride must be a multiple of 4 and at least " + std::to_string(elementBytes));
  }
  if (isMatrix(out.type)) {
    // GLSL and HLSL both default to column-major packing.
    const std::string matrix = optionalString(m, "matrix_layout", p, "column_major");
    if (matrix != "row_major" && matrix != "column_major")
      fail(at(p, "matrix_layout"), "expected \"row_major\" or \"column_major\"");
    out.rowMajor = matrix == "row_major";
  }
  const uint64_t footprint = uint64_t(out.arraySize ? out.arraySize - 1 : 0) * out.arrayStride + elementBytes;
  out.size = has(m, "size") ? integer(m, "size", p) : uint32_t(std::min<uint64_t>(footprint, UINT32_MAX));
  if (out.size < footprint)
    fail(at(p, "size"), "size " + std::to_string(out.size) + " is smaller than the " +
                            std::to_string(footprint) + " bytes its type takes");
  if (uint64_t(out.offset) + out.size > block.size)
    fail(p, "member '" + out.name + "' ends at byte " + std::to_string(uint64_t(out.offset) + out.size) +
                ", past the end of block '" + block.name + "' (" + std::to_string(block.size) + " bytes)");
}

void readBlocks(const Json& doc, Layout& layout) {
  const Json& list = array(doc, "uniform_blocks", "");
  std::set<std::string> names;
  for (size_t i = 0; i < list.items.size(); ++i) {
    const std::string p = at("/uniform_blocks", i);
    requireObject(list.items[i], p);
    UniformBlock b;
    b.name = string(list.items[i], "name", p);
    if (!names.insert(b.name).second) fail(at(p, "name"), "uniform block '" + b.name + "' appears twice");
    b.set = optionalInteger(list.items[i], "set", p, 0);
    b.binding = integer(list.items[i], "binding", p);
    b.hlslRegister = hlslRegister(list.items[i], p, 'b');
    b.mslBuffer = optionalInteger(list.items[i], "msl_buffer", p, b.binding);
    b.glBinding = optionalInteger(list.items[i], "gl_binding", p, b.binding);
    b.size = integer(list.items[i], "size", p);
    if (b.size == 0) fail(at(p, "size"), "a uniform block cannot be empty");
    // A post-process's blocks are its compute stage's; a material's are its graphics stages'.
    const StageFlags s = layout.postProcess
                             ? stages(list.items[i], p, {Stage::Compute})
                             : stages(list.items[i], p,
                                      {Stage::Vertex, Stage::TessControl, Stage::TessEvaluation,
                                       Stage::Geometry, Stage::Fragment});
    b.vertex = s.vertex, b.fragment = s.fragment, b.compute = s.compute, b.tessControl = s.tessControl,
    b.tessEvaluation = s.tessEvaluation, b.geometry = s.geometry;
    const Json& members = array(list.items[i], "members", p);
    std::set<std::string> memberNames;
    for (size_t j = 0; j < members.items.size(); ++j) {
      const std::string mp = at(at(p, "members"), j);
      BlockMember m;
      readMember(members.items[j], mp, b, m);
      if (!memberNames.insert(m.name).second) fail(at(mp, "name"), "member '" + m.name + "' appears twice");
      b.members.push_back(std::move(m));
    }
    layout.blocks.push_back(std::move(b));
  }
}

// The two storage images, by name: what each is bound to is fixed (source = the rendered image,
// target = the image read back), so the access each may have is fixed too.
void readStorageImages(const Json& doc, Layout& layout) {
  const Json& list = array(doc, "storage_images", "");
  bool have[2] = {};
  for (size_t i = 0; i < list.items.size(); ++i) {
    const std::string p = at("/storage_images", i);
    requireObject(list.items[i], p);
    StorageImage s;
    s.name = string(list.items[i], "name", p);
    if (s.name != "source" && s.name != "target")
      fail(at(p, "name"),
           "unknown storage image '" + s.name + "' (a post-process reads 'source' and writes 'target')");
    s.write = s.name == "target";
    if (have[s.write]) fail(at(p, "name"), "storage image '" + s.name + "' appears twice");
    have[s.write] = true;
    s.symbol = optionalString(list.items[i], "symbol", p, s.name);
    s.set = optionalInteger(list.items[i], "set", p, 0);
    s.binding = integer(list.items[i], "binding", p);
    s.hlslRegister = hlslRegister(list.items[i], p, 'u');
    s.mslTexture = optionalInteger(list.items[i], "msl_texture", p, s.binding);
    expectString(list.items[i], "format", p, "rgba8");
    const std::string access = string(list.items[i], "access", p), expected = s.write ? "write" : "read";
    if (access != expected)
      fail(at(p, "access"),
           "storage image '" + s.name + "' must be \"" + expected + "\", got \"" + access + "\"");
    s.compute = stages(list.items[i], p, {Stage::Compute}).compute;
    layout.storageImages.push_back(std::move(s));
  }
  if (!have[0]) fail("/storage_images", "no 'source' storage image");
  if (!have[1]) fail("/storage_images", "no 'target' storage image");
}

// Every resource a stage declares has a binding of its own in its set (what is declared by no stage
// is listed but bound to nothing). Checked after reading, in document order of the kinds.
void checkBindings(const Layout& layout) {
  std::map<std::pair<uint32_t, uint32_t>, std::string> used;
  auto claim = [&](bool bound, uint32_t set, uint32_t binding, const std::string& pointer) {
    if (!bound) return;
    auto [it, inserted] = used.emplace(std::make_pair(set, binding), pointer);
    if (!inserted)
      fail(at(pointer, "binding"),
           "binding " + std::to_string(binding) + " is already used by " + it->second);
  };
  for (size_t i = 0; i < layout.blocks.size(); ++i) {
    const UniformBlock& b = layout.blocks[i];
    claim(b.vertex || b.fragment || b.compute || b.tessControl || b.tessEvaluation || b.geometry, b.set,
          b.binding, at("/uniform_blocks", i));
  }
  for (size_t i = 0; i < layout.storageImages.size(); ++i) {
    const StorageImage& s = layout.storageImages[i];
    claim(s.compute, s.set, s.binding, at("/storage_images", i));
  }
  for (size_t i = 0; i < layout.textures.size(); ++i) {
    const TextureBinding& t = layout.textures[i];
    claim(t.fragment || t.tessEvaluation, t.set, t.textureBinding, at("/textures", i));
  }
  for (size_t i = 0; i < layout.textures.size(); ++i) {
    const TextureBinding& t = layout.textures[i];
    claim(t.fragment || t.tessEvaluation, t.set, t.samplerBinding, at("/samplers", i));
  }
}

// Metal's argument tables: no two buffers (the blocks and the vertex buffer), textures (the
// textures and storage images) or samplers share an index. The fields are optional (fenyx writes
// them for the msl target only); absent, they take fenyx's rule. Checked when the stages name
// Metal files.
void checkMslIndices(const Layout& layout) {
  std::map<std::pair<char, uint32_t>, std::string> used;
  auto claim = [&](char table, uint32_t index, const std::string& pointer, const char* key) {
    auto [it, inserted] = used.emplace(std::make_pair(table, index), pointer);
    if (!inserted)
      fail(at(pointer, key), std::string(key) + " " + std::to_string(index) + " is already used by " +
                                 (it->second.empty() ? "/msl_vertex_buffer" : it->second));
  };
  if (!layout.postProcess) claim('b', layout.mslVertexBuffer, "", "msl_vertex_buffer");
  for (size_t i = 0; i < layout.blocks.size(); ++i)
    claim('b', layout.blocks[i].mslBuffer, at("/uniform_blocks", i), "msl_buffer");
  for (size_t i = 0; i < layout.storageImages.size(); ++i)
    claim('t', layout.storageImages[i].mslTexture, at("/storage_images", i), "msl_texture");
  for (size_t i = 0; i < layout.textures.size(); ++i)
    claim('t', layout.textures[i].mslTexture, at("/textures", i), "msl_texture");
  for (size_t i = 0; i < layout.textures.size(); ++i)
    claim('s', layout.textures[i].mslSampler, at("/samplers", i), "msl_sampler");
}

// A sampler's filter, address_mode (one mode, or a pair [u, v]) and mipmaps; absent ones take
// formats-v1's defaults (linear, repeat, no mipmaps), as a layout written before them says.
void readSamplerState(const Json& s, const std::string& p, TextureSampling& out) {
  const std::string filter = optionalString(s, "filter", p, "linear");
  const auto f = parseTextureFilter(filter);
  if (!f) fail(at(p, "filter"), "unsupported filter '" + filter + "' (linear or nearest)");
  out.filter = *f;
  auto wrap = [](const Json& v, const std::string& pointer) {
    const auto w = v.isString() ? parseTextureWrap(v.string) : std::nullopt;
    if (!w) fail(pointer, "expected an address mode (repeat, clamp or mirror)");
    return *w;
  };
  if (const Json* mode = s.find("address_mode")) {
    if (mode->isArray()) {
      if (mode->items.size() != 2) fail(at(p, "address_mode"), "expected one address mode or a pair [u, v]");
      out.wrapU = wrap(mode->items[0], at(at(p, "address_mode"), 0));
      out.wrapV = wrap(mode->items[1], at(at(p, "address_mode"), 1));
    } else {
      out.wrapU = out.wrapV = wrap(*mode, at(p, "address_mode"));
    }
  }
  if (has(s, "mipmaps")) out.mipmaps = boolean(s, "mipmaps", p);
}

// The uniforms outside blocks that the OpenGL ES dialect declares: only fenyxViewportHeight, the
// render target's height that flips frag_coord (docs/formats.md, "OpenGL and OpenGL ES").
void readGlUniforms(const Json& doc, Layout& layout) {
  if (!has(doc, "gl_uniforms")) return;
  const Json& list = array(doc, "gl_uniforms", "");
  if (list.items.size() != 1) fail("/gl_uniforms", "expected one uniform, fenyxViewportHeight");
  const std::string p = at("/gl_uniforms", size_t(0));
  requireObject(list.items[0], p);
  expectString(list.items[0], "name", p, "fenyxViewportHeight");
  expectString(list.items[0], "type", p, "float");
  expectString(list.items[0], "value", p, "viewport_height");
  stages(list.items[0], p, {Stage::Fragment});
  layout.readsFragCoord = true;
}

// Each texture has its sampler (NAME_sampler) in "samplers"; the model holds the pair as one.
void readTextures(const Json& doc, Layout& layout) {
  const Json& list = array(doc, "textures", "");
  std::set<std::string> names;
  for (size_t i = 0; i < list.items.size(); ++i) {
    const std::string p = at("/textures", i);
    requireObject(list.items[i], p);
    TextureBinding t;
    t.name = string(list.items[i], "name", p);
    if (!names.insert(t.name).second) fail(at(p, "name"), "texture '" + t.name + "' appears twice");
    t.symbol = optionalString(list.items[i], "symbol", p, t.name);
    t.set = optionalInteger(list.items[i], "set", p, 0);
    t.textureBinding = integer(list.items[i], "binding", p);
    t.hlslRegister = hlslRegister(list.items[i], p, 't');
    t.mslTexture = optionalInteger(list.items[i], "msl_texture", p, uint32_t(i));
    t.glUnit = optionalInteger(list.items[i], "gl_unit", p, uint32_t(i));
    const StageFlags s = stages(list.items[i], p, {Stage::TessEvaluation, Stage::Fragment});
    t.fragment = s.fragment, t.tessEvaluation = s.tessEvaluation;
    if (has(list.items[i], "default")) t.defaultPath = string(list.items[i], "default", p);
    if (has(list.items[i], "color_space")) {
      const std::string cs = string(list.items[i], "color_space", p);
      const auto c = parseColorSpace(cs);
      if (!c) fail(at(p, "color_space"), "unsupported colour space '" + cs + "' (linear or srgb)");
      t.sampling.colorSpace = *c;
    }
    layout.textures.push_back(std::move(t));
  }
  const Json& samplers = array(doc, "samplers", "");
  if (samplers.items.size() != layout.textures.size())
    fail("/samplers", "expected one sampler for each texture");
  for (size_t i = 0; i < samplers.items.size(); ++i) {
    const std::string p = at("/samplers", i);
    requireObject(samplers.items[i], p);
    TextureBinding& t = layout.textures[i];
    expectString(samplers.items[i], "texture", p, t.name);
    expectString(samplers.items[i], "name", p, t.name + "_sampler");
    t.samplerSymbol = optionalString(samplers.items[i], "symbol", p, t.name + "_sampler");
    if (optionalInteger(samplers.items[i], "set", p, 0) != t.set)
      fail(at(p, "set"), "expected its texture's set");
    t.samplerBinding = integer(samplers.items[i], "binding", p);
    t.samplerHlslRegister = hlslRegister(samplers.items[i], p, 's');
    t.mslSampler = optionalInteger(samplers.items[i], "msl_sampler", p, uint32_t(i));
    readSamplerState(samplers.items[i], p, t.sampling);
  }
}

Layout readDocument(const Json& doc, std::string& fileBase) {
  if (!doc.isObject()) fail("", "expected a JSON object");
  const Json* version = doc.find("fenyx_layout");
  if (!version || !isUint32(*version) || version->number != 1)
    fail("/fenyx_layout", "expected the integer 1");
  Layout layout;
  // The readers this one replaced took a layout without "kind" as a material's; so does this one.
  const std::string kind = has(doc, "kind") ? string(doc, "kind", "") : "material";
  if (kind != "material" && kind != "post_process")
    fail("/kind", "expected \"material\" or \"post_process\"");
  layout.material = string(doc, "material", "");
  readVariant(doc, layout);
  readStages(doc, layout, fileBase);
  if (layout.postProcess != (kind == "post_process"))
    fail("/stages", layout.postProcess ? "a compute stage in a material's layout"
                                       : "a post-process has exactly one stage, compute");
  if (!layout.postProcess) readLights(doc, layout);
  if (has(doc, "sprites")) {
    const Json& sprites = object(doc, "sprites", "");
    expectString(sprites, "primitive", "/sprites", "points");
    layout.sprites = true;
    layout.spriteSize = number(sprites, "size", "/sprites");
    if (!layout.geometry) fail("/sprites", "sprites need a geometry stage");
  }
  if (layout.tessellation.enabled) readTessellation(doc, layout);
  readRenderState(doc, layout);
  if (!layout.postProcess)
    layout.mslVertexBuffer = optionalInteger(doc, "msl_vertex_buffer", "", kMslVertexBuffer);
  readVertexInputs(doc, layout);
  readVaryings(doc, layout);
  readBlocks(doc, layout);
  if (layout.postProcess) readStorageImages(doc, layout);
  readTextures(doc, layout);
  readGlUniforms(doc, layout);
  checkBindings(layout);
  if (layout.targets.msl) checkMslIndices(layout);  // a layout for Vulkan alone may use any bindings
  return layout;
}

}  // namespace

LayoutReadResult readLayoutJson(std::string_view text) {
  LayoutReadResult result;
  // The one JSON parser: a duplicate key, a NUL byte or nesting past its bound is an error here as
  // in every other document, not a value silently dropped.
  const JsonParseResult parsed = parseJson(text);
  if (!parsed.value) {
    result.error =
        "layout " + (parsed.pointer.empty() ? std::string("/") : parsed.pointer) + ": " + parsed.error;
    return result;
  }
  try {
    result.layout = readDocument(*parsed.value, result.fileBase);
  } catch (const ReadFailure& f) {
    result.error = f.message;
    result.fileBase.clear();
  }
  return result;
}

}  // namespace fenyx
