// fenyx's one shader stage type: what the compiler emits, the layout lists and the runtime binds.
#pragma once

#include <cstddef>

namespace fenyx {

enum class Stage { Vertex, Fragment, Geometry, Compute, TessControl, TessEvaluation };
inline constexpr size_t kStageCount = 6;

// A stage's name in layout.json and the suffixes of the files `fenyx compile` writes for it.
struct StageInfo {
  const char* name;  // "vertex"...
  const char* glslSource;
  const char* hlslSource;
  const char* glslSpirv;
  const char* hlslSpirv;
  const char* mslSource;  // nullptr: Metal has no such stage here (docs/formats.md, "Metal (MSL)")
};
const StageInfo& stageInfo(Stage stage);

// Every stage's entry point in what fenyx writes (a layout written by hand may name others).
inline constexpr const char* kEntryPoint = "main";

}  // namespace fenyx
