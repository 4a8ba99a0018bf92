#include "compile_instances.h"

#include <filesystem>

namespace fenyx::cli {

namespace {

// The same file however it is named (relative, through ".." or a symlink).
std::string canonical(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
  return ec ? std::filesystem::absolute(path).lexically_normal().string() : p.string();
}

}  // namespace

CompileUnits planCompileUnits(const std::vector<std::string>& arguments, const PathPolicy& paths) {
  CompileUnits units;
  std::vector<std::string> keys;
  for (const std::string& a : arguments) {
    if (isMaterialInstanceFile(a)) {
      units.instances.push_back({a, {}, std::nullopt, 0});
      continue;
    }
    units.graphs.push_back(a);
    keys.push_back(canonical(a));
  }
  for (InstanceJob& job : units.instances) {
    job.instance = loadMaterialInstance(job.file, job.diags, paths);
    if (!job.instance) continue;
    // Refused here, before anything is compiled, so that nothing of its base is written for it.
    if (!job.instance->base.axes.empty()) {
      job.diags.error(job.file, "/base",
                      "the base material has static parameters (variants): an instance names one layout "
                      "to fill, so `fenyx compile` takes an instance of a base without them (a scene "
                      "may pick the base's variant through its parameters)");
      job.instance.reset();
      continue;
    }
    const std::string key = canonical(job.instance->basePath);
    size_t unit = 0;
    while (unit < keys.size() && keys[unit] != key) ++unit;
    if (unit == keys.size()) {
      units.graphs.push_back(job.instance->basePath);
      keys.push_back(key);
    }
    job.unit = unit;
  }
  return units;
}

}  // namespace fenyx::cli
