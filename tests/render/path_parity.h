// The parity rule, one loop for the example scenes (parity_test.cpp) and for real models, whose
// expected pixels no formula gives: every path's image agrees with the GLSL path's within 5/255 per
// channel on all but 0.1% of the pixels, the silhouette (where the CPU coverage changes within a
// pixel's 8 neighbours) left out, since the rasterizers may round a pixel centre on an edge either
// way. A failure leaves the two images and a diff under failureDir() and names them.
#pragma once

#include <string>
#include <vector>

#include "render_support.h"

namespace fenyx::rtest {

inline constexpr int kParityChannelTolerance = 5;
inline constexpr double kParityFailingFraction = 0.001;

// The CPU reference's result among results (results[i] rendered by paths[i]), or nullptr.
const RenderResult* cpuResult(const std::vector<RenderResult>& results, const std::vector<PathCase>& paths);

// results[i] rendered by paths[i]; results[0] is the reference the others are compared with (the
// GLSL path's for the Vulkan paths, the CPU reference's for the OpenGL ones) and one of them the CPU
// reference's (its coverage gives the silhouette). Adds a failure per path that disagrees, with
// the images written for review as NAME_REF_vs_PATH (NAME_glsl_vs_hlsl); prints each comparison's figures and
// the first pixels over the tolerance.
void expectPathsAgree(const std::vector<RenderResult>& results, const std::vector<PathCase>& paths,
                      const std::string& name);

}  // namespace fenyx::rtest
