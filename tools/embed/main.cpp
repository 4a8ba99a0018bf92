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
//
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
#include "base/names.h"
#include "instance_code.h"
#include "layout/read_json.h"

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

const std::set<std::string>& cppKeywords() {
  static const std::set<std::string> k = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case",
      "catch", "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval",
      "constexpr", "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype",
      "default", "delete", "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern",
      "false", "float", "for", "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new",
      "noexcept", "not", "not_eq", "nullptr", "operator", "or", "or_eq", "private", "protected", "public",
      "register", "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static",
      "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local", "throw", "true",
      "try", "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual", "void", "volatile",
      "wchar_t", "while", "xor", "xor_eq",
      // macros and names the generated code relies on
      "offsetof", "std", "NULL", "assert", "errno"};
  return k;
}

// A C++ identifier for a layout name: kept as it is unless it is a keyword, reserved (a leading
// underscore and a capital, or a double underscore) or one of the struct's own names.
std::string cppName(const std::string& name, const std::set<std::string>& taken) {
  std::string n = name;
  auto bad = [&](const std::string& s) {
    return cppKeywords().count(s) > 0 || s.find("__") != std::string::npos ||
           (s.size() > 1 && s[0] == '_' && s[1] >= 'A' && s[1] <= 'Z') || taken.count(s) > 0 ||
           s.rfind("_pad_", 0) == 0;
  };
  while (bad(n)) n += "_";
  return n;
}

// `inline constexpr fenyx::embed::RenderState renderState{...};` for the header.
std::string renderStateText(const fenyx::RenderState& r) {
  auto floatText = [](double v) {  // the shortest text that reads back as the same float
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, float(v)).ptr;
    std::string text(buffer, end);
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    return text;
  };
  auto camel = [](std::string_view name) {  // "one_minus_src_alpha" -> "OneMinusSrcAlpha"
    std::string out;
    bool upper = true;
    for (char ch : name) {
      if (ch == '_') {
        upper = true;
        continue;
      }
      out += upper ? char(ch - 'a' + 'A') : ch;
      upper = false;
    }
    return out;
  };
  auto factor = [&](fenyx::BlendFactor f) {
    return "fenyx::embed::BlendFactor::" + camel(blendFactorName(f));
  };
  const fenyx::BlendEquation c = r.color(), a = r.alpha();
  std::string t = "// The pipeline state the material needs (blending, culling, depth).\n";
  t += "inline constexpr fenyx::embed::RenderState renderState{fenyx::embed::BlendMode::" +
       camel(blendModeName(r.blend)) + ", " + (r.premultiplied ? "true" : "false") + ", " +
       floatText(r.alphaCutoff) + "f, fenyx::embed::CullMode::" + camel(cullModeName(r.cull)) + ", " +
       (r.doubleSided ? "true" : "false") + ", " + (r.depthTest ? "true" : "false") + ", " +
       (r.depthWrite ? "true" : "false") + ", " + (r.blends() ? "true" : "false") + ", " + factor(c.src) +
       ", " + factor(c.dst) + ", " + factor(a.src) + ", " + factor(a.dst) + "};\n\n";
  return t;
}

std::string cString(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += char(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c >= 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\%03o", c);
      out += buf;
    } else {
      out += char(c);
    }
  }
  return out + "\"";
}

// A long string as adjacent literals, one line each (compilers cap a single literal's length).
std::string cStringLines(const std::string& s) {
  std::string out;
  size_t start = 0;
  while (start < s.size()) {
    size_t end = s.find('\n', start);
    end = end == std::string::npos ? s.size() : end + 1;
    out += "    " + cString(s.substr(start, end - start)) + "\n";
    start = end;
  }
  if (out.empty()) out = "    \"\"\n";
  return out;
}

// How the generated header spells a layout's value type: the boundary between fenyx::Type and the
// embedding API's fenyx::embed::Type.
struct EmbedSpelling {
  const char* embedType;  // fenyx::embed::Type enumerator
  const char* cppType;    // one element
  uint32_t size;          // bytes of one element
};

