// One GL program per material: its stages' sources compiled and linked (the driver's info log in
// the error when either fails), then bound as the layout says, since the dialects carry no binding
// qualifiers: each uniform block to its gl_binding point, each sampler2D (the texture's symbol) to
// its gl_unit.
#pragma once

#include <array>
#include <string>

#include "base/stage.h"
#include "gl/handles.h"
#include "layout/model.h"

namespace fenyx::gl {

using StageSources = std::array<const std::string*, kStageCount>;

bool buildProgram(const StageSources& sources, const Layout& layout, Name* program, std::string* error);

}  // namespace fenyx::gl
