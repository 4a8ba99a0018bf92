#include "ir/ir_text.h"

#include <algorithm>
#include <charconv>
#include <sstream>
#include <vector>

#include "ir/noise.h"
#include "ir/op_table.h"

namespace fenyx::ir {

namespace {

struct Line {
  int depth = 0;
  std::string text;
  int number = 0;  // 1-based, for errors
};

std::optional<uint32_t> parseUnsigned(std::string_view s) {
  uint32_t v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<ValueId> parseValueRef(std::string_view token) {
  if (!token.empty() && token.back() == ',') token.remove_suffix(1);
  if (token.size() < 2 || token[0] != '%') return std::nullopt;
  return parseUnsigned(token.substr(1));
}

const OpInfo* opNamed(std::string_view name) {
  for (const OpInfo& info : opTable())
    if (info.name == name) return &info;
  return nullptr;
}

class Parser {
 public:
  std::optional<Module> run(const std::string& text, std::string& error) {
    std::istringstream in(text);
    std::string raw;
    std::vector<Line> lines;
    for (int n = 1; std::getline(in, raw); ++n) {
      const size_t start = raw.find_first_not_of(' ');
      if (start == std::string::npos) continue;
      lines.push_back({int(start / 2), raw.substr(start), n});
    }
    m_.blocks.push_back({});
    m_.origins.push_back({});
    std::vector<uint32_t> blockAtDepth{0};
    std::vector<bool> defined;
    for (const Line& line : lines) {
      if (line.text.rfind("output ", 0) == 0) {
        const auto v = parseValueRef(line.text.substr(7));
        if (!v) return fail(line, "expected 'output %N'", error);
        m_.output = *v;
        continue;
      }
      if (line.depth >= int(blockAtDepth.size()))
        return fail(line, "indented deeper than a light_sum's block", error);
      blockAtDepth.resize(size_t(line.depth) + 1);
      Inst inst;
      ValueId id = kNone;
      if (!parseInst(line.text, inst, id, error)) return fail(line, error, error);
      if (id >= defined.size()) {
        defined.resize(id + 1, false);
        m_.insts.resize(id + 1);
      }
      if (defined[id]) return fail(line, "%" + std::to_string(id) + " is defined twice", error);
      defined[id] = true;
      inst.block = blockAtDepth.back();
      if (inst.op == Op::LightSum) {
        inst.index = uint32_t(m_.blocks.size());
        m_.blocks.push_back({{}, id});
        blockAtDepth.push_back(inst.index);
      }
      m_.insts[id] = inst;
      m_.blocks[inst.block].insts.push_back(id);
    }
    for (size_t v = 0; v < defined.size(); ++v)
      if (!defined[v]) {
        error = "%" + std::to_string(v) + " is never defined (values are numbered 0..N-1)";
        return std::nullopt;
      }
    for (const Inst& inst : m_.insts)
      for (int a = 0; a < inst.argc; ++a)
        if (inst.args[a] >= m_.insts.size()) {
          error = "an argument names %" + std::to_string(inst.args[a]) + ", which is not defined";
          return std::nullopt;
        }
    if (m_.output == kNone || m_.output >= m_.insts.size()) {
      error = "the module has no 'output %N' line naming a defined value";
      return std::nullopt;
    }
    return std::move(m_);
  }

 private:
  static std::nullopt_t fail(const Line& line, const std::string& what, std::string& error) {
    error = "line " + std::to_string(line.number) + ": " + what;
    return std::nullopt;
  }

  // "%ID: TYPE = OP [%A, %B...] [EXTRA]"
  bool parseInst(const std::string& text, Inst& inst, ValueId& id, std::string& error) {
    std::istringstream words(text);
    std::string idWord, typeWord, equals, opWord;
    words >> idWord >> typeWord >> equals >> opWord;
    if (idWord.size() < 3 || idWord.back() != ':' || equals != "=") {
      error = "expected '%N: TYPE = OP ...'";
      return false;
    }
    const auto parsedId = parseValueRef(std::string_view(idWord).substr(0, idWord.size() - 1));
    // Bool is internal to the IR: graphs cannot name it, so parseTypeName does not know it.
    const std::optional<Type> type = typeWord == "bool" ? Type::Bool : parseTypeName(typeWord);
    const OpInfo* info = opNamed(opWord);
    if (!parsedId || !type || !info) {
      error = !parsedId ? "bad value number '" + idWord + "'"
              : !type   ? "unknown type '" + typeWord + "'"
                        : "unknown op '" + opWord + "'";
      return false;
    }
    id = *parsedId;
    inst.op = info->op;
    inst.type = *type;
    std::string rest;
    std::getline(words, rest);
    std::istringstream tokens(rest);
    std::string token;
    std::vector<std::string> extra;
    while (tokens >> token) {
      if (const auto arg = parseValueRef(token); arg && extra.empty()) {
        if (inst.argc == inst.args.size()) {
          error = "more than 4 arguments";
          return false;
        }
        inst.args[inst.argc++] = *arg;
      } else {
        extra.push_back(token);
      }
    }
    return parseExtra(inst, extra, error);
  }

  bool parseExtra(Inst& inst, const std::vector<std::string>& extra, std::string& error) {
    std::string joined;
    for (const std::string& e : extra) joined += (joined.empty() ? "" : " ") + e;
    switch (inst.op) {
      case Op::Constant: {
        if (joined.size() < 2 || joined.front() != '[' || joined.back() != ']') {
          error = "a constant needs its components in brackets: [1, 2, 3]";
          return false;
        }
        std::istringstream values(joined.substr(1, joined.size() - 2));
        std::string v;
        for (int i = 0; std::getline(values, v, ','); ++i) {
          if (i == 4) {
            error = "a constant has at most 4 components";
            return false;
          }
          try {
            inst.value[size_t(i)] = std::stod(v);
          } catch (...) {
            error = "bad number '" + v + "'";
            return false;
          }
        }
        return true;
      }
      case Op::Parameter:
      case Op::Texture:
        if (extra.size() != 1) break;
        inst.index = parameterIndex(extra[0], inst.type);
        return true;
      case Op::LightField:
        if (extra.size() != 1 || !findLightField(extra[0])) break;
        inst.index = uint32_t(*findLightField(extra[0]));
        return true;
      case Op::LightUniform: {  // lightK.FIELD
        const size_t dot = joined.find('.');
        if (joined.rfind("light", 0) != 0 || dot == std::string::npos) break;
        const auto light = parseUnsigned(std::string_view(joined).substr(5, dot - 5));
        const auto field = findLightField(joined.substr(dot + 1));
        if (!light || !field) break;
        inst.index = *light;
        inst.field = uint32_t(*field);
        return true;
      }
      case Op::Swizzle:
        if (extra.size() != 1 || extra[0].empty() || extra[0].size() > 4 ||
            extra[0].find_first_not_of("xyzw") != std::string::npos)
          break;
        inst.index = packSwizzle(extra[0]);
        inst.field = uint32_t(extra[0].size());
        return true;
      case Op::Fbm: {  // octaves N KIND
        if (extra.size() != 3 || extra[0] != "octaves") break;
        const uint32_t octaves = parseUnsigned(extra[1]).value_or(0);
        const std::optional<NoiseKind> kind = findNoiseKind(extra[2]);
        if (octaves < 1 || octaves > uint32_t(kMaxFbmOctaves) || !kind) break;
        inst.index = octaves;
        inst.field = uint32_t(*kind);
        return true;
      }
      case Op::MatrixColumn: {  // column N
        if (extra.size() != 2 || extra[0] != "column") break;
        const std::optional<uint32_t> column = parseUnsigned(extra[1]);
        if (!column || *column > 3) break;
        inst.index = *column;
        return true;
      }
      default:
        if (extra.empty()) return true;
        break;
    }
    error = "unexpected operands '" + joined + "' for " + std::string(opName(inst.op));
    return false;
  }

  uint32_t parameterIndex(const std::string& name, Type type) {
    for (size_t i = 0; i < m_.parameters.size(); ++i)
      if (m_.parameters[i].name == name) return uint32_t(i);
    Parameter p;
    p.name = name;
    p.type = type;
    p.defaultValue.width = std::max(1, valueComponents(type));
    m_.parameters.push_back(p);
    return uint32_t(m_.parameters.size() - 1);
  }

  Module m_;
};

}  // namespace

std::optional<Module> parseIr(const std::string& text, std::string& error) {
  return Parser().run(text, error);
}

}  // namespace fenyx::ir