EmbedSpelling embedSpelling(fenyx::Type type) {
  switch (type) {
    case fenyx::Type::Float:
      return {"Float", "float", 4};
    case fenyx::Type::Float2:
      return {"Float2", "std::array<float, 2>", 8};
    case fenyx::Type::Float3:
      return {"Float3", "std::array<float, 3>", 12};
    case fenyx::Type::Float4:
      return {"Float4", "std::array<float, 4>", 16};
    case fenyx::Type::Float4x4:
      return {"Float4x4", "std::array<float, 16>", 64};
    case fenyx::Type::Float3x3:  // three rows (or columns) of 16 bytes
      return {"Float3x3", "std::array<float, 12>", 48};
    case fenyx::Type::Uint:
      return {"Uint", "std::uint32_t", 4};
    case fenyx::Type::Int:
      return {"Int", "std::int32_t", 4};
    case fenyx::Type::Int2:
      return {"Int2", "std::array<std::int32_t, 2>", 8};
    case fenyx::Type::Int3:
      return {"Int3", "std::array<std::int32_t, 3>", 12};
    case fenyx::Type::Int4:
      return {"Int4", "std::array<std::int32_t, 4>", 16};
    case fenyx::Type::Uint2:
      return {"Uint2", "std::array<std::uint32_t, 2>", 8};
    case fenyx::Type::Uint3:
      return {"Uint3", "std::array<std::uint32_t, 3>", 12};
    case fenyx::Type::Uint4:
      return {"Uint4", "std::array<std::uint32_t, 4>", 16};
    // A bool is 4 bytes in std140 and in a cbuffer: 1 or 0.
    case fenyx::Type::Bool:
      return {"Bool", "std::uint32_t", 4};
    case fenyx::Type::Bool2:
      return {"Bool2", "std::array<std::uint32_t, 2>", 8};
    case fenyx::Type::Bool3:
      return {"Bool3", "std::array<std::uint32_t, 3>", 12};
    case fenyx::Type::Bool4:
      return {"Bool4", "std::array<std::uint32_t, 4>", 16};
    default:
      fail("unknown member type '" + std::string(fenyx::typeName(type)) + "'");
  }
}

std::vector<uint32_t> readSpirv(const fs::path& path) {
  const std::string bytes = readFile(path);
  if (bytes.size() % 4 != 0 || bytes.size() < 20) fail("'" + path.string() + "' is not a SPIR-V module");
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), bytes.size());
  if (words[0] != 0x07230203u) fail("'" + path.string() + "' is not a SPIR-V module (bad magic number)");
  return words;
}

std::string wordsText(const std::vector<uint32_t>& words) {
  std::string out;
  char buf[16];
  for (size_t i = 0; i < words.size(); ++i) {
    if (i % 8 == 0) out += "    ";
    std::snprintf(buf, sizeof buf, "0x%08xu,", words[i]);
    out += buf;
    out += (i % 8 == 7 || i + 1 == words.size()) ? "\n" : " ";
  }
  return out;
}

struct Generated {
  std::string header, source;
};

