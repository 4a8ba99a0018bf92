// The naming rules that graphs, scenes, the CLI and fenyx-embed all apply, written once: what an
// identifier is, how a file stem becomes one, and how long a material name may be.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace fenyx {

// [A-Za-z_][A-Za-z0-9_]*: node ids, graph and parameter names, embed block and namespace names.
bool isIdentifier(std::string_view s);

// A file stem made an identifier: every other character becomes '_', and '_' goes first when the
// stem is empty or starts with a digit. The material name of a graph without a "name".
std::string identifierFromStem(std::string stem);

// The material name names the output files: NAME + the longest suffix (".glsl.tese.spv", 14
// bytes, layout.cpp) must fit in a file name of 255 bytes (NAME_MAX), so 241.
inline constexpr size_t kMaxMaterialNameLength = 241;

}  // namespace fenyx
