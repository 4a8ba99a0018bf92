// User node definitions (subgraphs): "kind": "node" documents with typed inputs, named typed
// outputs and a body of nodes, which a graph (or another definition) lists in its "imports" and
// uses by qualified name, "op": "LIBRARY.NAME". Each is loaded once into an OpDef of the
// importer's scope (NodeLibrary::scopeOver) and inlined by the IR builder like the stdlib's
// compounds. docs/formats.md, "Node definitions and imports", is the user's description.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "frontend/graph_document.h"
#include "frontend/node_library.h"

namespace fenyx {

struct JsonValue;

// The imports of one graph load: every file loaded once (by its canonical path), each qualified
// name defined by one file only, the chain being loaded (for cycles), and the limits.
class ImportSession {
 public:
  // `graphFile`: the graph whose load this is (its folder tree is allowed to every import).
  ImportSession(const std::string& graphFile, const GraphLimits& limits);

  // Reads a document's "imports" (null: it has none) into `scope`, each error at /imports/N of
  // `file`; an error inside an imported file is traced through that import. A failed import marks
  // the scope incomplete (NodeLibrary::markIncomplete).
  void readImports(const JsonValue* imports, const std::string& file, NodeLibrary& scope,
                   DiagnosticList& diags);

  // Every file loaded (or tried) so far, as found, in load order.
  std::vector<std::string> files() const;

  // Loads the definition file at `path` as an import of it would (`fenyx check` on a definition).
  std::shared_ptr<const OpDef> loadAlone(const std::string& path, DiagnosticList& diags);

 private:
  struct Loaded {
    std::shared_ptr<const OpDef> def;  // null: the file failed to load (reported once)
    std::string shownAs;               // the path as found, for messages
  };
  // Loads the definition at `found` (canonical `key`) with its own imports; diagnostics in the
  // file's own terms. `notDefinition`: the file is a document of another kind (no diagnostics).
  std::shared_ptr<const OpDef> load(const std::string& found, const std::string& key, DiagnosticList& diags,
                                    std::string& notDefinition);

  std::string graphFile_;
  GraphLimits limits_;
  std::map<std::string, Loaded> files_;                     // canonical path -> its definition
  std::vector<std::string> loadOrder_;                      // the files as found, in load order
  std::map<std::string, std::string> definedBy_;            // qualified name -> canonical path
  std::vector<std::pair<std::string, std::string>> chain_;  // (canonical, shown) being loaded
};

// Whether `path` is a node definition: a JSON object with "kind": "node" (false when it cannot be
// read or parsed: loading it as a graph reports that).
bool isNodeDefinitionFile(const std::string& path, const GraphLimits& limits = {});

// `fenyx check` on a node definition: loads it and its imports, and types its body (at float where
// its inputs are "T"). Every error in the file's own terms; returns whether there was none.
bool checkNodeDefinitionFile(const std::string& path, DiagnosticList& diags, const GraphLimits& limits = {});

}  // namespace fenyx
