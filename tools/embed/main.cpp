// fenyx-embed: turns what `fenyx compile` wrote (NAME.layout.json and the four .spv files) into
// C++: NAME.h with one struct per uniform block, every member at its layout offset and checked by
// static_assert, and NAME.cpp with the SPIR-V as uint32_t arrays (types: fenyx/embedded.h). It also
// writes the depfile of a build step (the graph, the scene and the graph's textures), and checks a
// graph's material name before the step compiles it. fenyx_add_materials (FenyxMaterials.cmake)
// runs it; it is not meant to be run by hand, though it can be:
//
//   fenyx-embed --check-name NAME --graph GRAPH
//   fenyx-embed --layout DIR/NAME.layout.json [--graph GRAPH] [--header NAME.h --source NAME.cpp
//               [--namespace NS]] [--depfile FILE --depfile-target OUTPUT [--scene SCENE]]
//   fenyx-embed --instance DIR/NAME.instance.json --header NAME.h --source NAME.cpp [--namespace NS]
//   fenyx-embed --variants DIR/NAME.variants.json [--graph GRAPH] --header NAME.h --source NAME.cpp
//               [--namespace NS]
//
// The code of one material is material_code.h's, of an instance instance_code.h's, of a material
// with variants variant_code.h's (one material's code per variant, and a table to pick one).
// The layout names textures relative to the graph file, so --graph resolves them (without it, they
// are taken relative to the layout's folder).
//
// Exit codes: 0 success, 1 bad input (a message on stderr), 2 bad command line.
#include <array>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "base/atomic_file.h"
#include "base/depfile.h"
#include "base/diagnostics.h"
#include "base/input_file.h"
#include "base/language.h"
#include "base/names.h"
#include "instance_code.h"
#include "layout/read_json.h"
#include "material_code.h"
#include "variant_code.h"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using fenyx::identifierFromStem;  // base/names.h
using fenyx::isIdentifier;
using fenyx::writeFileAtomic;  // base/atomic_file.h

struct Failure {
  std::string message;
};

[[noreturn]] void fail(const std::string& message) {
  throw Failure{message};
}

// Through fenyx's one reader of input files (base/input_file.h): a FIFO, a device or a file past
// the bound is refused at once, never read without end. The bound is far past any layout, graph or
// SPIR-V module fenyx writes.
constexpr uint64_t kMaxInputBytes = uint64_t(256) << 20;

std::string readFile(const fs::path& path) {
  std::string out;
  if (const fenyx::InputFileResult r = fenyx::readInputFile(path.string(), kMaxInputBytes, out); !r)
    fail("cannot read '" + path.string() + "': " + r.message);
  return out;
}

// Writes only when the contents differ, so that an unchanged result keeps its timestamp and
// nothing that includes or compiles it is rebuilt. Through the one atomic writer (base/atomic_file.h).
void writeIfChanged(const fs::path& path, const std::string& contents) {
  std::error_code ec;
  if (fs::exists(path, ec)) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    if (in && s.str() == contents) return;
  }
  std::string error;
  if (!writeFileAtomic(path.string(), contents.data(), contents.size(), error))
    fail("cannot write '" + path.string() + "': " + error);
}

// The material name `fenyx compile` gives a graph (compiler/frontend/graph_document.cpp): its "name", else
// its file stem made an identifier. Like fenyx_add_materials, a name that is not an identifier
// (or a document that is not JSON) falls back to the stem: `fenyx compile` then reports the error.
std::string materialName(const fs::path& graph) {
  Json j = Json::parse(readFile(graph), nullptr, /*allow_exceptions=*/false);
  if (j.is_object() && j.contains("name") && j["name"].is_string() &&
      isIdentifier(j["name"].get<std::string>()))
    return j["name"].get<std::string>();
  return identifierFromStem(graph.stem().string());
}

struct Args {
  std::string layout, header, source, ns = "fenyx::materials", depfile, depfileTarget, graph, scene,
                                      checkName, instance, variants;
};

