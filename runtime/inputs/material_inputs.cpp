#include "inputs/material_inputs.h"

#include <cfloat>
#include <cmath>

#include "budgets.h"
#include "image/png.h"

namespace fenyx {

namespace {

bool readNumbers(const JsonValue& v, int width, std::array<double, 4>& out, std::string& problem) {
  auto finite = [](const JsonValue& x) {
    return x.isNumber() && std::isfinite(x.number) && std::abs(x.number) <= double(FLT_MAX);
  };
  if (finite(v)) {
    out.fill(v.number);
    return true;
  }
  if (v.isArray() && int(v.items.size()) == width) {
    for (int i = 0; i < width; ++i) {
      if (!finite(v.items[size_t(i)])) {
        problem = "element " + std::to_string(i) + " is not a finite number";
        return false;
      }
      out[size_t(i)] = v.items[size_t(i)].number;
    }
    return true;
  }
  problem = "expected a number or " + std::to_string(width) + " numbers";
  return false;
}

}  // namespace

std::optional<MaterialInputs> resolveMaterialInputs(const Material& material, const Scene& scene,
                                                    uint32_t maxTextureDimension, DiagnosticList& diags) {
  const size_t errorsBefore = diags.errorCount();
  const auto& params = material.module.parameters;
  MaterialInputs inputs;
  inputs.numbers.resize(params.size());
  inputs.textures.resize(params.size());
  uint64_t texels = 0;  // decoded so far
  std::vector<std::string> texturePaths(params.size());
  std::vector<std::pair<std::string, std::string>> textureSource(params.size());  // file, pointer
  for (size_t i = 0; i < params.size(); ++i) {
    inputs.numbers[i] = params[i].defaultValue.v;
    texturePaths[i] = params[i].textureDefault;
    textureSource[i] = {material.graph.file, params[i].pointer + "/default"};
  }
  for (const ParameterOverride& o : scene.parameters) {
    size_t index = params.size();
    for (size_t i = 0; i < params.size(); ++i)
      if (params[i].name == o.name) index = i;
    if (index == params.size()) {
      std::string names;
      for (const auto& p : params) names += (names.empty() ? "" : ", ") + p.name;
      diags.error(scene.path, o.pointer,
                  "the material has no parameter '" + o.name +
                      "' (parameters: " + (names.empty() ? "none" : names) + ")");
      continue;
    }
    const ir::Parameter& p = params[index];
    if (p.type == Type::Texture2D) {
      if (!o.value.isString() || o.resolvedPath.empty()) {
        diags.error(scene.path, o.pointer, "'" + o.name + "' is a texture2d parameter: expected a PNG path");
        continue;
      }
      texturePaths[index] = o.resolvedPath;
      textureSource[index] = {scene.path, o.pointer};
      continue;
    }
    std::string problem;
    if (!readNumbers(o.value, componentCount(p.type), inputs.numbers[index], problem))
      diags.error(scene.path, o.pointer,
                  "'" + o.name + "' is a " + std::string(typeName(p.type)) + " parameter: " + problem);
  }
  for (size_t i = 0; i < params.size(); ++i) {
    if (params[i].type != Type::Texture2D) continue;
    if (texturePaths[i].empty()) {
      diags.error(
          material.graph.file, params[i].pointer,
          "texture parameter '" + params[i].name + "' has no default and the scene gives no PNG for it");
      continue;
    }
    // The scene's textures share one budget of decoded texels (budgets.h), checked from each
    // PNG's header before it is decoded.
    std::string error;
    if (!readPng(texturePaths[i], inputs.textures[i], error, maxTextureDimension,
                 budgets::kMaxSceneTexels - texels))
      diags.error(
          textureSource[i].first, textureSource[i].second,
          error.ends_with("texture budget")
              ? error + " (" + std::to_string(budgets::kMaxSceneTexels) + " texels for all its textures)"
              : error);
    else
      texels += uint64_t(inputs.textures[i].width) * inputs.textures[i].height;
  }
  if (diags.errorCount() != errorsBefore) return std::nullopt;
  return inputs;
}

MaterialInputs defaultInputs(const Material& material) {
  MaterialInputs inputs;
  const auto& parameters = material.module.parameters;
  inputs.numbers.resize(parameters.size());
  inputs.textures.resize(parameters.size());
  for (size_t i = 0; i < parameters.size(); ++i) inputs.numbers[i] = parameters[i].defaultValue.v;
  return inputs;
}

}  // namespace fenyx
