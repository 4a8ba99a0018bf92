// The material live in WebGL 2: the gallery's preview scene (node_preview.h) as a WebGL scene
// (web/webgl_scene.h, the essl300 output) and a control per numeric parameter that rewrites the
// parameter's bytes in the FenyxMaterial block (its layout offset) for the page to redraw.
#pragma once

#include <string>
#include <vector>

#include "base/path_policy.h"
#include "driver/compile.h"

namespace fenyx::gallery {

struct ParameterControl {
  std::string name;
  std::string type;    // the layout's member type: "float", "float3", "int", "bool"...
  std::string scalar;  // how the bytes are written: "float", "int", "uint" (bools as 0 or 1)
  uint32_t offset = 0;
  std::vector<double> value;          // the default, one number per component
  std::string widget;                 // "slider" (one per component), "colour" (rgb in [0, 1]), "checkbox"
  double min = 0, max = 1, step = 0;  // sliders; step 0: any value
};

struct LiveView {
  std::string sceneJson;  // "" when WebGL 2 cannot draw the material
  std::string note;       // why not
  std::vector<ParameterControl> controls;
};

LiveView liveView(const Material& material, const CompiledMaterial& compiled, uint32_t size,
                  const PathPolicy& paths);

}  // namespace fenyx::gallery
