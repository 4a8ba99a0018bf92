#include "render/scene_materials.h"

#include <algorithm>
#include <map>

#include "driver/budgets.h"
#include "driver/instance.h"

namespace fenyx {

std::optional<StaticChoice> objectVariant(const Scene& scene, const SceneObject& object,
                                          const Material& material, DiagnosticList& diags) {
  StaticChoice choice = material.variant;
  bool ok = true;
  for (const ParameterOverride& o : object.parameters)
    for (const StaticAxis& axis : material.axes) {
      if (axis.name != o.name) continue;
      std::string value;
      if (axis.isBool && o.value.kind == JsonValue::Kind::Bool) value = o.value.boolean ? "true" : "false";
      if (!axis.isBool && o.value.isString()) value = o.value.string;
      std::string values;
      for (const std::string& v : axis.values) values += (values.empty() ? "" : ", ") + v;
      if (std::find(axis.values.begin(), axis.values.end(), value) == axis.values.end()) {
        diags.error(scene.path, o.pointer,
                    "'" + o.name + "' is a static parameter of the material: expected " +
                        (axis.isBool ? std::string("true or false") : "one of its values (" + values + ")"));
        ok = false;
        continue;
      }
      for (auto& [name, chosen] : choice)
        if (name == o.name) chosen = value;
    }
  if (!ok) return std::nullopt;
  return choice;
}

std::optional<std::vector<SceneMaterial>> loadSceneMaterials(const Scene& scene, const PathPolicy& paths,
                                                             std::vector<size_t>& materialOf,
                                                             DiagnosticList& diags) {
  std::vector<SceneMaterial> materials;
  bool ok = true;
  // Each material as its defaults make it, loaded once: its static parameters say which variants
  // the objects choose, and the default one is kept for the objects that choose it.
  std::map<std::string, Material> defaults;
  for (const SceneObject& object : scene.objects) {
    auto first = defaults.find(object.materialPath);
    if (first == defaults.end()) {
      DiagnosticList materialDiags;
      std::optional<Material> loaded =
          loadMaterialOrInstance(object.materialPath, materialDiags, paths, /*namedByDocument=*/true);
      diags.append(materialDiags);
      if (!loaded) {
        diags.error(scene.path, object.pointer + "/material",
                    "the material '" + object.materialPath + "' has errors");
        return std::nullopt;
      }
      first = defaults.emplace(object.materialPath, std::move(*loaded)).first;
    }
    std::optional<StaticChoice> choice = objectVariant(scene, object, first->second, diags);
    if (!choice) return std::nullopt;
    const std::string key = variantKey(*choice);
    size_t index = 0;
    while (index < materials.size() &&
           (materials[index].path != object.materialPath || materials[index].variantKey != key))
      ++index;
    if (index == materials.size()) {
      std::optional<Material> loaded;
      if (key == variantKey(first->second.variant)) {
        loaded = first->second;
      } else {
        DiagnosticList materialDiags;
        loaded = loadMaterialOrInstance(object.materialPath, materialDiags, paths, /*namedByDocument=*/true,
                                        *choice);
        diags.append(materialDiags);
      }
      if (!loaded) {
        diags.error(scene.path, object.pointer + "/material",
                    "the material '" + object.materialPath + "' has errors");
        return std::nullopt;
      }
      materials.push_back(SceneMaterial{object.materialPath, key, std::move(*loaded), std::nullopt});
    }
    materialOf.push_back(index);
  }
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    const Material& material = materials[materialOf[i]].material;
    if (material.module.postProcess) {
      diags.error(
          scene.path, object.pointer + "/material",
          "'" + object.materialPath + "' is a post-process graph; name it as \"post\", not as the material");
      ok = false;
      continue;
    }
    // A sprite material draws a points mesh, and a points mesh needs one.
    const bool sprites = material.graph.spriteSize.has_value();
    if (sprites != object.mesh->points) {
      diags.error(scene.path, object.pointer + "/mesh",
                  sprites
                      ? "the material '" + object.materialPath +
                            "' draws sprites (\"sprites\"): the mesh must be {\"points\": [...]}"
                      : "a points mesh is drawn by a sprite material (\"sprites\": {\"size\": S}), and '" +
                            object.materialPath + "' is not one");
      ok = false;
      continue;
    }
    // Tessellation multiplies the mesh: refused before either path starts on it.
    if (const std::optional<std::string> over = budgets::tessellationOverBudget(
            tessellationOf(material.graph), object.mesh->points ? 0 : object.mesh->indices.size() / 3)) {
      diags.error(scene.path, object.pointer + "/mesh", *over);
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return materials;
}

std::optional<Material> loadPostProcess(const Scene& scene, const PathPolicy& paths, DiagnosticList& diags,
                                        bool& failed) {
  failed = false;
  if (scene.postPath.empty()) return std::nullopt;
  DiagnosticList postDiags;
  std::optional<Material> post = loadMaterial(scene.postPath, postDiags, paths, /*namedByDocument=*/true);
  diags.append(postDiags);
  if (!post) {
    diags.error(scene.path, "/post", "the post-process graph '" + scene.postPath + "' has errors");
    failed = true;
  } else if (!post->module.postProcess) {
    diags.error(
        scene.path, "/post",
        "'" + scene.postPath + "' is a material, not a post-process graph (\"kind\": \"post_process\")");
    failed = true;
  }
  return failed ? std::nullopt : post;
}

std::optional<std::vector<MaterialInputs>> resolveObjectInputs(const Scene& scene,
                                                               const std::vector<SceneMaterial>& materials,
                                                               const std::vector<size_t>& materialOf,
                                                               uint32_t maxTextureDimension,
                                                               DiagnosticList& diags) {
  std::vector<const Material*> objectMaterials;
  for (size_t m : materialOf) objectMaterials.push_back(&materials[m].material);
  return resolveSceneInputs(scene, objectMaterials, maxTextureDimension, diags);
}

}  // namespace fenyx
