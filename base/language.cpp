#include "base/language.h"

namespace fenyx {

const LanguageInfo& languageInfo(Language language) {
  // GLSL for Vulkan is 440, not 450: fenyx's code needs nothing 4.50 adds, and at 450 glslang's
  // built-in tables also hold the functions of every extension it knows for 4.50 (explicit
  // arithmetic types, ray tracing, mesh shaders...): building them costs each process that compiles
  // GLSL about 13 MB and 80 ms of CPU, half of a one-material `fenyx compile` (bench/README.md,
  // "Peak memory"). The SPIR-V differs only in OpSource and in the vertex-processing stages'
  // gl_PerVertex, which at 440 has no gl_CullDistance.
  static const LanguageInfo kInfo[kLanguageCount] = {
      {"glsl", "GLSL", "#version 440", true, false, true, true, true},
      {"hlsl", "HLSL", "", true, true, true, true, true},
      {"glsl410", "GLSL 4.10", "#version 410 core", false, false, true, true, false},
      {"glsl330", "GLSL 3.30", "#version 330 core", false, false, false, false, false},
      {"essl300", "GLSL ES 3.00", "#version 300 es", false, false, false, false, false},
  };
  return kInfo[int(language)];
}

std::optional<Language> languageNamed(std::string_view target) {
  for (Language l : kLanguages)
    if (target == languageInfo(l).target) return l;
  return std::nullopt;
}

std::string languageTargetList() {
  std::string s;
  for (Language l : kLanguages) s += (s.empty() ? "" : ", ") + std::string(languageInfo(l).target);
  return s + ", " + kMslTarget;
}

std::string sourceFileName(const std::string& material, Language language, Stage stage) {
  const StageInfo& info = stageInfo(stage);
  const LanguageInfo& l = languageInfo(language);
  if (l.hlsl) return material + info.hlslSource;
  if (l.spirv) return material + info.glslSource;
  return material + "." + l.target + info.glslSource;
}

std::string spirvFileName(const std::string& material, Language language, Stage stage) {
  const LanguageInfo& l = languageInfo(language);
  if (!l.spirv) return "";
  return material + (l.hlsl ? stageInfo(stage).hlslSpirv : stageInfo(stage).glslSpirv);
}

}  // namespace fenyx
