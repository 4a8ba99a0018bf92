#include "driver/instance.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "base/input_file.h"
#include "base/json.h"
#include "base/names.h"
#include "layout/uniform_bytes.h"

namespace fenyx {

namespace {

constexpr uint64_t kMaxInstanceBytes = 64u << 20;  // as a graph (docs/formats.md, "Limits")
constexpr const char* kInstanceKind = "material_instance";

std::string inQuotes(const std::string& s) {
  return "'" + s + "'";
}

// "a, b, c" of the base's parameters of one kind (textures, or numbers), for diagnostics.
std::string parameterNames(const Material& m, bool textures) {
  std::string names;
  for (const ir::Parameter& p : m.module.parameters)
    if ((p.type == Type::Texture2D) == textures) names += (names.empty() ? "" : ", ") + p.name;
  return names.empty() ? "none" : names;
}

std::optional<size_t> parameterIndex(const Material& m, const std::string& name) {
  for (size_t i = 0; i < m.module.parameters.size(); ++i)
    if (m.module.parameters[i].name == name) return i;
  return std::nullopt;
}

// Why a member of "parameters" or "textures" names no parameter of the base: there is no such node,
// or the node is not a parameter (a constant, an op: overriding it would change the code).
std::string notAParameter(const Material& m, const std::string& name, bool textures) {
  const auto node = m.graph.index.find(name);
  const std::string list = std::string(" (") + (textures ? "texture parameters" : "parameters") +
                           " of the base: " + parameterNames(m, textures) + ")";
  if (node == m.graph.index.end()) return "the base material has no parameter " + inQuotes(name) + list;
  if (m.graph.nodes[size_t(node->second)].isStatic)
    return inQuotes(name) +
           " is a static parameter of the base: it is fixed at compile time and selects a variant (its "
           "code), so an instance cannot set it" +
           list;
  return "node " + inQuotes(name) + " of the base is a '" + m.graph.nodes[size_t(node->second)].op +
         "', not a parameter: an instance overrides parameter values only, never what changes the code" +
         list;
}

void setNumber(Material& m, size_t index, const ConstValue& value) {
  m.module.parameters[index].defaultValue = value;
  if (m.displacement) m.displacement->parameters[index].defaultValue = value;
}

void setTexture(Material& m, size_t index, const std::string& resolved, const std::string& written) {
  for (ir::Module* module : {&m.module, m.displacement ? &*m.displacement : nullptr}) {
    if (!module) continue;
    module->parameters[index].textureDefault = resolved;
    module->parameters[index].textureDefaultAsWritten = written;
  }
}

bool readBase(const JsonValue& root, const std::string& path, const std::string& directory,
              const PathPolicy& paths, std::string& resolved, std::string& written, DiagnosticList& diags) {
  const JsonValue* base = root.find("base");
  if (!base) {
    diags.error(path, "/base", "missing 'base': the path of the material this is an instance of");
    return false;
  }
  if (!base->isString() || base->string.empty()) {
    diags.error(path, "/base", "expected the base material's path (a non-empty string)");
    return false;
  }
  written = base->string;
  const std::filesystem::path p(written);
  resolved = p.is_absolute() ? written : (std::filesystem::path(directory) / p).lexically_normal().string();
  if (const std::string outside = checkNamedPath(resolved, path, paths, written); !outside.empty()) {
    diags.error(path, "/base", outside);
    return false;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(resolved, ec)) {
    diags.error(path, "/base", "base material " + inQuotes(written) + " is a directory, not a graph file");
    return false;
  }
  if (!std::filesystem::is_regular_file(resolved, ec)) {
    diags.error(path, "/base", "base material " + inQuotes(written) + " not found");
    return false;
  }
  if (isMaterialInstanceFile(resolved)) {
    diags.error(path, "/base",
                "base " + inQuotes(written) +
                    " is itself a material instance: an instance names a material graph as its base");
    return false;
  }
  return true;
}

void readNumbers(const JsonValue& object, const std::string& path, MaterialInstance& inst,
                 DiagnosticList& diags) {
  for (const auto& [name, value] : object.members) {
    const std::string pointer = jsonPointerAppend("/parameters", name);
    const std::optional<size_t> index = parameterIndex(inst.material, name);
    if (!index) {
      diags.error(path, pointer, notAParameter(inst.material, name, false));
      continue;
    }
    const ir::Parameter& p = inst.material.module.parameters[*index];
    if (p.type == Type::Texture2D) {
      diags.error(path, pointer,
                  inQuotes(name) + " is a texture2d parameter: give its PNG under \"textures\"");
      continue;
    }
    ConstValue v;
    if (!readParameterValue(value, p.type, pointer, path, v, diags)) continue;
    setNumber(inst.material, *index, v);
    inst.overridden[*index] = true;
  }
}

void readTextures(const JsonValue& object, const std::string& path, const std::string& directory,
                  const PathPolicy& paths, MaterialInstance& inst, DiagnosticList& diags) {
  for (const auto& [name, value] : object.members) {
    const std::string pointer = jsonPointerAppend("/textures", name);
    const std::optional<size_t> index = parameterIndex(inst.material, name);
    if (!index || inst.material.module.parameters[*index].type != Type::Texture2D) {
      diags.error(path, pointer,
                  index ? inQuotes(name) + " is a " +
                              std::string(typeName(inst.material.module.parameters[*index].type)) +
                              " parameter, not a texture: give its value under \"parameters\" (texture "
                              "parameters of the base: " +
                              parameterNames(inst.material, true) + ")"
                        : notAParameter(inst.material, name, true));
      continue;
    }
    if (!value.isString() || value.string.empty()) {
      diags.error(path, pointer, "expected a PNG path (a non-empty string) for texture2d " + inQuotes(name));
      continue;
    }
    const std::filesystem::path p(value.string);
    const std::string resolved =
        p.is_absolute() ? value.string : (std::filesystem::path(directory) / p).lexically_normal().string();
    if (const std::string outside = checkNamedPath(resolved, path, paths, value.string); !outside.empty()) {
      diags.error(path, pointer, outside);
      continue;
    }
    std::string head;
    if (const InputFileResult read = readInputFileHead(resolved, kMaxInstanceBytes, 8, head); !read) {
      diags.error(path, pointer, "cannot load texture " + inQuotes(value.string) + ": " + read.message);
      continue;
    }
    if (head != std::string("\x89PNG\r\n\x1a\n", 8)) {
      diags.error(path, pointer, "cannot load texture " + inQuotes(value.string) + ": not a PNG file");
      continue;
    }
    setTexture(inst.material, *index, resolved, value.string);
    inst.overridden[*index] = true;
  }
}

bool readName(const JsonValue& root, const std::string& path, std::string& name, DiagnosticList& diags) {
  if (const JsonValue* given = root.find("name")) {
    if (!given->isString() || !isIdentifier(given->string)) {
      diags.error(path, "/name", "expected an identifier ([A-Za-z_][A-Za-z0-9_]*)");
      return false;
    }
    name = given->string;
  } else {
    name = identifierFromStem(std::filesystem::path(path).stem().string());
  }
  if (name.size() > kMaxMaterialNameLength) {
    diags.error(path, "/name",
                "name is longer than " + std::to_string(kMaxMaterialNameLength) +
                    " characters; give a shorter \"name\"");
    return false;
  }
  return true;
}

}  // namespace

bool isMaterialInstanceFile(const std::string& path) {
  std::string text;
  if (!readInputFile(path, kMaxInstanceBytes, text)) return false;
  const JsonParseResult parsed = parseJson(text);
  if (!parsed.value || !parsed.value->isObject()) return false;
  const JsonValue* kind = parsed.value->find("kind");
  return kind && kind->isString() && kind->string == kInstanceKind;
}

std::optional<MaterialInstance> loadMaterialInstance(const std::string& path, DiagnosticList& diags,
                                                     const PathPolicy& paths, bool namedByDocument,
                                                     const std::optional<StaticChoice>& variant) {
  std::string text;
  if (const InputFileResult read = readInputFile(path, kMaxInstanceBytes, text); !read) {
    diags.error(path, "", read.message);
    return std::nullopt;
  }
  const JsonParseResult parsed = parseJson(text);
  if (!parsed.value) {
    diags.error(path, parsed.pointer,
                namedByDocument ? "invalid JSON (its contents are not shown)" : parsed.error);
    return std::nullopt;
  }
  const JsonValue& root = *parsed.value;
  if (!root.isObject()) {
    diags.error(path, "", "expected a material instance object, got " + std::string(jsonKindName(root.kind)));
    return std::nullopt;
  }
  const size_t errorsBefore = diags.errorCount();
  for (const auto& [key, value] : root.members) {
    (void)value;
    if (key != "fenyx" && key != "kind" && key != "name" && key != "base" && key != "parameters" &&
        key != "textures" && key != "comment" && key != "description")
      diags.error(path, jsonPointerAppend("", key),
                  "unknown field '" + key +
                      "' (fields: fenyx, kind, name, base, parameters, textures, comment, description)");
  }
  const JsonValue* version = root.find("fenyx");
  if (!version || !version->isNumber() || !version->isInteger || version->number != 1)
    diags.error(path, "/fenyx",
                version ? "unsupported format version (expected the integer 1)"
                        : "missing 'fenyx': 1 (the format version)");
  const JsonValue* kind = root.find("kind");
  if (!kind || !kind->isString() || kind->string != kInstanceKind)
    diags.error(path, "/kind", "expected \"material_instance\"");
  for (const char* member : {"parameters", "textures"})
    if (const JsonValue* v = root.find(member); v && !v->isObject())
      diags.error(path, std::string("/") + member,
                  "expected an object of parameter names, got " + std::string(jsonKindName(v->kind)));
  MaterialInstance inst;
  inst.file = path;
  const std::string directory = std::filesystem::path(path).parent_path().string();
  std::string written;
  const bool named = readName(root, path, inst.name, diags);
  if (!readBase(root, path, directory, paths, inst.basePath, written, diags) || !named ||
      diags.errorCount() != errorsBefore)
    return std::nullopt;
  DiagnosticList baseDiags;
  std::optional<Material> base =
      loadMaterial(inst.basePath, baseDiags, paths, /*namedByDocument=*/true, variant);
  if (!base) {
    diags.appendThrough(baseDiags, path, "/base", "in base " + inQuotes(written));
    return std::nullopt;
  }
  if (base->module.postProcess) {
    diags.error(path, "/base", "base " + inQuotes(written) + " is a post-process graph, not a material");
    return std::nullopt;
  }
  if (base->graph.name == inst.name) {
    // Compiling the instance writes its base's files too, and one output directory holds one
    // material of a name: the instance would always lose the name to its own base.
    diags.error(
        path, "/name",
        "the instance's name is its base's (" + inQuotes(inst.name) +
            "): compiling it writes the base's files under that name; give the instance another \"name\"");
    return std::nullopt;
  }
  inst.base = *base;
  inst.material = std::move(*base);
  inst.overridden.assign(inst.material.module.parameters.size(), false);
  if (const JsonValue* numbers = root.find("parameters")) readNumbers(*numbers, path, inst, diags);
  if (const JsonValue* textures = root.find("textures"))
    readTextures(*textures, path, directory, paths, inst, diags);
  if (diags.errorCount() != errorsBefore) return std::nullopt;
  return inst;
}

std::optional<Material> loadMaterialOrInstance(const std::string& path, DiagnosticList& diags,
                                               const PathPolicy& paths, bool namedByDocument,
                                               const std::optional<StaticChoice>& variant) {
  if (!isMaterialInstanceFile(path)) return loadMaterial(path, diags, paths, namedByDocument, variant);
  std::optional<MaterialInstance> inst = loadMaterialInstance(path, diags, paths, namedByDocument, variant);
  if (!inst) return std::nullopt;
  return std::move(inst->material);
}

std::vector<uint8_t> instanceMaterialBlock(const MaterialInstance& instance, const Layout& baseLayout) {
  for (size_t b = 0; b < baseLayout.blocks.size(); ++b) {
    const UniformBlock& block = baseLayout.blocks[b];
    if (block.name != kMaterialBlock) continue;
    UniformValues values;
    for (const BlockMember& m : block.members)
      if (const std::optional<size_t> i = parameterIndex(instance.material, m.name)) {
        const ir::Parameter& p = instance.material.module.parameters[*i];
        values[block.name + "." + m.name] = parameterUniformValues(p.type, p.defaultValue.v);
      }
    std::vector<std::vector<uint8_t>> bytes;
    std::string error;
    // The values passed the parameters' own type checks, so the packer cannot refuse them.
    if (!packUniformBlocks({packedBlock(block, b)}, values, &bytes, &error))
      throw std::logic_error("packing a material instance: " + error);
    return bytes[0];
  }
  return {};
}

namespace {

nlohmann::ordered_json valueJson(const ir::Parameter& p) {
  const int n = isMatrix(p.type) ? valueComponents(p.type) : widthOf(p.type);
  auto element = [&](double v) -> nlohmann::ordered_json {
    switch (isMatrix(p.type) ? Scalar::Float : scalarOf(p.type)) {
      case Scalar::Bool:
        return v != 0;
      case Scalar::Int:
        return int64_t(v);
      case Scalar::Uint:
        return uint64_t(v);
      default:
        return v;
    }
  };
  if (n == 1 && !isMatrix(p.type)) return element(p.defaultValue.v[0]);
  nlohmann::ordered_json items = nlohmann::ordered_json::array();
  for (int i = 0; i < n; ++i) items.push_back(element(p.defaultValue.v[size_t(i)]));
  return items;
}

std::string hex(const std::vector<uint8_t>& bytes) {
  static const char digits[] = "0123456789abcdef";
  std::string out;
  for (uint8_t b : bytes) {
    out += digits[b >> 4];
    out += digits[b & 15];
  }
  return out;
}

}  // namespace

std::string instanceValuesJson(const MaterialInstance& instance, const Layout& baseLayout,
                               const std::string& baseName, const std::string& outputDir) {
  using nlohmann::ordered_json;
  ordered_json j = {{"fenyx", 1},
                    {"kind", "material_instance_values"},
                    {"name", instance.name},
                    {"base", baseName},
                    {"layout", baseName + ".layout.json"}};
  ordered_json blocks = ordered_json::array(), parameters = ordered_json::array();
  if (const UniformBlock* block = baseLayout.block(kMaterialBlock)) {
    blocks.push_back({{"name", block->name},
                      {"set", block->set},
                      {"binding", block->binding},
                      {"hlsl_register", "b" + std::to_string(block->hlslRegister)},
                      {"size", block->size},
                      {"bytes", hex(instanceMaterialBlock(instance, baseLayout))}});
    for (const BlockMember& m : block->members) {
      const std::optional<size_t> i = parameterIndex(instance.material, m.name);
      if (!i) continue;
      parameters.push_back({{"name", m.name},
                            {"block", block->name},
                            {"offset", m.offset},
                            {"size", m.size},
                            {"value", valueJson(instance.material.module.parameters[*i])},
                            {"from", instance.overridden[*i] ? "instance" : "base"}});
    }
  }
  ordered_json textures = ordered_json::array();
  const std::filesystem::path out = std::filesystem::absolute(outputDir).lexically_normal();
  for (const TextureBinding& t : baseLayout.textures) {
    const std::optional<size_t> i = parameterIndex(instance.material, t.name);
    if (!i) continue;
    const std::string& file = instance.material.module.parameters[*i].textureDefault;
    ordered_json tj = {{"name", t.name},
                       {"set", t.set},
                       {"binding", t.textureBinding},
                       {"hlsl_register", "t" + std::to_string(t.hlslRegister)},
                       {"sampler_binding", t.samplerBinding}};
    // Relative to the instance file's folder, where an engine reads it; absent without a PNG.
    if (!file.empty())
      tj["file"] =
          std::filesystem::absolute(file).lexically_normal().lexically_relative(out).generic_string();
    tj["from"] = instance.overridden[*i] ? "instance" : "base";
    textures.push_back(std::move(tj));
  }
  j["blocks"] = std::move(blocks);
  j["parameters"] = std::move(parameters);
  j["textures"] = std::move(textures);
  return j.dump(2) + "\n";
}

}  // namespace fenyx
