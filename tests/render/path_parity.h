// The parity rule of render scenes whose expected pixels no formula gives (real models): every
// path's image agrees with the GLSL path's within 5/255 per channel on all but 0.1% of the pixels,
// the silhouette (where the CPU coverage changes within a pixel's 8 neighbours) left out, as
// parity_test.cpp holds the example scenes.
#pragma once

#include <string>
#include <vector>

#include "render_support.h"

namespace fenyx::rtest {

inline constexpr int kParityChannelTolerance = 5;
inline constexpr double kParityFailingFraction = 0.001;

// results[i] rendered by paths[i]; results[0] is the GLSL path's and one of them the CPU
// reference's (its coverage gives the silhouette). Adds a failure per path that disagrees, with
// the images written for review; prints each comparison's figures.
void expectPathsAgree(const std::vector<RenderResult>& results, const std::vector<PathCase>& paths,
                      const std::string& name);

}  // namespace fenyx::rtest
