#include "inputs/material_inputs.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "driver/budgets.h"
#include "image/png.h"

namespace fenyx {

namespace {

// A scene's value for a parameter of type t: a number or t's width of them (true or false for a
// bool; a whole number within range for an int or uint), a scalar broadcasting; a matrix takes all
// of its numbers, its columns one after another, and no scalar.
bool readNumbers(const JsonValue& v, Type t, std::array<double, kMaxValueComponents>& out,
                 std::string& problem) {
  const bool matrix = isMatrix(t);
  const int width = valueComponents(t);
  const Scalar scalar = matrix ? Scalar::Float : scalarOf(t);
  auto element = [&](const JsonValue& x, double& value) {
    if (scalar == Scalar::Bool) {
      if (x.kind != JsonValue::Kind::Bool) return false;
      value = x.boolean ? 1.0 : 0.0;
      return true;
    }
    if (!x.isNumber() || !std::isfinite(x.number) || std::abs(x.number) > double(FLT_MAX)) return false;
    if (scalar == Scalar::Int || scalar == Scalar::Uint) {
      const double low = scalar == Scalar::Int ? -2147483648.0 : 0.0;
      const double high = scalar == Scalar::Int ? 2147483647.0 : 4294967295.0;
      if (x.number != std::floor(x.number) || x.number < low || x.number > high) return false;
    }
    value = x.number;
    return true;
  };
  const char* what = scalar == Scalar::Bool   ? "true or false"
                     : scalar == Scalar::Int  ? "a whole number from -2147483648 to 2147483647"
                     : scalar == Scalar::Uint ? "a whole number from 0 to 4294967295"
                                              : "a finite number";
  if (matrix && !(v.isArray() && int(v.items.size()) == width)) {
    problem = "expected " + std::to_string(width) + " numbers, its columns one after another";
    return false;
  }
  if (!v.isArray()) {
    if (!element(v, out[0])) {
      problem =
          "expected " + std::string(what) + (width > 1 ? " or " + std::to_string(width) + " of them" : "");
      return false;
    }
    out.fill(out[0]);
    return true;
  }
  if (int(v.items.size()) != width) {
    problem = "expected " + std::string(what) + " or " + std::to_string(width) + " of them";
    return false;
  }
  for (int i = 0; i < width; ++i)
    if (!element(v.items[size_t(i)], out[size_t(i)])) {
      problem = "element " + std::to_string(i) + " is not " + what;
      return false;
    }
  return true;
}

// Paths in messages are quoted as the document wrote them (docs/reliability.md section 9).
std::string inQuotes(const std::string& written) {
  return "'" + written + "'";
}

std::string cannotLoad(const std::string& written, const std::string& error) {
  return "cannot load texture " + inQuotes(written) + ": " + error;
}

// A texture parameter's PNG as its header declares it.
struct TextureSize {
  size_t param;
  uint32_t width, height;
  uint64_t texels;
};

// The textures at fault when all of them together are over the scene's texel budget: the largest
// ones (ties: in parameter order), as few as leave the rest within the budget. Empty when they fit.
std::vector<size_t> texturesOverBudget(const std::vector<TextureSize>& textures, uint64_t budget) {
  uint64_t total = 0;
  for (const TextureSize& t : textures) total += t.texels;  // each at most 16384^2: no overflow
  std::vector<size_t> order(textures.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return textures[a].texels > textures[b].texels; });
  std::vector<size_t> blamed;
  for (size_t k : order) {
    if (total <= budget) break;
    blamed.push_back(k);
    total -= textures[k].texels;
  }
  std::sort(blamed.begin(), blamed.end());  // reported in the order of the parameters
  return blamed;
}

}  // namespace

