// Where the files that a document names may lie. A scene names its material, mesh, textures and
// post-process graph, a graph its texture defaults; such a document may come from anywhere, so by
// default every path it names must stay inside the document's own folder tree, symlinks resolved
// (no "../../etc/passwd", no absolute path elsewhere, no symlink out). `--allow-path DIR` (the CLI),
// CompileOptions/LoadOptions::allowedPaths (include/fenyx/compiler.h) and fenyx_add_materials'
// ALLOW_PATHS widen it by further folder trees.
#pragma once

#include <string>
#include <vector>

namespace fenyx {

struct PathPolicy {
  std::vector<std::string> allowedDirs;  // folder trees allowed besides the document's own
  // Library folders (`-L DIR`, in order): where an import that is not found beside the importing
  // document is looked up (frontend/node_definitions.h); their trees are allowed to imports too.
  std::vector<std::string> libraryDirs;
};

// "" when `path` (as the document's reader resolved it: relative paths joined to the document's
// folder) lies inside the folder of `documentPath` or of one of policy.allowedDirs, each resolved
// with realpath (symlinks included; the part of `path` that does not exist yet is taken as
// written). Otherwise, and for a path holding a NUL character (which the system would cut there),
// a message for the diagnostic at the path's JSON pointer. A path that cannot
// be resolved (a symlink loop, a folder that cannot be searched) passes here: opening it fails.
// The message quotes the path as the document wrote it (`written`; `path` when empty), and what
// it resolves to when that differs.
std::string checkNamedPath(const std::string& path, const std::string& documentPath, const PathPolicy& policy,
                           const std::string& written = {});

}  // namespace fenyx
