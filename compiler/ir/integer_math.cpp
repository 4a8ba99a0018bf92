#include "ir/integer_math.h"

#include <cfloat>
#include <cmath>
#include <cstring>

namespace fenyx::ir {

namespace {

// The bits of an int or uint value (two's complement for a negative int).
uint32_t bits(double x) {
  return x < 0 ? uint32_t(int64_t(x)) : uint32_t(uint64_t(x));
}

double fromBits(uint32_t u, Scalar scalar) {
  return scalar == Scalar::Int ? double(int32_t(u)) : double(u);
}

int32_t signedDivide(int32_t a, int32_t b) {
  if (b == 0 || (b == -1 && a == INT32_MIN)) return a;  // as WGSL defines them
  return a / b;
}

uint32_t unsignedDivide(uint32_t a, uint32_t b) {
  return b == 0 ? a : a / b;
}

// The floored remainder: the sign of b; mod(a, 0) = a, mod(a, -1) = 0.
int32_t signedMod(int32_t a, int32_t b) {
  const int32_t r = int32_t(uint32_t(a) - uint32_t(signedDivide(a, b)) * uint32_t(b));
  return r != 0 && (r < 0) != (b < 0) ? int32_t(uint32_t(r) + uint32_t(b)) : r;
}

uint32_t unsignedMod(uint32_t a, uint32_t b) {
  return b == 0 ? a : a % b;
}

}  // namespace

bool integerOp(Op op, Scalar scalar, double a, double b, double& out) {
  const uint32_t x = bits(a), y = bits(b);
  const bool isSigned = scalar == Scalar::Int;
  uint32_t r = 0;
  switch (op) {
    case Op::Add:
      r = x + y;
      break;
    case Op::Subtract:
      r = x - y;
      break;
    case Op::Multiply:
      r = x * y;
      break;
    case Op::Negate:
      r = 0u - x;
      break;
    case Op::Abs:
      r = isSigned && int32_t(x) < 0 ? 0u - x : x;
      break;
    case Op::Divide:
      r = isSigned ? uint32_t(signedDivide(int32_t(x), int32_t(y))) : unsignedDivide(x, y);
      break;
    case Op::Mod:
      r = isSigned ? uint32_t(signedMod(int32_t(x), int32_t(y))) : unsignedMod(x, y);
      break;
    case Op::BitAnd:
      r = x & y;
      break;
    case Op::BitOr:
      r = x | y;
      break;
    case Op::BitXor:
      r = x ^ y;
      break;
    case Op::BitNot:
      r = ~x;
      break;
    case Op::ShiftLeft:
      r = x << (y & 31u);
      break;
    case Op::ShiftRight:
      r = isSigned ? uint32_t(int32_t(x) >> (y & 31u)) : x >> (y & 31u);
      break;
    default:
      return false;
  }
  out = fromBits(r, scalar);
  return true;
}

double convertScalar(double x, Scalar from, Scalar to) {
  if (from == Scalar::Bool || from == to) return x;  // a bool is already 1 or 0
  if (to == Scalar::Float) return double(float(x));  // rounded to the nearest float, as the GPU does
  if (from == Scalar::Float) {
    // Undefined outside the target's range on the GPU; here the truncation wraps like the bits do.
    const double t = std::trunc(x);
    if (!std::isfinite(t) || std::abs(t) >= 0x1p62) return 0;
    return fromBits(uint32_t(uint64_t(int64_t(t))), to);
  }
  return fromBits(bits(x), to);  // between int and uint: the bits are kept
}

double reinterpretBits(double x, Scalar from, Scalar to) {
  uint32_t u = 0;
  if (from == Scalar::Float) {
    // Converting a double beyond float's range is undefined behaviour: it rounds to infinity.
    const float f =
        std::abs(x) > double(FLT_MAX) && std::isfinite(x) ? (x > 0 ? HUGE_VALF : -HUGE_VALF) : float(x);
    std::memcpy(&u, &f, 4);
  } else {
    u = bits(x);
  }
  if (to != Scalar::Float) return fromBits(u, to);
  float f = 0;
  std::memcpy(&f, &u, 4);
  return double(f);
}

}  // namespace fenyx::ir
