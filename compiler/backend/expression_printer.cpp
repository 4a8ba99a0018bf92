#include "expression_printer.h"

#include <cfloat>
#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>
#include <vector>

#include "integer_helpers.h"
#include "ir/op_table.h"
#include "varyings.h"

namespace fenyx {

namespace {

// FLT_MAX plus half an ulp (2^103): doubles from here on round to a float infinity.
constexpr double kFloatOverflow = 0x1.ffffffp127;

class ExpressionPrinter {
 public:
  ExpressionPrinter(const ir::Module& m, const Layout& layout, const Dialect& dialect, Writer& w,
                    bool function)
      : m_(m), layout_(layout), dialect_(dialect), w_(w), names_(m.insts.size()), function_(function) {}

  std::string print() {
    printBlock(0, nullptr);
    return expr(m_.output);
  }

 private:
  void printBlock(uint32_t block, const char* lightIndex) {
    if (read_.empty()) findReadValues();
    for (ir::ValueId v : m_.blocks[block].insts) {
      const ir::Inst& inst = m_.insts[v];
      if (!read_[v]) continue;  // nothing printed reads it (see findReadValues)
      if (ir::isLeaf(inst.op)) {
        names_[v] = leaf(inst, lightIndex);
        continue;
      }
      if (inst.op == ir::Op::Splat) {  // an implicit broadcast: no statement of its own
        names_[v] = dialect_.splat(inst.type, expr(inst.args[0]));
        continue;
      }
      comment(inst.origin);
      names_[v] = "t" + std::to_string(counter_++) + "_" + hint(inst);
      if (inst.op == ir::Op::LightSum) {
        printLightLoop(v, inst);
        continue;
      }
      if (const ir::ValueId whole = xyzSourceOf(inst); whole != ir::kNone) {
        // combine(v.xyz, a) of a float4 v as a copy of v with w replaced: that compiles to one
        // OpCompositeInsert, where the constructor becomes three extracts and a construct.
        w_.line(dialect_.typeName(inst.type) + " " + names_[v] + " = " + expr(whole) + ";", int(inst.origin));
        w_.line(names_[v] + ".w = " + expr(inst.args[1]) + ";", int(inst.origin));
        continue;
      }
      w_.line(dialect_.typeName(inst.type) + " " + names_[v] + " = " + statement(inst) + ";",
              int(inst.origin));
    }
  }

  // The values some printed statement reads. The IR's dead-code pass has already removed what the
  // output does not need, but the printer writes some ops in another shape than the IR's (the copy
  // with w replaced below reads v, not its swizzle v.xyz), so what it prints is checked again here:
  // no statement is printed that nothing reads. Arguments precede their users in the arena.
  void findReadValues() {
    read_.assign(m_.insts.size(), 0);
    read_[m_.output] = 1;
    for (ir::ValueId v = ir::ValueId(m_.insts.size()); v-- > 0;) {
      if (!read_[v]) continue;
      const ir::Inst& inst = m_.insts[v];
      const ir::ValueId whole = xyzSourceOf(inst);
      for (int a = 0; a < inst.argc; ++a) read_[a == 0 && whole != ir::kNone ? whole : inst.args[a]] = 1;
    }
  }

  // For combine(v.xyz, a) with v a float4 and a a float: v. Otherwise kNone.
  ir::ValueId xyzSourceOf(const ir::Inst& inst) const {
    if (inst.op != ir::Op::Combine || inst.argc != 2 || inst.type != Type::Float4) return ir::kNone;
    const ir::Inst& rgb = m_.insts[inst.args[0]];
    if (rgb.op != ir::Op::Swizzle || rgb.field != 3 || rgb.index != ir::packSwizzle("xyz")) return ir::kNone;
    if (m_.insts[rgb.args[0]].type != Type::Float4 || m_.insts[inst.args[1]].type != Type::Float)
      return ir::kNone;
    return rgb.args[0];
  }

