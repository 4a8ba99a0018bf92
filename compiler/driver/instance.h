// Material instances (`"kind": "material_instance"`, docs/formats.md "Material instances"): a base
// material with other values for its parameters and textures, and nothing that changes its code.
// An instance reuses the base's shaders and layout; what it adds is its values, packed at the
// layout's offsets into NAME.instance.json by the one packer (layout/uniform_bytes.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "base/path_policy.h"
#include "driver/compile.h"

namespace fenyx {

struct MaterialInstance {
  std::string file;      // the instance document, as named
  std::string name;      // its output name: "name", or the file's stem made an identifier
  std::string basePath;  // the base graph, resolved against the instance's folder
  // The base material with the instance's values as its parameters' defaults (numbers and texture
  // paths; the displacement's IR too), so every renderer and the packer take them as the base's.
  Material material;
  Material base;                 // the base as its file has it: what is compiled for the instance
  std::vector<bool> overridden;  // by parameter index: the instance gave the value
};

// True when the file is a JSON object whose "kind" is "material_instance" (false for anything
// unreadable: the caller's loader reports that).
bool isMaterialInstanceFile(const std::string& path);

// Loads the instance and its base. Every problem is reported at its place in the instance
// (/base, /parameters/NAME, /textures/NAME), a base with errors with its own diagnostics traced
// "in base 'FILE'". `namedByDocument`: another document (a scene) named the instance.
// `variant`: the base's static parameters' values (static_variants.h); none: the base's defaults.
std::optional<MaterialInstance> loadMaterialInstance(const std::string& path, DiagnosticList& diags,
                                                     const PathPolicy& paths = {},
                                                     bool namedByDocument = false,
                                                     const std::optional<StaticChoice>& variant = {});

// A scene's or the API's material file: a graph, or an instance (its material, values applied).
std::optional<Material> loadMaterialOrInstance(const std::string& path, DiagnosticList& diags,
                                               const PathPolicy& paths = {}, bool namedByDocument = false,
                                               const std::optional<StaticChoice>& variant = {});

// The bytes of the base layout's FenyxMaterial block with the instance's values at their offsets.
// Empty when the base has no numeric parameter (and so no such block).
std::vector<uint8_t> instanceMaterialBlock(const MaterialInstance& instance, const Layout& baseLayout);

// NAME.instance.json (kind "material_instance_values"): the base's name and layout file, the
// material block's bytes in hex, each numeric parameter's place and value, each texture's binding
// and file (relative to `outputDir`, where the file is written).
std::string instanceValuesJson(const MaterialInstance& instance, const Layout& baseLayout,
                               const std::string& baseName, const std::string& outputDir);

}  // namespace fenyx
