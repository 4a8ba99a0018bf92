// Checks and fixtures shared by the fuzz targets.
#pragma once

#include <optional>
#include <string>

#include "base/diagnostics.h"
#include "driver/compile.h"

namespace fenyx::fuzz {

// Every diagnostic formats as one line of printable text (formats-v1 section 5): user strings in
// messages and pointers are escaped, never printed raw. Returns a description of the first bad one.
std::string checkDiagnostics(const DiagnosticList& diags);

// A fixed phong material with numeric parameters (ambientColor, diffuseColor, specularColor,
// specularPower) for the targets that render: loaded once, from memory.
const Material& fixedMaterial();

}  // namespace fenyx::fuzz