  void printLightLoop(ir::ValueId v, const ir::Inst& inst) {
    const std::string max = std::to_string(layout_.lights.maxLights) + "u";
    w_.line(dialect_.typeName(inst.type) + " " + names_[v] + " = " + zero(inst.type) + ";", int(inst.origin));
    w_.line("for (uint li = 0u; li < min(lightCount, " + max + "); ++li) {", int(inst.origin));
    w_.indent();
    printBlock(inst.index, "li");
    w_.line(names_[v] + " += " + expr(inst.args[0]) + ";", int(inst.origin));
    w_.dedent();
    w_.line("}", int(inst.origin));
  }

  void comment(uint32_t origin) {
    if (origin == lastOrigin_) return;
    lastOrigin_ = origin;
    const ir::Origin& o = m_.origins[origin];
    if (o.node < 0) return;
    std::string text = "// graph node #" + std::to_string(o.node) + " (" + o.op;
    if (!o.detail.empty()) text += ": " + o.detail;
    w_.line(text + ")", int(origin));
  }

  std::string hint(const ir::Inst& inst) const {
    const ir::Origin& o = m_.origins[inst.origin];
    if (!o.nameHint.empty()) return o.nameHint;
    if (!o.detail.empty()) {
      const size_t dot = o.detail.rfind('.');
      return dot == std::string::npos ? o.detail : o.detail.substr(dot + 1);
    }
    return o.node >= 0 ? o.op : std::string(ir::opName(inst.op));
  }

  std::string input(int varying) const {
    if (function_) return kVaryings[varying].name;  // the function's parameters
    return dialect_.varyingIn(varying);
  }

  std::string leaf(const ir::Inst& inst, const char* lightIndex) const {
    const ir::OpInfo& info = ir::opInfo(inst.op);
    if (info.reads == ir::Reads::Varying) {
      // A double-sided material's back faces are lit from behind: the normal and the whole tangent
      // frame turn around (the tangent's w too, so that the bitangent w * cross(n, t) does).
      const bool turns = inst.op == ir::Op::InterpolatedNormal || inst.op == ir::Op::FaceNormal ||
                         inst.op == ir::Op::InterpolatedTangent;
      if (turns && !function_ && layout_.state().doubleSided) {
        const std::string v = input(int(info.varying));
        return "(" + dialect_.frontFacingBool() + " ? " + v + " : -" + v + ")";
      }
      return input(int(info.varying));
    }
    switch (inst.op) {
      case ir::Op::Constant:
        return literal(inst);
      case ir::Op::Parameter:
      case ir::Op::Texture:
        return parameterSymbol(m_.parameters[inst.index].name);
      case ir::Op::PixelCoord:
        return "(" + dialect_.vector(2) + "(pixel) + 0.5)";
      case ir::Op::ImageSize:
        return dialect_.vector(2) + "(size)";
      case ir::Op::EyePosition:
        return "eyePosition";
      case ir::Op::AmbientLight:
        return "ambientLight";
      case ir::Op::FragCoord:
        return dialect_.fragCoord();
      case ir::Op::FrontFacing:
        return dialect_.frontFacing();
      case ir::Op::ViewportSize:
        return "viewportSize";
      case ir::Op::CameraForward:
        return "cameraForward";
      case ir::Op::Time:
        return "time";
      case ir::Op::FrameWorld:  // the frame block's members (decide_layout.cpp declares those read)
        return "world";
      case ir::Op::FrameWorldInverse:
        return "worldInverse";
      case ir::Op::FrameNormalMatrix:
        return "normalMatrix";
      case ir::Op::FrameView:
        return "view";
      case ir::Op::FrameViewInverse:
        return "viewInverse";
      case ir::Op::LightField: {
        const LightFieldSlot s = lightFieldSlot(inst.index);
        return std::string(s.member) + "[" + (lightIndex ? lightIndex : "0") + "]" + s.swizzle;
      }
      case ir::Op::LightUniform: {
        const LightFieldSlot s = lightFieldSlot(inst.field);
        return std::string(s.member) + "[" + std::to_string(inst.index) + "]" + s.swizzle;
      }
      default:
        return "?";
    }
  }

  // A float constant. Constant folding computes in double, so a folded value can overflow float
  // (3e38 * 2): neither language has an infinity literal, so those are printed as bit casts.
  std::string number(double v) const {
    if (std::isnan(v) || std::abs(v) >= kFloatOverflow) {
      const char* bits = std::isnan(v) ? "0x7fc00000u" : v > 0 ? "0x7f800000u" : "0xff800000u";
      return dialect_.floatFromBits(bits);
    }
    return floatLiteral(v);
  }

