// The shading languages fenyx prints, in one table: what `--target` calls each, the files it
// writes, and whether fenyx compiles it to SPIR-V (the Vulkan languages) or only prints and checks
// it (the OpenGL and OpenGL ES dialects of GLSL, docs/formats.md "OpenGL and OpenGL ES").
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "base/stage.h"

namespace fenyx {

// Glsl: GLSL 440 for Vulkan. Hlsl: shader model 5 style HLSL. Glsl410, Glsl330: desktop OpenGL 4.1
// and 3.3 core. Essl300: OpenGL ES 3.0 and WebGL 2.
enum class Language { Glsl, Hlsl, Glsl410, Glsl330, Essl300 };
inline constexpr int kLanguageCount = 5;
inline constexpr Language kLanguages[kLanguageCount] = {Language::Glsl, Language::Hlsl, Language::Glsl410,
                                                        Language::Glsl330, Language::Essl300};

struct LanguageInfo {
  const char* target;   // the --target name and the layout's key for a stage's file: "glsl", "glsl410"
  const char* title;    // in messages: "GLSL", "HLSL", "GLSL 4.10", "GLSL ES 3.00"
  const char* version;  // the #version line every file of it starts with ("" for HLSL)
  bool spirv;           // fenyx compiles it to SPIR-V (GLSL 440 and HLSL)
  bool hlsl;            // HLSL (its file names are NAME.vs.hlsl...)
  // For the OpenGL dialects: the stages the language has that fenyx prints (GLSL 3.30 and ES 3.00
  // lack tessellation; ES 3.00 lacks geometry; none of them has compute before 4.30 / ES 3.10).
  bool geometry, tessellation, compute;
};
const LanguageInfo& languageInfo(Language language);
std::optional<Language> languageNamed(std::string_view target);
// The Metal target: no printed language (SPIRV-Cross converts the GLSL path's SPIR-V), so no Language.
inline constexpr const char* kMslTarget = "msl";
// "glsl, hlsl, glsl410, glsl330, essl300, msl": every target name, for messages.
std::string languageTargetList();

// The files `fenyx compile` writes for a stage: NAME.frag.glsl, NAME.ps.hlsl, NAME.glsl410.frag.glsl
// (the dialect before the stage, so glslangValidator still reads the stage from the name).
std::string sourceFileName(const std::string& material, Language language, Stage stage);
// NAME.glsl.frag.spv, NAME.hlsl.frag.spv; "" for a language fenyx does not compile to SPIR-V.
std::string spirvFileName(const std::string& material, Language language, Stage stage);

}  // namespace fenyx
