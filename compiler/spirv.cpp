#include "spirv.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/build_info.h>

#include <cstdlib>
#include <mutex>
#include <regex>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

namespace fenyx {

namespace {

constexpr spv_target_env kTargetEnv = SPV_ENV_VULKAN_1_1;

int firstErrorLine(const std::string& log) {
  // glslang: "ERROR: 0:12: 'foo' : undeclared identifier"
  static const std::regex pattern(R"(ERROR: [^:]*:(\d+):)");
  std::smatch m;
  if (std::regex_search(log, m, pattern)) return std::atoi(m[1].str().c_str());
  return -1;
}

}  // namespace

void initializeGlslang() {
  static std::once_flag once;
  std::call_once(once, [] {
    glslang::InitializeProcess();
    std::atexit([] { glslang::FinalizeProcess(); });
  });
}

std::string glslangVersion() {
  return std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) + "." +
         std::to_string(GLSLANG_VERSION_PATCH);
}

bool validateSpirv(const std::vector<uint32_t>& words, std::string& log) {
  spvtools::SpirvTools tools(kTargetEnv);
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t& p, const char* message) {
    log += "spirv-val: " + std::string(message) + " (word " + std::to_string(p.index) + ")\n";
  });
  return tools.Validate(words);
}

SpirvResult compileToSpirv(const std::string& source, Stage stage, Language language, bool optimize) {
  initializeGlslang();
  SpirvResult result;
  const EShLanguage lang = stage == Stage::Vertex ? EShLangVertex : EShLangFragment;
  glslang::TShader shader(lang);
  const char* text = source.c_str();
  shader.setStrings(&text, 1);
  shader.setEntryPoint("main");
  shader.setSourceEntryPoint("main");
  const bool hlsl = language == Language::Hlsl;
  shader.setEnvInput(hlsl ? glslang::EShSourceHlsl : glslang::EShSourceGlsl, lang, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
  EShMessages messages = EShMessages(int(EShMsgSpvRules) | int(EShMsgVulkanRules) | (hlsl ? int(EShMsgReadHlsl) : 0));
  if (!shader.parse(GetDefaultResources(), hlsl ? 500 : 450, false, messages)) {
    result.log = shader.getInfoLog();
    result.errorLine = firstErrorLine(result.log);
    return result;
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    result.log = program.getInfoLog();
    return result;
  }
  glslang::SpvOptions options;
  options.disableOptimizer = true;  // SPIRV-Tools runs below, with our own pass list
  options.validate = false;
  spv::SpvBuildLogger logger;
  glslang::GlslangToSpv(*program.getIntermediate(lang), result.words, &logger, &options);
  std::string validation;
  if (!validateSpirv(result.words, validation)) {
    result.log = "glslang produced invalid SPIR-V:\n" + validation;
    return result;
  }
  if (optimize) {
    spvtools::Optimizer optimizer(kTargetEnv);
    std::string optLog;
    optimizer.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&, const char* m) {
      if (level <= SPV_MSG_ERROR) optLog += std::string(m) + "\n";
    });
    optimizer.RegisterPerformancePasses();
    std::vector<uint32_t> optimized;
    spvtools::OptimizerOptions optimizerOptions;
    optimizerOptions.set_run_validator(false);
    if (!optimizer.Run(result.words.data(), result.words.size(), &optimized, optimizerOptions)) {
      result.log = "spirv-opt failed: " + optLog;
      return result;
    }
    result.words = std::move(optimized);
    if (!validateSpirv(result.words, validation)) {
      result.log = "spirv-opt produced invalid SPIR-V:\n" + validation;
      return result;
    }
  }
  result.ok = true;
  return result;
}

}  // namespace fenyx