// A plain material's NAME.h and NAME.cpp (material_code.h): its SPIR-V files are those its layout
// names, beside it.
fenyx::embed::VariantCode materialFiles(const fenyx::Layout& layout, const std::string& fileBase,
                                        const std::string& layoutText, const fs::path& dir,
                                        const fs::path& graphDir, const std::string& ns,
                                        const std::string& headerName) {
  std::vector<fenyx::embed::SpirvArray> arrays = fenyx::embed::spirvArrays(layout);
  for (fenyx::embed::SpirvArray& a : arrays) {
    const fs::path file = dir / layout.fileName(fenyx::spirvFileName(fileBase, a.language, a.stage));
    a.words = fenyx::embed::spirvWords(readFile(file), file.string());
  }
  const fenyx::embed::MaterialCode code = fenyx::embed::materialCode(layout, layoutText, arrays, graphDir);
  const std::string space = ns + "::" + layout.material;
  std::string h =
      "// Generated by fenyx-embed from " + layout.material +
      ".layout.json. Do not edit: edit the graph.\n"
      "// Types: <fenyx/embedded.h>. Every struct member sits at the offset the layout gives it.\n" +
      fenyx::embed::headerIncludes() + "namespace " + space + " {\n\n" + code.declarations +
      "\n}  // namespace " + space + "\n";
  std::string c = "// Generated by fenyx-embed from " + layout.material +
                  ".layout.json and its SPIR-V. Do not edit.\n#include \"" + headerName +
                  "\"\n\n#include <iterator>\n\nnamespace " + space + " {\n\n" + code.definitions +
                  "\n}  // namespace " + space + "\n";
  return {h, c};
}

