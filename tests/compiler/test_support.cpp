#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "ir/ir_text.h"
#include "passes/passes.h"

namespace fenyx::test {

namespace {

bool isPostProcess(const fs::path& graph) {
  return readFile(graph).find("\"kind\": \"post_process\"") != std::string::npos;
}

// Scenes, materials or post-process graphs.
enum class Listing { Scenes, Materials, PostProcesses };

std::vector<fs::path> listGraphs(Listing what) {
  if (what == Listing::Scenes) return testcommon::exampleFiles(kSourceDir, testcommon::Examples::Scenes);
  std::vector<fs::path> out = testcommon::exampleFiles(kSourceDir, testcommon::Examples::Graphs);
  std::erase_if(out, [&](const fs::path& g) { return isPostProcess(g) != (what == Listing::PostProcesses); });
  return out;
}

}  // namespace

std::vector<fs::path> exampleMaterials() {
  return listGraphs(Listing::Materials);
}
std::vector<fs::path> examplePostProcesses() {
  return listGraphs(Listing::PostProcesses);
}
std::vector<fs::path> exampleScenes() {
  return listGraphs(Listing::Scenes);
}

SceneLights readSceneLights(const fs::path& scene) {
  const nlohmann::json j = nlohmann::json::parse(readFile(scene));
  SceneLights out;
  const nlohmann::json& first = j.contains("objects") ? j.at("objects").at(0) : j;
  out.material = (scene.parent_path() / first.at("material").get<std::string>()).lexically_normal();
  if (j.contains("lights"))
    for (const auto& l : j.at("lights")) {
      const std::string type = l.at("type").get<std::string>();
      if (type == "directional")
        out.types.push_back(0);
      else if (type == "point")
        out.types.push_back(1);
      else if (type == "spot")
        out.types.push_back(2);
      else
        throw std::runtime_error("unknown light type '" + type + "' in " + scene.string());
    }
  return out;
}

ProcessResult run(const std::vector<std::string>& argv, const fs::path& cwd) {
  testcommon::ProcessOptions options;
  options.cwd = cwd;
  return testcommon::run(argv, options);
}

ProcessResult fenyx(const std::vector<std::string>& args, const fs::path& cwd) {
  std::vector<std::string> argv{kFenyx};
  argv.insert(argv.end(), args.begin(), args.end());
  return run(argv, cwd);
}

std::string checkText(const std::string& text, const std::string& file, bool* ok) {
  DiagnosticList diags;
  bool loaded = false;
  if (std::optional<GraphDoc> graph = parseGraph(text, file, diags))
    loaded = typeCheck(*graph, diags).has_value();
  if (ok) *ok = loaded;
  return diags.format();
}

std::map<std::string, std::string> sourcesOf(const CompiledMaterial& m) {
  std::map<std::string, std::string> out;
  for (const StageOutput& s : m.stages) {
    const StageInfo& info = stageInfo(s.stage);
    out[(s.language == Language::Glsl ? info.glslSource : info.hlslSource) + 1] = s.source;  // no '.'
  }
  return out;
}

LightConfig dynamicLights(uint32_t maxLights) {
  LightConfig c;
  c.dynamic = true;
  c.maxLights = maxLights;
  return c;
}

LightConfig staticLights(const std::vector<int>& codes) {
  LightConfig c;
  c.dynamic = false;
  for (int code : codes) c.staticTypes.push_back(LightType(code));
  return c;
}

std::optional<std::array<double, 4>> foldedOutput(const std::string& irText) {
  std::string error;
  const std::optional<ir::Module> m = ir::parseIr(irText, error);
  if (!m) {
    ADD_FAILURE() << "the IR does not parse: " << error;
    return std::nullopt;
  }
  const ir::Module folded = passes::runPipeline(*m, {});
  const ir::Inst& out = folded.at(folded.output);
  if (out.op != ir::Op::Constant) {
    ADD_FAILURE() << "the output does not fold to a constant:\n" << ir::dump(folded);
    return std::nullopt;
  }
  return out.value;
}

}  // namespace fenyx::test
