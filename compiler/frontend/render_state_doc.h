// A graph's "render_state" member (docs/formats.md, "Render state"): read and checked, every error at
// its JSON pointer.
#pragma once

#include <string>

#include "base/diagnostics.h"
#include "base/json.h"
#include "layout/render_state.h"

namespace fenyx {

RenderState readRenderState(const JsonValue& value, const std::string& path, DiagnosticList& diags);

}  // namespace fenyx
