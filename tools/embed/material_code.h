// fenyx-embed's C++ for one compiled material: what NAME.h declares and NAME.cpp defines inside the
// material's namespace (block structs at the layout's offsets, the SPIR-V arrays, the layout text,
// textures, render state and a fenyx::embed::Material tying them together). A plain material
// (main.cpp) is one of these; a material with variants (variant_code.h) is one per variant.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "layout/model.h"

namespace fenyx::embed {

// One of a material's SPIR-V arrays (glslVertexSpirv, glslFragmentSpirv, hlslVertexSpirv,
// hlslFragmentSpirv; the languages the layout lists only).
struct SpirvArray {
  std::string variable;  // "glslVertexSpirv"
  Stage stage;
  Language language;
  std::vector<uint32_t> words;
  // A variant sharing an earlier variant's module names that variant's array ("other::glslVertexSpirv"):
  // this array is then a reference to it, and its words are not written again.
  std::string aliasOf;
};

// The arrays `layout` needs, words empty: the caller fills them (or aliasOf). Throws
// std::runtime_error where the layout has stages <fenyx/embedded.h> cannot describe.
std::vector<SpirvArray> spirvArrays(const Layout& layout);

// The words of a .spv file's bytes; throws std::runtime_error naming `what` if they are no module.
std::vector<uint32_t> spirvWords(const std::string& bytes, const std::string& what);

struct MaterialCode {
  std::string declarations;  // the header's text inside the namespace
  std::string definitions;   // the source's text inside the namespace
};

// `layoutText` is the layout as written (embedded as layoutJson); `graphDir` is what its texture
// defaults are relative to. Throws std::runtime_error naming the layout field at fault.
MaterialCode materialCode(const Layout& layout, const std::string& layoutText,
                          const std::vector<SpirvArray>& arrays, const std::filesystem::path& graphDir);

// The includes every generated header starts with.
std::string headerIncludes();

// A C++ string literal of `s`.
std::string cString(const std::string& s);

// A texture's default as a layout gives it (relative to the graph file), made absolute.
std::string texturePath(const std::string& asWritten, const std::filesystem::path& graphDir);

}  // namespace fenyx::embed