  // One component of a constant of element s.
  std::string scalarLiteral(Scalar s, double v) const {
    switch (s) {
      case Scalar::Bool:
        return v != 0.0 ? "true" : "false";
      case Scalar::Int:  // 2147483648 is no int literal: the minimum is written as a difference
        return v == -2147483648.0 ? "(-2147483647 - 1)" : std::to_string(int64_t(v));
      case Scalar::Uint:
        return std::to_string(uint64_t(v)) + "u";
      default:
        return number(v);
    }
  }

  std::string literal(const ir::Inst& c) const {
    const int n = std::max(1, widthOf(c.type));
    const Scalar s = scalarOf(c.type);
    if (n == 1) return scalarLiteral(s, c.value[0]);
    bool same = true;
    for (int i = 1; i < n; ++i)
      same &= c.value[i] == c.value[0] && std::signbit(c.value[i]) == std::signbit(c.value[0]);
    std::vector<std::string> components;
    for (int i = 0; i < n; ++i) components.push_back(scalarLiteral(s, c.value[i]));
    return dialect_.vectorConstant(c.type, components, same);
  }

  std::string zero(Type t) const {
    ir::Inst c;
    c.type = t;
    return literal(c);
  }

  std::string expr(ir::ValueId v) const { return names_[v]; }

  // `arg.components`, except that a swizzle of a light field reads the field's float4 array
  // element directly: the field's own slot swizzle and this one compose into one
  // (`lightAttenuation[li].x`, not `lightAttenuation[li].xyz.x`).
  std::string swizzleOf(ir::ValueId arg, const std::string& components) const {
    const std::string e = expr(arg);
    const ir::Inst& a = m_.insts[arg];
    if (a.op != ir::Op::LightField && a.op != ir::Op::LightUniform) return e + "." + components;
    const std::string slot =
        lightFieldSlot(a.op == ir::Op::LightField ? a.index : a.field).swizzle;  // ".xyz"
    if (slot.empty() || e.size() <= slot.size() || e.compare(e.size() - slot.size(), slot.size(), slot) != 0)
      return e + "." + components;
    std::string composed;
    for (char c : components) composed += slot[1 + std::string_view("xyzw").find(c)];
    return e.substr(0, e.size() - slot.size()) + "." + composed;
  }

  std::string call(const char* fn, const ir::Inst& inst) const {
    std::string s = std::string(fn) + "(";
    for (int a = 0; a < inst.argc; ++a) s += (a ? ", " : "") + expr(inst.args[a]);
    return s + ")";
  }

  // Both languages apply + - * / between a scalar and a vector componentwise, so a broadcast
  // operand is printed as the scalar itself (tighter SPIR-V: OpVectorTimesScalar, no construct).
  std::string operand(ir::ValueId v) const {
    const ir::Inst& a = m_.insts[v];
    return a.op == ir::Op::Splat ? expr(a.args[0]) : expr(v);
  }

  std::string binary(const char* op, const ir::Inst& inst) const {
    // + - * / only (not the comparisons), and never both sides: the result must stay a vector.
    const bool arithmetic = op[1] == '\0';
    const bool firstSplat = m_.insts[inst.args[0]].op == ir::Op::Splat;
    const std::string a = arithmetic ? operand(inst.args[0]) : expr(inst.args[0]);
    const std::string b = arithmetic && !firstSplat ? operand(inst.args[1]) : expr(inst.args[1]);
    return a + " " + op + " " + b;
  }

  // The components of v, for helpers that take scalars: a broadcast is its scalar n times.
  std::vector<std::string> components(ir::ValueId v) const {
    const ir::Inst& a = m_.insts[v];
    const int n = std::max(1, widthOf(a.type));
    if (n == 1) return {expr(v)};
    std::vector<std::string> out;
    for (int i = 0; i < n; ++i)
      out.push_back(a.op == ir::Op::Splat      ? expr(a.args[0])
                    : a.op == ir::Op::Constant ? scalarLiteral(scalarOf(a.type), a.value[i])
                                               : componentOf(expr(v), i));
    return out;
  }