// One uniform block: its member table, its struct and the struct's static_asserts.
void emitBlock(const fenyx::UniformBlock& block, std::string& h) {
  const std::string& name = block.name;
  const std::string where = "/uniform_blocks/" + name;
  if (!isIdentifier(name)) fail(where + ": the block name is not an identifier");
  const uint32_t size = block.size, set = block.set, binding = block.binding;
  const std::vector<fenyx::BlockMember>& members = block.members;

  std::set<std::string> taken = {name, "kName", "kSet", "kBinding", "kSize", "kBlock"};
  struct Field {
    std::string cppName, cppType, layoutName, comment;
    uint32_t offset, size;
  };
  std::vector<Field> fields;
  std::string table;
  uint32_t at = 0;
  for (const fenyx::BlockMember& m : members) {
    const std::string& mname = m.name;
    const std::string mwhere = where + "/" + mname;
    const std::string type(fenyx::typeName(m.type));
    const EmbedSpelling t = embedSpelling(m.type);
    const uint32_t offset = m.offset, msize = m.size, arraySize = m.arraySize, stride = m.arrayStride;
    const bool rowMajor = m.rowMajor;
    if (offset % 4 != 0) fail(mwhere + ": offset " + std::to_string(offset) + " is not a multiple of 4");
    if (offset < at) fail(mwhere + ": members overlap or are not in offset order");
    if (uint64_t(offset) + msize > size) fail(mwhere + ": the member ends past the block");
    std::string cppType = t.cppType;
    std::string comment = "offset " + std::to_string(offset) + ": " + type;
    if (m.type == fenyx::Type::Float4x4)
      comment += rowMajor ? ", row-major (element 4 * row + column)" : ", column-major";
    if (m.type == fenyx::Type::Float3x3)
      comment += rowMajor ? ", row-major (element 4 * row + column; 4 * row + 3 unused)"
                          : ", column-major (element 4 * column + row; 4 * column + 3 unused)";
    if (arraySize) {
      if (stride < t.size || stride % 4 != 0)
        fail(mwhere + ": array stride " + std::to_string(stride) + " is invalid");
      if (msize != stride * arraySize) fail(mwhere + ": size is not array_size * array_stride");
      const std::string element =
          stride == t.size ? cppType
                           : "fenyx::embed::Padded<" + cppType + ", " + std::to_string(stride - t.size) + ">";
      cppType = "std::array<" + element + ", " + std::to_string(arraySize) + ">";
      comment += "[" + std::to_string(arraySize) + "], stride " + std::to_string(stride);
    } else if (msize != t.size) {
      fail(mwhere + ": size " + std::to_string(msize) + " does not match type " + type);
    }
    if (offset > at) {
      fields.push_back({"_pad_" + std::to_string(at),
                        "std::array<std::uint32_t, " + std::to_string((offset - at) / 4) + ">", "", "", at,
                        offset - at});
    }
    const std::string cpp = cppName(mname, taken);
    taken.insert(cpp);
    fields.push_back({cpp, cppType, mname, comment, offset, msize});
    at = offset + msize;
    char row[512];
    std::snprintf(row, sizeof row, "    {%s, %s, fenyx::embed::Type::%s, %u, %u, %u, %u, %s},\n",
                  cString(mname).c_str(), cString(m.symbol).c_str(), t.embedType, offset, msize, arraySize,
                  stride, rowMajor ? "true" : "false");
    table += row;
  }
  if (size % 4 != 0) fail(where + ": size " + std::to_string(size) + " is not a multiple of 4");
  if (size > at)
    fields.push_back({"_pad_" + std::to_string(at),
                      "std::array<std::uint32_t, " + std::to_string((size - at) / 4) + ">", "", "", at,
                      size - at});

  const bool vertex = block.vertex, fragment = block.fragment;
  std::string stages = vertex && fragment ? "vertex and fragment"
                       : vertex           ? "vertex"
                       : fragment         ? "fragment"
                                          : "none";
  h += "// Uniform block " + name + ": set " + std::to_string(set) + ", binding " + std::to_string(binding) +
       ", " + std::to_string(size) + " bytes, read by the " + stages + " stage" +
       (vertex && fragment ? "s" : "") + ".\n";
  const size_t count = members.size();
  if (count) {
    h += "inline constexpr fenyx::embed::Member " + name + "_members[] = {\n" + table + "};\n";
  }
  h += "struct " + name + " {\n";
  for (const Field& f : fields) {
    std::string line = "  " + f.cppType + " " + f.cppName + "{};";
    if (!f.comment.empty()) {
      if (line.size() < 64) line.resize(64, ' ');
      line += " // " + f.comment;
      if (f.cppName != f.layoutName) line += " (layout name '" + f.layoutName + "')";
    }
    h += line + "\n";
  }
  h += "\n  static constexpr const char* kName = " + cString(name) + ";\n";
  h += "  static constexpr std::uint32_t kSet = " + std::to_string(set) +
       ", kBinding = " + std::to_string(binding) + ", kSize = " + std::to_string(size) + ";\n";
  h += "  static constexpr fenyx::embed::Block kBlock{" + cString(name) + ", " + std::to_string(set) + ", " +
       std::to_string(binding) + ", " + std::to_string(size) + ", " + (vertex ? "true" : "false") + ", " +
       (fragment ? "true" : "false") + ", " + (count ? name + "_members" : std::string("nullptr")) + ", " +
       std::to_string(count) + "};\n";
  h += "};\n";
  h += "static_assert(std::is_standard_layout_v<" + name + ">);\n";
  for (const Field& f : fields) {
    if (f.layoutName.empty()) continue;
    h += "static_assert(offsetof(" + name + ", " + f.cppName + ") == " + std::to_string(f.offset) + ", " +
         cString("layout: " + name + "." + f.layoutName + " is at offset " + std::to_string(f.offset)) +
         ");\n";
    h += "static_assert(sizeof(" + name + "::" + f.cppName + ") == " + std::to_string(f.size) + ");\n";
  }
  h += "static_assert(sizeof(" + name + ") == " + std::to_string(size) + ", " +
       cString("layout: " + name + " is " + std::to_string(size) + " bytes") + ");\n\n";
}

