// The generated sources as the gallery shows them: every stage of GLSL 440 and HLSL but the vertex
// stage (the same for every material), each line tagged with the graph node whose statement it
// holds (StageOutput::lineOrigins -> the optimized module's origin -> its /nodes/ID pointer).
#pragma once

#include <string>
#include <vector>

#include "driver/compile.h"

namespace fenyx::gallery {

struct CodeLine {
  std::string text;
  std::string node;  // the node id, or "" for lines of no node
};

struct CodeView {
  std::string title;  // "GLSL fragment stage (seed_phong.frag.glsl)"
  std::vector<CodeLine> lines;
};

std::vector<CodeView> codeViews(const CompiledMaterial& m);

}  // namespace fenyx::gallery
