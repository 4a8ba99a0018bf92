#include "driver/variants.h"

#include <map>
#include <nlohmann/json.hpp>

#include "driver/budgets.h"

namespace fenyx {

namespace {

std::string spirvBytes(const std::vector<uint32_t>& words) {
  return std::string(reinterpret_cast<const char*>(words.data()), words.size() * sizeof(uint32_t));
}

// A variant's stage files, in the order the CLI has always written a material's (sources, SPIR-V,
// Metal), each as (suffix without NAME, bytes).
std::vector<std::pair<std::string, std::string>> stageFiles(const CompiledMaterial& m) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const StageOutput& s : m.stages) files.emplace_back(sourceFileName("", s.language, s.stage), s.source);
  for (const StageOutput& s : m.stages)
    if (languageInfo(s.language).spirv)
      files.emplace_back(spirvFileName("", s.language, s.stage), spirvBytes(s.spirv));
  for (const MetalStage& s : m.metal) files.emplace_back(stageInfo(s.stage).mslSource, s.source);
  return files;
}

}  // namespace

VariantsResult compileVariants(const std::string& path, const CompileOptions& options,
                               const std::vector<StaticPin>& pins) {
  VariantsResult result;
  GraphLimits limits;
  limits.paths = options.paths;
  std::optional<GraphDoc> graph = loadGraphFile(path, result.diags, NodeLibrary::builtin(), limits);
  std::optional<GraphTyping> typing;
  if (graph) typing = typeCheck(*graph, result.diags);
  std::optional<std::vector<StaticChoice>> variants;
  if (typing) variants = enumerateVariants(*graph, pins, budgets::kMaxVariants, result.diags);
  if (!variants) {
    result.status = Status::InputError;
    return result;
  }
  result.axes = staticAxes(*graph);
  std::vector<CompiledMaterial> outputs;
  for (const StaticChoice& choice : *variants) {
    Material material = makeMaterial(*graph, *typing, choice);
    std::optional<std::string> over = budgets::irOverBudget(material.module);
    if (!over && material.displacement) over = budgets::irOverBudget(*material.displacement);
    if (over) {
      result.diags.error(path, "", *over);
      result.status = Status::InputError;
      return result;
    }
    CompileResult r = compileMaterial(material, options);
    result.diags.append(r.diags);
    result.irDump += r.irDump;
    if (!r.output) {
      result.status = r.status;
      return result;
    }
    outputs.push_back(std::move(*r.output));
  }
  result.outputs = std::move(outputs);
  return result;
}

std::vector<std::vector<VariantFile>> variantFiles(std::vector<CompiledMaterial>& outputs) {
  std::vector<std::vector<VariantFile>> all;
  std::map<std::pair<std::string, std::string>, std::string> written;  // (suffix, bytes) -> name
  for (CompiledMaterial& m : outputs) {
    std::vector<VariantFile> files;
    for (auto& [suffix, bytes] : stageFiles(m)) {
      const std::string own = m.fileStem + suffix;
      auto [it, fresh] = written.emplace(std::pair{suffix, bytes}, own);
      if (!fresh) m.layout.sharedFiles[own] = it->second;
      files.push_back({suffix.substr(1), it->second, std::move(bytes)});
    }
    if (!m.layout.sharedFiles.empty()) m.layoutJson = layoutJson(m.layout, m.fileStem);
    files.push_back({"layout.json", m.fileStem + ".layout.json", m.layoutJson});
    all.push_back(std::move(files));
  }
  return all;
}

std::string variantsIndexJson(const std::string& name, const std::vector<StaticAxis>& axes,
                              const std::vector<CompiledMaterial>& outputs,
                              const std::vector<std::vector<VariantFile>>& files) {
  using nlohmann::ordered_json;
  auto valueJson = [&](const std::string& axis, const std::string& value) {
    for (const StaticAxis& a : axes)
      if (a.name == axis && a.isBool) return ordered_json(value == "true");
    return ordered_json(value);
  };
  ordered_json j;
  j["fenyx"] = 1;
  j["kind"] = "variants";
  j["material"] = name;
  ordered_json parameters = ordered_json::array();
  for (const StaticAxis& a : axes) {
    ordered_json values = ordered_json::array();
    for (const std::string& v : a.values) values.push_back(valueJson(a.name, v));
    parameters.push_back({{"name", a.name},
                          {"type", a.isBool ? "bool" : "enum"},
                          {"values", values},
                          {"default", valueJson(a.name, a.values[size_t(a.defaultIndex)])}});
  }
  j["parameters"] = parameters;
  ordered_json variants = ordered_json::array();
  for (size_t i = 0; i < outputs.size(); ++i) {
    const CompiledMaterial& m = outputs[i];
    ordered_json values = ordered_json::object();
    for (const Layout::StaticValue& v : m.layout.staticValues) values[v.name] = valueJson(v.name, v.value);
    ordered_json stageFileNames = ordered_json::object();
    std::string layout;
    for (const VariantFile& f : files[i]) {
      if (f.suffix == "layout.json")
        layout = f.name;
      else
        stageFileNames[f.suffix] = f.name;
    }
    variants.push_back(
        {{"key", m.layout.variantKey}, {"values", values}, {"layout", layout}, {"files", stageFileNames}});
  }
  j["variants"] = variants;
  return j.dump(2) + "\n";
}

}  // namespace fenyx