std::optional<MaterialInputs> resolveMaterialInputs(const Material& material, const Scene& scene,
                                                    const SceneObject& object, uint32_t maxTextureDimension,
                                                    DiagnosticList& diags, uint64_t texelsBefore) {
  const uint64_t budget = budgets::kMaxSceneTexels - std::min(texelsBefore, budgets::kMaxSceneTexels);
  const size_t errorsBefore = diags.errorCount();
  const auto& params = material.module.parameters;
  MaterialInputs inputs;
  inputs.numbers.resize(params.size());
  inputs.textures.resize(params.size());
  std::vector<std::string> texturePaths(params.size());
  std::vector<std::pair<std::string, std::string>> textureSource(params.size());  // file, pointer
  std::vector<std::string> textureWritten(params.size());  // the path as the document wrote it
  for (size_t i = 0; i < params.size(); ++i) {
    inputs.numbers[i] = params[i].defaultValue.v;
    texturePaths[i] = params[i].textureDefault;
    textureWritten[i] = params[i].textureDefaultAsWritten;
    textureSource[i] = {material.graph.file, params[i].pointer + "/default"};
  }
  for (const ParameterOverride& o : object.parameters) {
    // A static parameter's value chose the variant (objectVariant, render/scene_materials.h).
    if (std::any_of(material.axes.begin(), material.axes.end(),
                    [&](const StaticAxis& a) { return a.name == o.name; }))
      continue;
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
      textureWritten[index] = o.value.string;
      textureSource[index] = {scene.path, o.pointer};
      continue;
    }
    std::string problem;
    if (!readNumbers(o.value, p.type, inputs.numbers[index], problem))
      diags.error(scene.path, o.pointer,
                  "'" + o.name + "' is a " + std::string(typeName(p.type)) + " parameter: " + problem);
  }
  // The scene's textures share one budget of decoded texels (budgets.h). Every PNG's IHDR is read
  // first, without decoding anything, so that the budget is judged on all of them together and
  // blames the textures that make the sum too large, not whichever happens to be decoded last.
  std::vector<TextureSize> textures;
  for (size_t i = 0; i < params.size(); ++i) {
    if (params[i].type != Type::Texture2D) continue;
    if (texturePaths[i].empty()) {
      diags.error(
          material.graph.file, params[i].pointer,
          "texture parameter '" + params[i].name + "' has no default and the scene gives no PNG for it");
      continue;
    }
    uint32_t width = 0, height = 0;
    std::string error;
    if (!readPngSize(texturePaths[i], width, height, error, maxTextureDimension)) {
      diags.error(textureSource[i].first, textureSource[i].second, cannotLoad(textureWritten[i], error));
      continue;
    }
    textures.push_back({i, width, height, uint64_t(width) * height});
  }
  if (diags.errorCount() != errorsBefore) return std::nullopt;
  if (const std::vector<size_t> blamed = texturesOverBudget(textures, budget); !blamed.empty()) {
    uint64_t total = 0;
    for (const TextureSize& t : textures) total += t.texels;
    for (size_t k : blamed) {
      const TextureSize& t = textures[k];
      const std::string budget =
          "the texture budget (" + std::to_string(budgets::kMaxSceneTexels) +
          " texels for all of a scene's textures" +
          (texelsBefore ? ", of which the objects before this one decoded " + std::to_string(texelsBefore)
                        : "") +
          ")";
      std::string message = "texture " + inQuotes(textureWritten[t.param]) + ": png is " +
                            std::to_string(t.width) + "x" + std::to_string(t.height) + " (" +
                            std::to_string(t.texels) + " texels), ";
      if (textures.size() == 1)
        message += "over " + budget;
      else
        message +=
            std::string(blamed.size() == 1 ? "the largest"
                                           : "one of the " + std::to_string(blamed.size()) + " largest") +
            " of the scene's " + std::to_string(textures.size()) + " textures, which have " +
            std::to_string(total) + " texels together, over " + budget;
      diags.error(textureSource[t.param].first, textureSource[t.param].second, message);
    }
    return std::nullopt;
  }
  uint64_t texels = 0;  // decoded so far
  for (const TextureSize& t : textures) {
    const size_t i = t.param;
    std::string error;
    if (!readPng(texturePaths[i], inputs.textures[i], error, maxTextureDimension,
                 budget - texels))  // a file that changed since its header was read
      diags.error(textureSource[i].first, textureSource[i].second, cannotLoad(textureWritten[i], error));
    else
      texels += uint64_t(inputs.textures[i].width) * inputs.textures[i].height;
  }
  if (diags.errorCount() != errorsBefore) return std::nullopt;
  return inputs;
}

std::optional<std::vector<MaterialInputs>> resolveSceneInputs(
    const Scene& scene, const std::vector<const Material*>& objectMaterials, uint32_t maxTextureDimension,
    DiagnosticList& diags) {
  std::vector<MaterialInputs> inputs;
  bool ok = true;
  uint64_t texels = 0;  // decoded for the objects so far: one budget for the whole scene
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    std::optional<MaterialInputs> in = resolveMaterialInputs(*objectMaterials[i], scene, scene.objects[i],
                                                             maxTextureDimension, diags, texels);
    ok = ok && in.has_value();
    if (in)
      for (const Image& t : in->textures) texels += uint64_t(t.width) * t.height;
    inputs.push_back(in ? std::move(*in) : MaterialInputs{});
  }
  if (!ok) return std::nullopt;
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