  int operandWidth(const ir::Inst& inst) const { return std::max(1, widthOf(m_.insts[inst.args[0]].type)); }

  // The integer and boolean ops, which are written the same way whatever the op table says.
  std::string integerOrBoolean(const ir::Inst& inst) const {
    using ir::Op;
    const std::string a = expr(inst.args[0]);
    const std::string b = inst.argc > 1 ? expr(inst.args[1]) : std::string();
    switch (inst.op) {
      case Op::Less:
        return dialect_.compare("<", a, b, operandWidth(inst));
      case Op::LessEqual:
        return dialect_.compare("<=", a, b, operandWidth(inst));
      case Op::Greater:
        return dialect_.compare(">", a, b, operandWidth(inst));
      case Op::GreaterEqual:
        return dialect_.compare(">=", a, b, operandWidth(inst));
      case Op::Equal:
        return dialect_.compare("==", a, b, operandWidth(inst));
      case Op::NotEqual:
        return dialect_.compare("!=", a, b, operandWidth(inst));
      case Op::And:
        return dialect_.logical("&&", a, b, operandWidth(inst));
      case Op::Or:
        return dialect_.logical("||", a, b, operandWidth(inst));
      case Op::Not:
        return dialect_.logicalNot(a, operandWidth(inst));
      case Op::All:
      case Op::Any:  // of one bool: the bool itself (GLSL has no all(bool))
        return operandWidth(inst) == 1 ? a : std::string(inst.op == Op::All ? "all(" : "any(") + a + ")";
      case Op::Mod:
        if (!isInteger(inst.type)) return a + " - " + b + " * floor(" + a + " / " + b + ")";
        return integerHelperCall(dialect_, "fenyx_mod", inst.type, components(inst.args[0]),
                                 components(inst.args[1]));
      case Op::Divide:
        return integerHelperCall(dialect_, "fenyx_div", inst.type, components(inst.args[0]),
                                 components(inst.args[1]));
      case Op::BitNot:
        return "~" + a;
      case Op::ShiftLeft:
      case Op::ShiftRight: {  // the amount modulo 32: GLSL and HLSL leave larger shifts undefined
        const char* mask = scalarOf(inst.type) == Scalar::Uint ? "31u" : "31";
        return a + (inst.op == Op::ShiftLeft ? " << (" : " >> (") + b + " & " + mask + ")";
      }
      case Op::ToFloat:
      case Op::ToInt:
      case Op::ToUint:
        return dialect_.typeName(inst.type) + "(" + a + ")";
      case Op::AsFloat:
      case Op::AsInt:
      case Op::AsUint:
        return dialect_.bitcast(scalarOf(m_.insts[inst.args[0]].type), inst.type, a);
      default:
        return {};
    }
  }

