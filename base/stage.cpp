#include "base/stage.h"

namespace fenyx {

const StageInfo& stageInfo(Stage stage) {
  static const StageInfo kInfo[kStageCount] = {
      {"vertex", ".vert.glsl", ".vs.hlsl", ".glsl.vert.spv", ".hlsl.vert.spv", ".vert.metal"},
      {"fragment", ".frag.glsl", ".ps.hlsl", ".glsl.frag.spv", ".hlsl.frag.spv", ".frag.metal"},
      {"geometry", ".geom.glsl", ".gs.hlsl", ".glsl.geom.spv", ".hlsl.geom.spv", nullptr},
      {"compute", ".comp.glsl", ".cs.hlsl", ".glsl.comp.spv", ".hlsl.comp.spv", ".comp.metal"},
      {"tessellation_control", ".tesc.glsl", ".hs.hlsl", ".glsl.tesc.spv", ".hlsl.tesc.spv", nullptr},
      {"tessellation_evaluation", ".tese.glsl", ".ds.hlsl", ".glsl.tese.spv", ".hlsl.tese.spv", nullptr},
  };
  return kInfo[size_t(stage)];
}

}  // namespace fenyx