// The sampler members of a fenyx::embed::Texture initializer, in declaration order.
std::string samplerFields(const fenyx::TextureSampling& s) {
  auto wrap = [](fenyx::TextureWrap w) {
    return std::string(w == fenyx::TextureWrap::Clamp    ? "fenyx::embed::Wrap::Clamp"
                       : w == fenyx::TextureWrap::Mirror ? "fenyx::embed::Wrap::Mirror"
                                                         : "fenyx::embed::Wrap::Repeat");
  };
  return std::string(s.filter == fenyx::TextureFilter::Nearest ? "fenyx::embed::Filter::Nearest"
                                                               : "fenyx::embed::Filter::Linear") +
         ", " + wrap(s.wrapU) + ", " + wrap(s.wrapV) + ", " + (s.mipmaps ? "true" : "false") + ", " +
         (s.colorSpace == fenyx::ColorSpace::Srgb ? "true" : "false");
}

// A texture's default as the layout gives it (relative to the graph file) made absolute.
std::string texturePath(const std::string& asWritten, const fs::path& graphDir) {
  if (asWritten.empty()) return asWritten;
  fs::path p(asWritten);
  return (p.is_absolute() ? p : fs::absolute(graphDir / p)).lexically_normal().string();
}

Generated generate(const fenyx::Layout& layout, const std::string& fileBase, const std::string& layoutText,
                   const fs::path& dir, const fs::path& graphDir, const std::string& ns,
                   const std::string& headerName) {
  const std::string& material = layout.material;
  if (!isIdentifier(material)) fail("/material: '" + material + "' is not an identifier");
  std::map<std::string, std::string> entry;  // stage -> entry point
  std::map<std::string, std::vector<uint32_t>> spirv;
  for (fenyx::Stage s : layout.stages()) {
    const fenyx::StageInfo& info = fenyx::stageInfo(s);
    entry[info.name] = fenyx::kEntryPoint;
    // Only the languages compiled (`fenyx compile --target`): the layout lists their files.
    if (layout.targets.glsl)
      spirv["glsl_" + std::string(info.name)] = readSpirv(dir / (fileBase + info.glslSpirv));
    if (layout.targets.hlsl)
      spirv["hlsl_" + std::string(info.name)] = readSpirv(dir / (fileBase + info.hlslSpirv));
  }
  // The arrays of each language compiled: (variable, key into spirv).
  std::vector<std::pair<std::string, std::string>> arrays;
  if (layout.targets.glsl)
    arrays.insert(arrays.end(), {{"glslVertexSpirv", "glsl_vertex"}, {"glslFragmentSpirv", "glsl_fragment"}});
  if (layout.targets.hlsl)
    arrays.insert(arrays.end(), {{"hlslVertexSpirv", "hlsl_vertex"}, {"hlslFragmentSpirv", "hlsl_fragment"}});
  // <fenyx/embedded.h> describes a vertex + fragment pipeline; a stage it has no member for would be
  // dropped silently.
  for (const auto& stageEntry : entry)
    if (stageEntry.first != "vertex" && stageEntry.first != "fragment")
      fail("/stages: the material has a " + stageEntry.first +
           " stage, which fenyx-embed cannot embed yet; bind its .spv files as the layout lists them");
  for (const auto& [var, key] : arrays)
    if (!spirv.count(key)) fail("/stages: the layout lacks a vertex or a fragment stage");

  std::string h;
  h += "// Generated by fenyx-embed from " + material + ".layout.json. Do not edit: edit the graph.\n";
  h += "// Types: <fenyx/embedded.h>. Every struct member sits at the offset the layout gives it.\n";
  h += "#pragma once\n\n#include <array>\n#include <cstddef>\n#include <cstdint>\n#include <type_traits>\n\n";
  h += "#include <fenyx/embedded.h>\n\n";
  h += "namespace " + ns + "::" + material + " {\n\n";
  h += "inline constexpr const char* name = " + cString(material) + ";\n";
  h += "inline constexpr const char* vertexEntryPoint = " + cString(entry["vertex"]) + ";\n";
  h += "inline constexpr const char* fragmentEntryPoint = " + cString(entry["fragment"]) + ";\n\n";
  h += std::string("// SPIR-V words of each stage, through glslang's ") +
       (layout.targets.glsl && layout.targets.hlsl ? "GLSL and HLSL front ends"
        : layout.targets.glsl                      ? "GLSL front end (compiled for GLSL only)"
                                                   : "HLSL front end (compiled for HLSL only)") +
       ".\n";
  for (const auto& [var, key] : arrays)
    h += "extern const std::uint32_t " + var + "[" + std::to_string(spirv[key].size()) + "];\n";
  h += "// NAME.layout.json, as fenyx compile wrote it (fenyx::vk::DrawRequest::layout parses it).\n";
  h += "extern const char layoutJson[];\n\n";

  // Vertex inputs.
  std::string inputs;
  size_t inputCount = 0;
  for (const fenyx::VertexInput& v : layout.vertexInputs) {
    const EmbedSpelling t = embedSpelling(v.type);
    inputs += "    {" + cString(v.name) + ", " + std::to_string(v.location) +
              ", fenyx::embed::Type::" + t.embedType + ", " + cString(v.semantic) + "},\n";
    ++inputCount;
  }
  h += "inline constexpr fenyx::embed::VertexInput vertexInputs[] = {\n" + inputs + "};\n\n";
  h += renderStateText(layout.state());

  std::vector<std::string> blockNames;
  for (const fenyx::UniformBlock& b : layout.blocks) {
    emitBlock(b, h);
    blockNames.push_back(b.name);
  }

  // Textures and their samplers.
  std::string textures;
  std::vector<std::string> textureNames;
  h += "// One per texture parameter: the sampled image's binding, its sampler's, and the default PNG.\n";
  h += "namespace textures {\n";
  std::set<std::string> takenTextures;
  for (const fenyx::TextureBinding& t : layout.textures) {
    const std::string cpp = cppName(t.name, takenTextures);
    takenTextures.insert(cpp);
    const std::string path = texturePath(t.defaultPath, graphDir);
    h += "inline constexpr fenyx::embed::Texture " + cpp + "{" + cString(t.name) + ", " +
         std::to_string(t.set) + ", " + std::to_string(t.textureBinding) + ", " +
         std::to_string(t.samplerBinding) + ", " + (t.fragment ? "true" : "false") + ", " + cString(path) +
         ", " + samplerFields(t.sampling) + "};\n";
    textureNames.push_back(cpp);
  }
  h += "}  // namespace textures\n\n";
  h += "// Everything above in one value, for code that handles any material.\n";
  h += "extern const fenyx::embed::Material material;\n\n";
  h += "}  // namespace " + ns + "::" + material + "\n";

  std::string c;
  c += "// Generated by fenyx-embed from " + material + ".layout.json and its SPIR-V. Do not edit.\n";
  c += "#include \"" + headerName + "\"\n\n#include <iterator>\n\n";
  c += "namespace " + ns + "::" + material + " {\n\n";
  for (const auto& [var, key] : arrays)
    c += "const std::uint32_t " + var + "[" + std::to_string(spirv[key].size()) + "] = {\n" +
         wordsText(spirv[key]) + "};\n\n";
  c += "const char layoutJson[] =\n" + cStringLines(layoutText) + ";\n\n";
  c += "namespace {\n";
  c += "constexpr fenyx::embed::Block blocks[] = {";
  for (size_t i = 0; i < blockNames.size(); ++i) c += (i ? ", " : "") + blockNames[i] + "::kBlock";
  if (blockNames.empty()) c += "{}";
  c += "};\n";
  c += "constexpr fenyx::embed::Texture textureList[] = {";
  for (size_t i = 0; i < textureNames.size(); ++i)
    c += (i ? ", " : "") + std::string("textures::") + textureNames[i];
  if (textureNames.empty()) c += "{}";
  c += "};\n";
  c += "}  // namespace\n\n";
  // A language not compiled has no array: its stages are {nullptr, 0, entry point}.
  auto spirvRef = [&](const std::string& var, const std::string& entryPoint) {
    const bool compiled = var.starts_with("glsl") ? layout.targets.glsl : layout.targets.hlsl;
    if (!compiled) return "{nullptr, 0, " + cString(entryPoint) + "}";
    return "{" + var + ", std::size(" + var + "), " + cString(entryPoint) + "}";
  };
  c += "const fenyx::embed::Material material{\n";
  c += "    " + cString(material) + ",\n";
  c += "    " + spirvRef("glslVertexSpirv", entry["vertex"]) + ",\n";
  c += "    " + spirvRef("glslFragmentSpirv", entry["fragment"]) + ",\n";
  c += "    " + spirvRef("hlslVertexSpirv", entry["vertex"]) + ",\n";
  c += "    " + spirvRef("hlslFragmentSpirv", entry["fragment"]) + ",\n";
  c += "    blocks, " + std::to_string(blockNames.size()) + ",\n";
  c += "    textureList, " + std::to_string(textureNames.size()) + ",\n";
  c += "    vertexInputs, " + std::to_string(inputCount) + ",\n";
  c += "    layoutJson};\n\n";
  c += "}  // namespace " + ns + "::" + material + "\n";
  return {h, c};
}

