// fenyx-embed --variants: C++ for a material with static parameters (NAME.variants.json,
// docs/formats.md "Static switches and variants"). Each variant's constants are those of a plain
// material (material_code.h) in a namespace of their own, ns::NAME::KEY_NAME; a variant sharing an
// earlier variant's SPIR-V module refers to that variant's array instead of holding a copy; and
// ns::NAME::variants and findVariant(key) pick a variant at run time.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace fenyx::embed {

struct VariantCode {
  std::string header, source;
};

// `indexText` is NAME.variants.json, in `dir` with the files it names; `graphDir` is what texture
// defaults are relative to; `read` reads a file `dir` holds (bounded). Throws std::runtime_error
// naming the field or file at fault.
VariantCode variantCode(const std::string& indexText, const std::filesystem::path& dir,
                        const std::filesystem::path& graphDir, const std::string& ns,
                        const std::string& headerName,
                        const std::function<std::string(const std::filesystem::path&)>& read);

}  // namespace fenyx::embed