  std::string statement(const ir::Inst& inst) const {
    using ir::Op;
    const ir::OpInfo& info = ir::opInfo(inst.op);
    if (inst.op != Op::Divide || isInteger(inst.type))
      if (std::string s = integerOrBoolean(inst); !s.empty()) return s;
    const ir::Spelling& spelling = dialect_.spelling(info);
    if (spelling.form == ir::Form::Call) return call(spelling.text, inst);
    if (spelling.form == ir::Form::Infix) return binary(spelling.text, inst);
    switch (inst.op) {
      case Op::Splat:
        return dialect_.splat(inst.type, expr(inst.args[0]));
      case Op::Negate: {
        const std::string a = expr(inst.args[0]);
        return a[0] == '-' ? "-(" + a + ")" : "-" + a;
      }
      case Op::Saturate:
        return dialect_.saturate(expr(inst.args[0]));
      case Op::Normalize:
        return dialect_.normalize(expr(inst.args[0]), componentCount(inst.type));
      case Op::Reflect:
        return dialect_.reflect(expr(inst.args[0]), expr(inst.args[1]), componentCount(inst.type));
      case Op::Select:
        if (m_.insts[inst.args[0]].type != Type::Bool)  // a bool vector picks per component
          return dialect_.selectEach(expr(inst.args[0]), expr(inst.args[1]), expr(inst.args[2]), inst.type);
        return expr(inst.args[0]) + " ? " + expr(inst.args[1]) + " : " + expr(inst.args[2]);
      case Op::Swizzle: {
        const ir::Inst& a = m_.insts[inst.args[0]];
        if (widthOf(a.type) == 1)  // a scalar has only x: no swizzle syntax needed
          return inst.field == 1 ? expr(inst.args[0]) : dialect_.splat(inst.type, expr(inst.args[0]));
        std::string components;
        for (uint32_t i = 0; i < inst.field; ++i)
          components += "xyzw"[ir::swizzleComponent(inst.index, int(i))];
        return swizzleOf(inst.args[0], components);
      }
      case Op::Combine:
        return call(dialect_.typeName(inst.type).c_str(), inst);
      case Op::MatrixFromColumns: {
        std::vector<std::string> columns;
        for (int a = 0; a < inst.argc; ++a) columns.push_back(expr(inst.args[a]));
        return dialect_.matrixFromColumns(inst.type, columns);
      }
      case Op::Mul:
        return dialect_.transform(expr(inst.args[0]), expr(inst.args[1]), false);
      case Op::MatrixColumn:
        return dialect_.matrixColumn(expr(inst.args[0]), int(inst.index));
      case Op::Fbm: {  // a helper per noise (noise_helpers.cpp); the octave count is a constant
        static constexpr const char* kFbm[] = {"fenyx_fbm_value", "fenyx_fbm_perlin", "fenyx_fbm_cellular"};
        const std::string c = call(kFbm[inst.field], inst);
        return c.substr(0, c.size() - 1) + ", " + std::to_string(inst.index) + ")";
      }
      case Op::ImageSample: {
        // The nearest pixel to pixel + offset, clamped to the image: floor(offset + 0.5) rounds
        // halves up, the same on every backend.
        const ir::Inst& offset = m_.insts[inst.args[0]];
        std::string shift = dialect_.intVector2() + "(floor(" + expr(inst.args[0]) + " + 0.5))";
        if (offset.op == ir::Op::Constant && std::isfinite(offset.value[0]) &&
            std::isfinite(offset.value[1]) && std::abs(offset.value[0]) < 1e6 &&
            std::abs(offset.value[1]) < 1e6)  // rounded here
          shift = dialect_.intVector2() + "(" + std::to_string(long(std::floor(offset.value[0] + 0.5))) +
                  ", " + std::to_string(long(std::floor(offset.value[1] + 0.5))) + ")";
        const std::string at = "clamp(pixel + " + shift + ", " + dialect_.intVector2Zero() + ", size - 1)";
        return dialect_.imageLoad("sourceImage", at);
      }
      case Op::Sample: {
        const ir::Inst& t = m_.insts[inst.args[0]];
        const std::string symbol = parameterSymbol(m_.parameters[t.index].name);
        std::string sampler;
        for (const TextureBinding& binding : layout_.textures)
          if (binding.parameter == t.index) sampler = binding.samplerSymbol;
        if (function_) return dialect_.sampleLevelZero(symbol, sampler, expr(inst.args[1]));
        return dialect_.sample(symbol, sampler, expr(inst.args[1]));
      }
      default:
        return "?";
    }
  }

  const ir::Module& m_;
  const Layout& layout_;
  const Dialect& dialect_;
  Writer& w_;
  std::vector<std::string> names_;
  std::vector<char> read_;  // by value: whether a printed statement reads it
  int counter_ = 0;
  uint32_t lastOrigin_ = ~0u;
  bool function_ = false;
};

}  // namespace

std::string printStatements(const ir::Module& m, const Layout& layout, const Dialect& dialect, Writer& w,
                            bool function) {
  return ExpressionPrinter(m, layout, dialect, w, function).print();
}

std::string floatLiteral(double value) {
  // Rounded to float as IEEE does (to nearest), without the undefined conversion of a double past
  // float's range: from FLT_MAX plus half an ulp on, the nearest float is an infinity.
  float f = 0;
  if (std::isnan(value))
    f = std::numeric_limits<float>::quiet_NaN();
  else if (std::abs(value) >= kFloatOverflow)
    f = value > 0 ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity();
  else if (std::abs(value) > double(FLT_MAX))
    f = value > 0 ? FLT_MAX : -FLT_MAX;
  else
    f = float(value);
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, f);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

}  // namespace fenyx