int usage(const std::string& message) {
  std::fprintf(
      stderr,
      "fenyx-embed: %s\n"
      "usage: fenyx-embed --check-name NAME --graph GRAPH\n"
      "       fenyx-embed --layout NAME.layout.json [--graph GRAPH] [--header OUT.h --source OUT.cpp\n"
      "                   [--namespace NS]] [--depfile FILE --depfile-target OUTPUT [--scene SCENE]]\n"
      "       fenyx-embed --instance NAME.instance.json --header OUT.h --source OUT.cpp [--namespace NS]\n"
      "       fenyx-embed --variants NAME.variants.json [--graph GRAPH] --header OUT.h --source OUT.cpp\n"
      "                   [--namespace NS]\n",
      message.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  std::map<std::string, std::string*> options = {
      {"--layout", &a.layout},     {"--header", &a.header},    {"--source", &a.source},
      {"--namespace", &a.ns},      {"--depfile", &a.depfile},  {"--depfile-target", &a.depfileTarget},
      {"--graph", &a.graph},       {"--scene", &a.scene},      {"--check-name", &a.checkName},
      {"--instance", &a.instance}, {"--variants", &a.variants}};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--version") {
      std::printf("fenyx-embed %s\n", FENYX_VERSION);
      return 0;
    }
    if (arg == "--help" || arg == "-h") {
      usage("writes C++ for a compiled fenyx material");
      return 0;
    }
    auto it = options.find(arg);
    if (it == options.end()) return usage("unknown argument '" + arg + "'");
    if (i + 1 >= argc) return usage(arg + " needs a value");
    *it->second = argv[++i];
  }
  try {
    if (!a.checkName.empty()) {
      if (a.graph.empty()) return usage("--check-name needs --graph");
      const std::string name = materialName(a.graph);
      if (name != a.checkName) {
        std::fprintf(stderr,
                     "%s: error: the material is now named '%s', the build expects '%s': re-run CMake "
                     "(fenyx_add_materials reads the names when it configures)\n",
                     a.graph.c_str(), name.c_str(), a.checkName.c_str());
        return 1;
      }
      return 0;
    }
    if (int(!a.layout.empty()) + int(!a.instance.empty()) + int(!a.variants.empty()) != 1)
      return usage("one of --layout, --instance and --variants is required");
    if (a.header.empty() != a.source.empty()) return usage("--header and --source go together");
    if (a.depfile.empty() != a.depfileTarget.empty())
      return usage("--depfile and --depfile-target go together");
    for (size_t start = 0; start <= a.ns.size();) {
      size_t end = a.ns.find("::", start);
      if (!isIdentifier(a.ns.substr(start, end == std::string::npos ? std::string::npos : end - start)))
        return usage("--namespace '" + a.ns + "' is not a C++ namespace name");
      if (end == std::string::npos) break;
      start = end + 2;
    }
    if (!a.instance.empty()) {  // a material instance's constants (instance_code.h)
      if (a.header.empty() || a.source.empty()) return usage("--instance needs --header and --source");
      try {
        const fenyx::embed::InstanceCode code =
            fenyx::embed::instanceCode(readFile(a.instance), a.ns, fs::path(a.header).filename().string());
        writeIfChanged(a.header, code.header);
        writeIfChanged(a.source, code.source);
      } catch (const std::runtime_error& e) {
        fail(e.what());
      }
      return 0;
    }
    if (!a.variants.empty()) {  // a material with static parameters: one namespace per variant
      if (a.header.empty() || a.source.empty()) return usage("--variants needs --header and --source");
      const fs::path index = a.variants;
      const fs::path graphDir = fs::absolute(a.graph.empty() ? index : fs::path(a.graph)).parent_path();
      try {
        const fenyx::embed::VariantCode code =
            fenyx::embed::variantCode(readFile(index), index.parent_path(), graphDir, a.ns,
                                      fs::path(a.header).filename().string(), readFile);
        writeIfChanged(a.header, code.header);
        writeIfChanged(a.source, code.source);
      } catch (const std::runtime_error& e) {
        fail(e.what());
      }
      return 0;
    }
    const fs::path layoutPath = a.layout;
    const std::string layoutText = readFile(layoutPath);
    const fenyx::LayoutReadResult read = fenyx::readLayoutJson(layoutText);
    if (!read.layout) fail(read.error);
    const fenyx::Layout& layout = *read.layout;

    // Texture paths in the layout are relative to the graph file (without --graph: to the layout).
    const fs::path graphDir =
        a.graph.empty() ? fs::absolute(layoutPath).parent_path() : fs::absolute(a.graph).parent_path();
    if (!a.header.empty()) {
      try {
        const fenyx::embed::VariantCode g =
            materialFiles(layout, read.fileBase, layoutText, layoutPath.parent_path(), graphDir, a.ns,
                          fs::path(a.header).filename().string());
        writeIfChanged(a.header, g.header);
        writeIfChanged(a.source, g.source);
      } catch (const std::runtime_error& e) {
        fail(e.what());
      }
    }
    if (!a.depfile.empty()) {
      std::vector<std::string> deps;
      if (!a.graph.empty()) deps.push_back(fs::absolute(a.graph).lexically_normal().string());
      if (!a.scene.empty()) deps.push_back(fs::absolute(a.scene).lexically_normal().string());
      for (const fenyx::TextureBinding& t : layout.textures)
        if (!t.defaultPath.empty()) deps.push_back(fenyx::embed::texturePath(t.defaultPath, graphDir));
      writeIfChanged(a.depfile,
                     fenyx::depfileText(fs::absolute(a.depfileTarget).lexically_normal().string(), deps));
    }
  } catch (const Failure& f) {
    std::fprintf(stderr, "fenyx-embed: %s: error: %s\n",
                 fenyx::escapeDiagnosticText(!a.instance.empty()   ? a.instance
                                             : !a.variants.empty() ? a.variants
                                             : a.layout.empty()    ? a.graph
                                                                   : a.layout)
                     .c_str(),
                 fenyx::escapeDiagnosticText(f.message).c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fenyx-embed: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
