#include "integer_helpers.h"

#include <cctype>

namespace fenyx {

namespace {

constexpr const char* kDivideInt =
    R"(// int a / b, truncated towards zero; a / 0 = a and -2147483648 / -1 = -2147483648 (as WGSL).
int fenyx_div(int a, int b) {
  return (b == 0 || (b == -1 && a == (-2147483647 - 1))) ? a : a / b;
}
)";
constexpr const char* kDivideUint = R"(// uint a / b; a / 0 = a.
uint fenyx_div(uint a, uint b) {
  return b == 0u ? a : a / b;
}
)";
constexpr const char* kModInt =
    R"(// int x - y * floor(x / y): the floored remainder, with the sign of y; mod(x, 0) = x.
int fenyx_mod(int a, int b) {
  int r = a - fenyx_div(a, b) * b;
  return (r != 0 && ((r < 0) != (b < 0))) ? r + b : r;
}
)";
constexpr const char* kModUint = R"(// uint a mod b; mod(a, 0) = a.
uint fenyx_mod(uint a, uint b) {
  return b == 0u ? a : a % b;
}
)";

}  // namespace

std::string componentOf(const std::string& e, int i) {
  bool name = true;
  for (char c : e) name &= std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  return (name ? e : "(" + e + ")") + "." + "xyzw"[i];
}

void declareIntegerHelpers(Writer& w, const ir::Module& m) {
  bool divInt = false, divUint = false, modInt = false, modUint = false;
  for (const ir::Inst& inst : m.insts) {
    if (inst.op != ir::Op::Divide && inst.op != ir::Op::Mod) continue;
    const Scalar s = scalarOf(inst.type);
    if (s != Scalar::Int && s != Scalar::Uint) continue;
    const bool mod = inst.op == ir::Op::Mod;
    (s == Scalar::Int ? (mod ? modInt : divInt) : (mod ? modUint : divUint)) = true;
  }
  divInt |= modInt;  // the int mod divides
  for (const auto& [used, text] : {std::pair{divInt, kDivideInt}, std::pair{divUint, kDivideUint},
                                   std::pair{modInt, kModInt}, std::pair{modUint, kModUint}}) {
    if (!used) continue;
    const std::string source = text;
    for (size_t start = 0, end; start < source.size(); start = end + 1) {
      end = source.find('\n', start);
      w.line(source.substr(start, end - start));
    }
    w.line();
  }
}

std::string integerHelperCall(const Dialect& dialect, const char* helper, Type type,
                              const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::string> calls;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
    calls.push_back(std::string(helper) + "(" + a[i] + ", " + b[i] + ")");
  if (calls.size() == 1) return calls[0];
  std::string s = dialect.typeName(type) + "(";
  for (size_t i = 0; i < calls.size(); ++i) s += (i ? ", " : "") + calls[i];
  return s + ")";
}

}  // namespace fenyx
