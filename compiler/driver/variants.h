// A material's variants compiled together (docs/formats.md, "Static switches and variants"): the
// graph is loaded and checked once, every variant the pins leave is specialized and compiled, and
// NAME.variants.json indexes their files. Identical files are shared: the CLI writes one of each.
#pragma once

#include <string>
#include <vector>

#include "driver/compile.h"

namespace fenyx {

struct VariantsResult {
  Status status = Status::Ok;
  DiagnosticList diags;
  std::string irDump;
  std::vector<StaticAxis> axes;           // none: a graph without static parameters (one output)
  std::vector<CompiledMaterial> outputs;  // one per variant, in enumerateVariants' order; empty on errors
};

// Loads `path` once and compiles each variant (options.variant is ignored). The variant count is
// checked against budgets::kMaxVariants before any is built.
VariantsResult compileVariants(const std::string& path, const CompileOptions& options,
                               const std::vector<StaticPin>& pins);

// A file of a variant's: its name relative to the output directory and its bytes. `suffix` says
// which file of the variant it is ("glsl.frag.spv", "ps.hlsl", "layout.json").
struct VariantFile {
  std::string suffix, name, contents;
};

// Each variant's files, a file whose suffix and bytes an earlier variant already has shared with
// that one (the layouts name the shared files: their JSON is rewritten). Layouts last.
std::vector<std::vector<VariantFile>> variantFiles(std::vector<CompiledMaterial>& outputs);

// NAME.variants.json for `files` (variantFiles' result).
std::string variantsIndexJson(const std::string& name, const std::vector<StaticAxis>& axes,
                              const std::vector<CompiledMaterial>& outputs,
                              const std::vector<std::vector<VariantFile>>& files);

}  // namespace fenyx
