#include "base/path_policy.h"

#include <filesystem>
#include <system_error>

namespace fenyx {
namespace {

namespace fs = std::filesystem;

// The path with every symlink of its existing part resolved, or empty when it cannot be resolved.
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path absolute = fs::absolute(p, ec);
  if (ec) return {};
  fs::path real = fs::weakly_canonical(absolute, ec);
  return ec ? fs::path() : real;
}

// True when `path` is `root` or lies below it (both resolved, compared by components).
bool inside(const fs::path& path, const fs::path& root) {
  auto p = path.begin();
  for (auto r = root.begin(); r != root.end(); ++r, ++p) {
    if (r->empty()) continue;  // a trailing separator
    if (p == path.end() || *p != *r) return false;
  }
  return true;
}

}  // namespace

std::string checkNamedPath(const std::string& path, const std::string& documentPath, const PathPolicy& policy,
                           const std::string& written) {
  // The system's calls end a path at its first NUL: "a.png\u0000.jpg" would open a.png.
  if (path.find('\0') != std::string::npos || written.find('\0') != std::string::npos) {
    std::string shown = written.empty() ? path : written;
    for (size_t at = shown.find('\0'); at != std::string::npos; at = shown.find('\0', at))
      shown.replace(at, 1, "\\u0000");
    return "the path '" + shown + "' holds a NUL character (\\u0000), which no file name can";
  }
  const fs::path target = resolved(path);
  if (target.empty()) return {};
  const fs::path documentDir = fs::path(documentPath).parent_path();
  const fs::path root = resolved(documentDir.empty() ? fs::path(".") : documentDir);
  if (!root.empty() && inside(target, root)) return {};
  for (const std::string& dir : policy.allowedDirs) {
    const fs::path allowed = resolved(dir);
    if (!allowed.empty() && inside(target, allowed)) return {};
  }
  const std::string& asWritten = written.empty() ? path : written;
  return "the path '" + asWritten + "' is outside the document's folder" +
         (root.empty() ? std::string() : " '" + root.string() + "'") +
         (target.string() == asWritten ? std::string(" (symlinks resolved)")
                                       : " (it resolves to '" + target.string() + "', symlinks resolved)") +
         "; name a file inside it, or allow another folder with --allow-path DIR";
}

}  // namespace fenyx
