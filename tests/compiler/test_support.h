// Shared helpers for compiler_tests: paths to the source tree and the tools, the example graphs,
// temporary directories, files and child processes.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "driver/compile.h"
#include "test_common.h"

namespace fenyx::test {

namespace fs = std::filesystem;

// Paths compiled in by tests/compiler/CMakeLists.txt.
inline const fs::path kSourceDir = FENYX_SOURCE_DIR;
inline const fs::path kGoldenDir = FENYX_GOLDEN_DIR;
inline const std::string kFenyx = FENYX_BINARY;
inline const std::string kGlslangValidator = FENYX_GLSLANG_VALIDATOR;
inline const std::string kSpirvVal = FENYX_SPIRV_VAL;
inline const std::string kSpirvCross = FENYX_SPIRV_CROSS;

inline fs::path graphsDir() {
  return kSourceDir / "graphs";
}

// graphs/*.json that are materials (not *.scene.json), sorted by file name.
std::vector<fs::path> exampleMaterials();      // graphs/*.json but scenes and post-process graphs
std::vector<fs::path> examplePostProcesses();  // graphs/*.json with "kind": "post_process"
// graphs/*.scene.json, sorted by file name.
std::vector<fs::path> exampleScenes();

// A scene's material (resolved against the scene's folder; a scene of several objects: the first
// object's, the others have scenes or dynamic goldens of their own) and its lights' type codes
// (lightTypeCode in base/lights.h: directional 0, point 1, spot 2), read straight from the scene JSON.
struct SceneLights {
  fs::path material;
  std::vector<int> types;
};
SceneLights readSceneLights(const fs::path& scene);

// Files, temporary folders and child processes: tests/common.
using testcommon::exampleName;  // "seed_spot" for graphs/seed_spot.scene.json
using testcommon::ProcessResult;
using testcommon::readFile;
using testcommon::readTree;
using testcommon::TempDir;
using testcommon::writeFile;

// Runs argv[0] with the arguments (no shell) in cwd, stdout and stderr captured separately.
ProcessResult run(const std::vector<std::string>& argv, const fs::path& cwd = {});

// The value that IR text (ir/ir_text.h) folds to through the pass pipeline: its output must become
// a constant; a test failure and nullopt when the text does not parse or does not fold.
std::optional<std::array<double, 4>> foldedOutput(const std::string& irText);

// The fenyx CLI.
ProcessResult fenyx(const std::vector<std::string>& args, const fs::path& cwd = {});

// Diagnostics of loading + type checking a graph given as text (file name `file` in messages).
// Returns the formatted lines; `ok` is set to whether the graph loaded.
std::string checkText(const std::string& text, const std::string& file, bool* ok = nullptr);

// The four sources of one compile, by output file suffix ("vert.glsl", "frag.glsl", "vs.hlsl", "ps.hlsl").
std::map<std::string, std::string> sourcesOf(const CompiledMaterial& m);

// layout_parity_test.cpp: spirv-cross reflection of DIR/MATERIAL.*.spv against each other and
// against DIR/MATERIAL.layout.json (gtest expectations).
void checkLayoutParity(const fs::path& dir, const std::string& material);

// Light configurations.
LightConfig dynamicLights(uint32_t maxLights = 8);
LightConfig staticLights(const std::vector<int>& codes);  // lightTypeCode values

}  // namespace fenyx::test
