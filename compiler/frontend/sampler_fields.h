// A texture parameter's "sampler" and "color_space" fields (docs/formats.md, "Texture sampling").
#pragma once

#include <string>

#include "base/diagnostics.h"
#include "base/json.h"
#include "base/texture_sampling.h"

namespace fenyx {

// Reads the fields of the parameter node `node` (at `pointer`) into `out`, which starts at the
// defaults. `isTexture` is false for a numeric parameter, where either field is an error. Every bad
// value gets one diagnostic at its own JSON pointer; returns false when any was reported.
bool readSamplerFields(const JsonValue& node, const std::string& pointer, bool isTexture,
                       const std::string& file, TextureSampling& out, DiagnosticList& diags);

}  // namespace fenyx
