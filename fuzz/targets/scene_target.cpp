// Scene documents through the scene loader, the material inputs, the scene uniforms and, for
// small images, the CPU reference renderer.
#include <string>

#include "driver/compile.h"
#include "fuzz_targets.h"
#include "inputs/material_inputs.h"
#include "inputs/scene_uniforms.h"
#include "reference/cpu_renderer.h"
#include "scene/scene.h"
#include "target_support.h"

namespace fenyx::fuzz {

std::string runScene(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Relative paths (an OBJ mesh) resolve into a folder that does not exist, so no input reads a file.
  const std::string path = "/nonexistent-fenyx-fuzz/scene.json";
  DiagnosticList diags;
  std::optional<Scene> scene = parseScene(text, path, diags);
  if (std::string bad = checkDiagnostics(diags); !bad.empty()) return bad;
  if (!scene) return diags.hasErrors() ? std::string() : "a rejected scene has no error diagnostic";
  if (diags.hasErrors()) return "an accepted scene has error diagnostics:\n" + diags.format();
  if (scene->width == 0 || scene->height == 0 || scene->lights.size() > SceneLimits{}.maxLights)
    return "an accepted scene is outside the limits";

  const Material& material = fixedMaterial();
  CompileOptions options;
  options.spirv = false;
  options.lights.dynamic = false;
  for (const Light& l : scene->lights) options.lights.staticTypes.push_back(l.type);
  CompileResult compiled = compileMaterial(material, options);
  if (!compiled.output)
    return "the fixed material does not compile for this scene:\n" + compiled.diags.format();
  // Every object with the fixed material: its inputs, its uniforms, and all of them in one CPU frame.
  std::vector<MaterialInputs> inputs;
  for (const SceneObject& object : scene->objects) {
    DiagnosticList inputDiags;
    std::optional<MaterialInputs> in = resolveMaterialInputs(material, *scene, object, 16, inputDiags);
    if (std::string bad = checkDiagnostics(inputDiags); !bad.empty()) return bad;
    if (!in) return {};
    (void)sceneUniforms(compiled.output->layout, *scene, object, material, *in);
    inputs.push_back(std::move(*in));
  }
  if (uint64_t(scene->width) * scene->height <= 4096) {
    std::vector<reference::CpuObject> objects;
    for (size_t i = 0; i < inputs.size(); ++i) objects.push_back({&scene->objects[i], &material, &inputs[i]});
    Image image = reference::renderCpu(*scene, objects);
    if (image.rgba.size() != size_t(scene->width) * scene->height * 4)
      return "the CPU render has the wrong size";
  }
  return {};
}

}  // namespace fenyx::fuzz
