#include "material_code.h"

#include <charconv>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>

#include "base/names.h"

namespace fenyx::embed {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& message) {
  throw std::runtime_error(message);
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
std::string renderStateText(const RenderState& r) {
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
  auto factor = [&](BlendFactor f) { return "fenyx::embed::BlendFactor::" + camel(blendFactorName(f)); };
  const BlendEquation c = r.color(), a = r.alpha();
  std::string t = "// The pipeline state the material needs (blending, culling, depth).\n";
  t += "inline constexpr fenyx::embed::RenderState renderState{fenyx::embed::BlendMode::" +
       camel(blendModeName(r.blend)) + ", " + (r.premultiplied ? "true" : "false") + ", " +
       floatText(r.alphaCutoff) + "f, fenyx::embed::CullMode::" + camel(cullModeName(r.cull)) + ", " +
       (r.doubleSided ? "true" : "false") + ", " + (r.depthTest ? "true" : "false") + ", " +
       (r.depthWrite ? "true" : "false") + ", " + (r.blends() ? "true" : "false") + ", " + factor(c.src) +
       ", " + factor(c.dst) + ", " + factor(a.src) + ", " + factor(a.dst) + "};\n\n";
  return t;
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

EmbedSpelling embedSpelling(Type type) {
  switch (type) {
    case Type::Float:
      return {"Float", "float", 4};
    case Type::Float2:
      return {"Float2", "std::array<float, 2>", 8};
    case Type::Float3:
      return {"Float3", "std::array<float, 3>", 12};
    case Type::Float4:
      return {"Float4", "std::array<float, 4>", 16};
    case Type::Float4x4:
      return {"Float4x4", "std::array<float, 16>", 64};
    case Type::Float3x3:  // three rows (or columns) of 16 bytes
      return {"Float3x3", "std::array<float, 12>", 48};
    case Type::Uint:
      return {"Uint", "std::uint32_t", 4};
    case Type::Int:
      return {"Int", "std::int32_t", 4};
    case Type::Int2:
      return {"Int2", "std::array<std::int32_t, 2>", 8};
    case Type::Int3:
      return {"Int3", "std::array<std::int32_t, 3>", 12};
    case Type::Int4:
      return {"Int4", "std::array<std::int32_t, 4>", 16};
    case Type::Uint2:
      return {"Uint2", "std::array<std::uint32_t, 2>", 8};
    case Type::Uint3:
      return {"Uint3", "std::array<std::uint32_t, 3>", 12};
    case Type::Uint4:
      return {"Uint4", "std::array<std::uint32_t, 4>", 16};
    // A bool is 4 bytes in std140 and in a cbuffer: 1 or 0.
    case Type::Bool:
      return {"Bool", "std::uint32_t", 4};
    case Type::Bool2:
      return {"Bool2", "std::array<std::uint32_t, 2>", 8};
    case Type::Bool3:
      return {"Bool3", "std::array<std::uint32_t, 3>", 12};
    case Type::Bool4:
      return {"Bool4", "std::array<std::uint32_t, 4>", 16};
    default:
      fail("unknown member type '" + std::string(typeName(type)) + "'");
  }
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

// One uniform block: its member table, its struct and the struct's static_asserts.
void emitBlock(const UniformBlock& block, std::string& h) {
  const std::string& name = block.name;
  const std::string where = "/uniform_blocks/" + name;
  if (!isIdentifier(name)) fail(where + ": the block name is not an identifier");
  const uint32_t size = block.size, set = block.set, binding = block.binding;
  const std::vector<BlockMember>& members = block.members;

  std::set<std::string> taken = {name, "kName", "kSet", "kBinding", "kSize", "kBlock"};
  struct Field {
    std::string cppName, cppType, layoutName, comment;
    uint32_t offset, size;
  };
  std::vector<Field> fields;
  std::string table;
  uint32_t at = 0;
  for (const BlockMember& m : members) {
    const std::string& mname = m.name;
    const std::string mwhere = where + "/" + mname;
    const std::string type(typeName(m.type));
    const EmbedSpelling t = embedSpelling(m.type);
    const uint32_t offset = m.offset, msize = m.size, arraySize = m.arraySize, stride = m.arrayStride;
    const bool rowMajor = m.rowMajor;
    if (offset % 4 != 0) fail(mwhere + ": offset " + std::to_string(offset) + " is not a multiple of 4");
    if (offset < at) fail(mwhere + ": members overlap or are not in offset order");
    if (uint64_t(offset) + msize > size) fail(mwhere + ": the member ends past the block");
    std::string cppType = t.cppType;
    std::string comment = "offset " + std::to_string(offset) + ": " + type;
    if (m.type == Type::Float4x4)
      comment += rowMajor ? ", row-major (element 4 * row + column)" : ", column-major";
    if (m.type == Type::Float3x3)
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
std::string samplerFields(const TextureSampling& s) {
  auto wrap = [](TextureWrap w) {
    return std::string(w == TextureWrap::Clamp    ? "fenyx::embed::Wrap::Clamp"
                       : w == TextureWrap::Mirror ? "fenyx::embed::Wrap::Mirror"
                                                  : "fenyx::embed::Wrap::Repeat");
  };
  return std::string(s.filter == TextureFilter::Nearest ? "fenyx::embed::Filter::Nearest"
                                                        : "fenyx::embed::Filter::Linear") +
         ", " + wrap(s.wrapU) + ", " + wrap(s.wrapV) + ", " + (s.mipmaps ? "true" : "false") + ", " +
         (s.colorSpace == ColorSpace::Srgb ? "true" : "false");
}

}  // namespace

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

// A texture's default as the layout gives it (relative to the graph file) made absolute.
std::string texturePath(const std::string& asWritten, const fs::path& graphDir) {
  if (asWritten.empty()) return asWritten;
  fs::path p(asWritten);
  return (p.is_absolute() ? p : fs::absolute(graphDir / p)).lexically_normal().string();
}

std::string headerIncludes() {
  return "#pragma once\n\n#include <array>\n#include <cstddef>\n#include <cstdint>\n#include "
         "<type_traits>\n\n"
         "#include <fenyx/embedded.h>\n\n";
}

std::vector<uint32_t> spirvWords(const std::string& bytes, const std::string& what) {
  if (bytes.size() % 4 != 0 || bytes.size() < 20) fail("'" + what + "' is not a SPIR-V module");
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), bytes.size());
  if (words[0] != 0x07230203u) fail("'" + what + "' is not a SPIR-V module (bad magic number)");
  return words;
}

std::vector<SpirvArray> spirvArrays(const Layout& layout) {
  // <fenyx/embedded.h> describes a vertex + fragment pipeline; a stage it has no member for would be
  // dropped silently.
  for (Stage s : layout.stages())
    if (s != Stage::Vertex && s != Stage::Fragment)
      fail(std::string("/stages: the material has a ") + stageInfo(s).name +
           " stage, which fenyx-embed cannot embed yet; bind its .spv files as the layout lists them");
  if (layout.stages() != std::vector<Stage>{Stage::Vertex, Stage::Fragment})
    fail("/stages: the layout lacks a vertex or a fragment stage");
  // Only the languages compiled (`fenyx compile --target`): the layout lists their files.
  std::vector<SpirvArray> arrays;
  if (layout.targets.glsl) {
    arrays.push_back({"glslVertexSpirv", Stage::Vertex, Language::Glsl, {}, {}});
    arrays.push_back({"glslFragmentSpirv", Stage::Fragment, Language::Glsl, {}, {}});
  }
  if (layout.targets.hlsl) {
    arrays.push_back({"hlslVertexSpirv", Stage::Vertex, Language::Hlsl, {}, {}});
    arrays.push_back({"hlslFragmentSpirv", Stage::Fragment, Language::Hlsl, {}, {}});
  }
  return arrays;
}

MaterialCode materialCode(const Layout& layout, const std::string& layoutText,
                          const std::vector<SpirvArray>& arrays, const fs::path& graphDir) {
  const std::string& material = layout.material;
  if (!isIdentifier(material)) fail("/material: '" + material + "' is not an identifier");
  const std::string vertexEntry = layout.entryPoint(Stage::Vertex);
  const std::string fragmentEntry = layout.entryPoint(Stage::Fragment);

  std::string h;
  h += "inline constexpr const char* name = " + cString(material) + ";\n";
  if (!layout.variantKey.empty())
    h += "inline constexpr const char* variantKey = " + cString(layout.variantKey) + ";\n";
  h += "inline constexpr const char* vertexEntryPoint = " + cString(vertexEntry) + ";\n";
  h += "inline constexpr const char* fragmentEntryPoint = " + cString(fragmentEntry) + ";\n\n";
  h += std::string("// SPIR-V words of each stage, through glslang's ") +
       (layout.targets.glsl && layout.targets.hlsl ? "GLSL and HLSL front ends"
        : layout.targets.glsl                      ? "GLSL front end (compiled for GLSL only)"
                                                   : "HLSL front end (compiled for HLSL only)") +
       ".\n";
  for (const SpirvArray& a : arrays) {
    const std::string type =
        "const std::uint32_t (&" + a.variable + ")[" + std::to_string(a.words.size()) + "]";
    if (a.aliasOf.empty())
      h += "extern const std::uint32_t " + a.variable + "[" + std::to_string(a.words.size()) + "];\n";
    else  // the same module as an earlier variant's: a reference to that variant's array
      h += "inline constexpr " + type + " = " + a.aliasOf + ";\n";
  }
  h += "// NAME.layout.json, as fenyx compile wrote it (fenyx::vk::DrawRequest::layout parses it).\n";
  h += "extern const char layoutJson[];\n\n";

  // Vertex inputs.
  std::string inputs;
  size_t inputCount = 0;
  for (const VertexInput& v : layout.vertexInputs) {
    const EmbedSpelling t = embedSpelling(v.type);
    inputs += "    {" + cString(v.name) + ", " + std::to_string(v.location) +
              ", fenyx::embed::Type::" + t.embedType + ", " + cString(v.semantic) + "},\n";
    ++inputCount;
  }
  h += "inline constexpr fenyx::embed::VertexInput vertexInputs[] = {\n" + inputs + "};\n\n";
  h += renderStateText(layout.state());

  std::vector<std::string> blockNames;
  for (const UniformBlock& b : layout.blocks) {
    emitBlock(b, h);
    blockNames.push_back(b.name);
  }

  // Textures and their samplers.
  std::vector<std::string> textureNames;
  h += "// One per texture parameter: the sampled image's binding, its sampler's, and the default PNG.\n";
  h += "namespace textures {\n";
  std::set<std::string> takenTextures;
  for (const TextureBinding& t : layout.textures) {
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
  h += "extern const fenyx::embed::Material material;\n";

  std::string c;
  for (const SpirvArray& a : arrays)
    if (a.aliasOf.empty())
      c += "const std::uint32_t " + a.variable + "[" + std::to_string(a.words.size()) + "] = {\n" +
           wordsText(a.words) + "};\n\n";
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
  c += "    " + spirvRef("glslVertexSpirv", vertexEntry) + ",\n";
  c += "    " + spirvRef("glslFragmentSpirv", fragmentEntry) + ",\n";
  c += "    " + spirvRef("hlslVertexSpirv", vertexEntry) + ",\n";
  c += "    " + spirvRef("hlslFragmentSpirv", fragmentEntry) + ",\n";
  c += "    blocks, " + std::to_string(blockNames.size()) + ",\n";
  c += "    textureList, " + std::to_string(textureNames.size()) + ",\n";
  c += "    vertexInputs, " + std::to_string(inputCount) + ",\n";
  c += "    layoutJson};\n";
  return {h, c};
}

}  // namespace fenyx::embed
