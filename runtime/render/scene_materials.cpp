#include "render/scene_materials.h"

#include "driver/budgets.h"
#include "driver/instance.h"

namespace fenyx {

std::optional<std::vector<SceneMaterial>> loadSceneMaterials(const Scene& scene, const PathPolicy& paths,
                                                             std::vector<size_t>& materialOf,
                                                             DiagnosticList& diags) {
  std::vector<SceneMaterial> materials;
  bool ok = true;
  for (const SceneObject& object : scene.objects) {
    size_t index = 0;
    while (index < materials.size() && materials[index].path != object.materialPath) ++index;
    materialOf.push_back(index);
    if (index < materials.size()) continue;
    DiagnosticList materialDiags;
    std::optional<Material> loaded =
        loadMaterialOrInstance(object.materialPath, materialDiags, paths, /*namedByDocument=*/true);
    diags.append(materialDiags);
    if (!loaded) {
      diags.error(scene.path, object.pointer + "/material",
                  "the material '" + object.materialPath + "' has errors");
      return std::nullopt;
    }
    materials.push_back(SceneMaterial{object.materialPath, std::move(*loaded), std::nullopt});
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

}  // namespace fenyx