struct Args {
  std::string layout, header, source, ns = "fenyx::materials", depfile, depfileTarget, graph, scene,
                                      checkName, instance;
};

int usage(const std::string& message) {
  std::fprintf(
      stderr,
      "fenyx-embed: %s\n"
      "usage: fenyx-embed --check-name NAME --graph GRAPH\n"
      "       fenyx-embed --layout NAME.layout.json [--graph GRAPH] [--header OUT.h --source OUT.cpp\n"
      "                   [--namespace NS]] [--depfile FILE --depfile-target OUTPUT [--scene SCENE]]\n"
      "       fenyx-embed --instance NAME.instance.json --header OUT.h --source OUT.cpp [--namespace NS]\n",
      message.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  std::map<std::string, std::string*> options = {
      {"--layout", &a.layout},    {"--header", &a.header},   {"--source", &a.source},
      {"--namespace", &a.ns},     {"--depfile", &a.depfile}, {"--depfile-target", &a.depfileTarget},
      {"--graph", &a.graph},      {"--scene", &a.scene},     {"--check-name", &a.checkName},
      {"--instance", &a.instance}};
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
    if (a.layout.empty() && a.instance.empty()) return usage("--layout or --instance is required");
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
    const fs::path layoutPath = a.layout;
    const std::string layoutText = readFile(layoutPath);
    const fenyx::LayoutReadResult read = fenyx::readLayoutJson(layoutText);
    if (!read.layout) fail(read.error);
    const fenyx::Layout& layout = *read.layout;

    // Texture paths in the layout are relative to the graph file (without --graph: to the layout).
    const fs::path graphDir =
        a.graph.empty() ? fs::absolute(layoutPath).parent_path() : fs::absolute(a.graph).parent_path();
    if (!a.header.empty()) {
      Generated g = generate(layout, read.fileBase, layoutText, layoutPath.parent_path(), graphDir, a.ns,
                             fs::path(a.header).filename().string());
      writeIfChanged(a.header, g.header);
      writeIfChanged(a.source, g.source);
    }
    if (!a.depfile.empty()) {
      std::vector<std::string> deps;
      if (!a.graph.empty()) deps.push_back(fs::absolute(a.graph).lexically_normal().string());
      if (!a.scene.empty()) deps.push_back(fs::absolute(a.scene).lexically_normal().string());
      for (const fenyx::TextureBinding& t : layout.textures)
        if (!t.defaultPath.empty()) deps.push_back(texturePath(t.defaultPath, graphDir));
      writeIfChanged(a.depfile,
                     fenyx::depfileText(fs::absolute(a.depfileTarget).lexically_normal().string(), deps));
    }
  } catch (const Failure& f) {
    std::fprintf(stderr, "fenyx-embed: %s: error: %s\n",
                 fenyx::escapeDiagnosticText(!a.instance.empty() ? a.instance
                                             : a.layout.empty()  ? a.graph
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
