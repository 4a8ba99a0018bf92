#include "ir/op_table.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>

#include "ir/integer_math.h"
#include "ir/matrix_ops.h"
#include "ir/noise.h"

namespace fenyx::ir {

namespace {

double saturate(double x) {
  return std::min(1.0, std::max(0.0, x));
}

// GLSL/HLSL smoothstep: the cubic Hermite between the edges.
double smoothstep(double low, double high, double x) {
  const double t = saturate((x - low) / (high - low));
  return t * t * (3.0 - 2.0 * t);
}

int width(Type t) {
  return std::max(1, widthOf(t));
}

// The width of the first operand, for ops whose result is narrower (dot, length, comparisons).
int operandWidth(const Inst& inst, const Module& m) {
  return inst.argc ? width(m.insts[inst.args[0]].type) : 1;
}

double dot(const Value& a, const Value& b, int n) {
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += a.v[i] * b.v[i];
  return s;
}

void splat(const Inst& inst, const Value* a, const Module&, Value& out) {
  for (int i = 0; i < width(inst.type); ++i) out.v[i] = a[0].v[0];
}

void normalize(const Inst& inst, const Value* a, const Module&, Value& out) {
  const int n = width(inst.type);
  const double len = std::sqrt(dot(a[0], a[0], n));
  for (int i = 0; i < n; ++i) out.v[i] = a[0].v[i] / len;
}

void length(const Inst& inst, const Value* a, const Module& m, Value& out) {
  out.v[0] = std::sqrt(dot(a[0], a[0], operandWidth(inst, m)));
}

void dotProduct(const Inst& inst, const Value* a, const Module& m, Value& out) {
  out.v[0] = dot(a[0], a[1], operandWidth(inst, m));
}

void cross(const Inst&, const Value* a, const Module&, Value& out) {
  out.v[0] = a[0].v[1] * a[1].v[2] - a[0].v[2] * a[1].v[1];
  out.v[1] = a[0].v[2] * a[1].v[0] - a[0].v[0] * a[1].v[2];
  out.v[2] = a[0].v[0] * a[1].v[1] - a[0].v[1] * a[1].v[0];
}

void reflect(const Inst& inst, const Value* a, const Module&, Value& out) {  // i - 2 dot(n, i) n
  const int n = width(inst.type);
  const double d = dot(a[1], a[0], n);
  for (int i = 0; i < n; ++i) out.v[i] = a[0].v[i] - 2.0 * d * a[1].v[i];
}

// A comparison per component of the operands: a bool (1 or 0) as wide as they are. Ints and
// uints compare exactly as doubles.
template <bool (*holds)(double, double)>
void compare(const Inst& inst, const Value* a, const Module& m, Value& out) {
  for (int i = 0; i < operandWidth(inst, m); ++i) out.v[i] = holds(a[0].v[i], a[1].v[i]) ? 1.0 : 0.0;
}
bool isLess(double a, double b) {
  return a < b;
}
bool isLessEqual(double a, double b) {
  return a <= b;
}
bool isGreater(double a, double b) {
  return a > b;
}
bool isGreaterEqual(double a, double b) {
  return a >= b;
}
bool isEqual(double a, double b) {
  return a == b;
}
bool isNotEqual(double a, double b) {
  return a != b;
}

void all(const Inst& inst, const Value* a, const Module& m, Value& out) {
  out.v[0] = 1.0;
  for (int i = 0; i < operandWidth(inst, m); ++i) out.v[0] = a[0].v[i] != 0.0 ? out.v[0] : 0.0;
}

void any(const Inst& inst, const Value* a, const Module& m, Value& out) {
  for (int i = 0; i < operandWidth(inst, m); ++i) out.v[0] = a[0].v[i] != 0.0 ? 1.0 : out.v[0];
}

// The ops that only int and uint have (bit operations, shifts): ir_eval computes them on the bits
// before it looks here, so this only runs for an operand of another type, which type_check refuses.
void integerOnly(const Inst& inst, const Value* a, const Module& m, Value& out) {
  const Scalar s = scalarOf(m.insts[inst.args[0]].type);
  for (int i = 0; i < width(inst.type); ++i)
    integerOp(inst.op, s, a[0].v[i], inst.argc > 1 ? a[1].v[i] : 0.0, out.v[i]);
}

// to_float, to_int, to_uint.
void convert(const Inst& inst, const Value* a, const Module& m, Value& out) {
  const Scalar from = scalarOf(m.insts[inst.args[0]].type), to = scalarOf(inst.type);
  for (int i = 0; i < width(inst.type); ++i) out.v[i] = convertScalar(a[0].v[i], from, to);
}

// as_float, as_int, as_uint.
void reinterpret(const Inst& inst, const Value* a, const Module& m, Value& out) {
  const Scalar from = scalarOf(m.insts[inst.args[0]].type), to = scalarOf(inst.type);
  for (int i = 0; i < width(inst.type); ++i) out.v[i] = reinterpretBits(a[0].v[i], from, to);
}

void clamp(const Inst& inst, const Value* a, const Module&, Value& out) {
  for (int i = 0; i < width(inst.type); ++i) out.v[i] = std::min(std::max(a[0].v[i], a[1].v[i]), a[2].v[i]);
}

void lerp(const Inst& inst, const Value* a, const Module&, Value& out) {
  for (int i = 0; i < width(inst.type); ++i) out.v[i] = a[0].v[i] + (a[1].v[i] - a[0].v[i]) * a[2].v[i];
}

void smoothstepEach(const Inst& inst, const Value* a, const Module&, Value& out) {
  for (int i = 0; i < width(inst.type); ++i) out.v[i] = smoothstep(a[0].v[i], a[1].v[i], a[2].v[i]);
}

// A bool condition picks a whole value, a bool vector one component each.
void select(const Inst& inst, const Value* a, const Module& m, Value& out) {
  const bool whole = m.insts[inst.args[0]].type == Type::Bool;
  for (int i = 0; i < width(inst.type); ++i) out.v[i] = a[0].v[whole ? 0 : i] != 0.0 ? a[1].v[i] : a[2].v[i];
}

void swizzle(const Inst& inst, const Value* a, const Module&, Value& out) {
  for (int i = 0; i < width(inst.type); ++i) out.v[i] = a[0].v[swizzleComponent(inst.index, i)];
}

void combine(const Inst& inst, const Value* a, const Module& m, Value& out) {
  int k = 0;
  for (int arg = 0; arg < inst.argc; ++arg) {
    const int w = componentCount(m.insts[inst.args[arg]].type);
    for (int i = 0; i < w && k < 4; ++i) out.v[k++] = a[arg].v[i];
  }
}

constexpr Spelling call(const char* name) {
  return {Form::Call, name};
}
constexpr Spelling infix(const char* op) {
  return {Form::Infix, op};
}
// Each row names only what its op has; the members it leaves out keep their defaults (no spelling,
// no evaluator, reads nothing), which -Wmissing-field-initializers would flag on every row.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

// In Op order (checked below). Spellings: GLSL first, then HLSL.
constexpr OpInfo kOps[] = {
    // Leaves.
    {.op = Op::Constant, .name = "constant", .primitive = "", .kind = OpKind::Leaf},
    {.op = Op::Parameter,
     .name = "parameter",
     .primitive = "",
     .kind = OpKind::Leaf,
     .reads = Reads::Parameter},
    {.op = Op::Texture, .name = "texture", .primitive = "", .kind = OpKind::Leaf, .reads = Reads::Parameter},
    {.op = Op::Uv,
     .name = "uv",
     .primitive = "texcoord",
     .kind = OpKind::Leaf,
     .reads = Reads::Varying,
     .varying = Varying::Uv},
    {.op = Op::WorldPosition,
     .name = "world_position",
     .primitive = "world_position",
     .kind = OpKind::Leaf,
     .reads = Reads::Varying,
     .varying = Varying::WorldPosition},
    {.op = Op::InterpolatedNormal,
     .name = "interpolated_normal",
     .primitive = "interpolated_normal",
     .kind = OpKind::Leaf,
     .reads = Reads::Varying,
     .varying = Varying::WorldNormal},
    {.op = Op::FaceNormal,
     .name = "face_normal",
     .primitive = "face_normal",
     .kind = OpKind::Leaf,
     .reads = Reads::Varying,
     .varying = Varying::FaceNormal},
    {.op = Op::Barycentric,
     .name = "barycentric",
     .primitive = "barycentric",
     .kind = OpKind::Leaf,
     .reads = Reads::Varying,
     .varying = Varying::Barycentric},
    {.op = Op::InterpolatedTangent,
     .name = "interpolated_tangent",
     .primitive = "interpolated_tangent",
     .kind = OpKind::Leaf,
     .reads = Reads::Varying,
     .varying = Varying::WorldTangent},
    {.op = Op::VertexColor,
     .name = "color",
     .primitive = "color",
     .kind = OpKind::Leaf,
     .reads = Reads::Varying,
     .varying = Varying::Color},
    {.op = Op::Uv1,
     .name = "uv1",
     .primitive = "uv1",
     .kind = OpKind::Leaf,
     .reads = Reads::Varying,
     .varying = Varying::Uv1},
    {.op = Op::PixelCoord,
     .name = "pixel_coord",
     .primitive = "pixel_coord",
     .kind = OpKind::Leaf,
     .reads = Reads::Image},
    {.op = Op::ImageSize,
     .name = "image_size",
     .primitive = "image_size",
     .kind = OpKind::Leaf,
     .reads = Reads::Image},
    {.op = Op::EyePosition,
     .name = "eye_position",
     .primitive = "eye_position",
     .kind = OpKind::Leaf,
     .reads = Reads::Frame},
    {.op = Op::AmbientLight,
     .name = "ambient_light",
     .primitive = "ambient_light",
     .kind = OpKind::Leaf,
     .reads = Reads::Frame},
    {.op = Op::FragCoord,
     .name = "frag_coord",
     .primitive = "frag_coord",
     .kind = OpKind::Leaf,
     .reads = Reads::FragmentBuiltin},
    {.op = Op::FrontFacing,
     .name = "front_facing",
     .primitive = "front_facing",
     .kind = OpKind::Leaf,
     .reads = Reads::FragmentBuiltin},
    {.op = Op::ViewportSize,
     .name = "viewport_size",
     .primitive = "viewport_size",
     .kind = OpKind::Leaf,
     .reads = Reads::Frame},
    {.op = Op::CameraForward,
     .name = "camera_forward",
     .primitive = "camera_forward",
     .kind = OpKind::Leaf,
     .reads = Reads::Frame},
    {.op = Op::Time, .name = "time", .primitive = "time", .kind = OpKind::Leaf, .reads = Reads::Frame},
    {.op = Op::LightField,
     .name = "light_field",
     .primitive = "light_field",
     .kind = OpKind::Leaf,
     .reads = Reads::Lights},
    {.op = Op::LightUniform,
     .name = "light_uniform",
     .primitive = "",
     .kind = OpKind::Leaf,
     .reads = Reads::Lights},
    // Conversion.
    {.op = Op::Splat, .name = "splat", .primitive = "", .kind = OpKind::Pure, .evaluate = splat},
    // Componentwise and geometric math.
    {.op = Op::Negate,
     .name = "negate",
     .primitive = "negate",
     .kind = OpKind::Pure,
     .unary = [](double x) { return -x; }},
    {.op = Op::Abs,
     .name = "abs",
     .primitive = "abs",
     .kind = OpKind::Pure,
     .glsl = call("abs"),
     .hlsl = call("abs"),
     .unary = [](double x) { return std::abs(x); }},
    {.op = Op::Saturate,
     .name = "saturate",
     .primitive = "saturate",
     .kind = OpKind::Pure,
     .unary = saturate},
    // HLSL has normalize and reflect for vectors only (glslang calls a float argument ambiguous):
    // the printer writes them out for a float, as GLSL computes them.
    {.op = Op::Normalize,
     .name = "normalize",
     .primitive = "normalize",
     .kind = OpKind::Pure,
     .evaluate = normalize},
    {.op = Op::Sqrt,
     .name = "sqrt",
     .primitive = "sqrt",
     .kind = OpKind::Pure,
     .glsl = call("sqrt"),
     .hlsl = call("sqrt"),
     .unary = [](double x) { return std::sqrt(x); }},
    {.op = Op::Sin,
     .name = "sin",
     .primitive = "sin",
     .kind = OpKind::Pure,
     .glsl = call("sin"),
     .hlsl = call("sin"),
     .unary = [](double x) { return std::sin(x); }},
    {.op = Op::Cos,
     .name = "cos",
     .primitive = "cos",
     .kind = OpKind::Pure,
     .glsl = call("cos"),
     .hlsl = call("cos"),
     .unary = [](double x) { return std::cos(x); }},
    // GLSL's atan(y, x) is HLSL's atan2(y, x): the angle of (x, y) in [-pi, pi].
    {.op = Op::Atan2,
     .name = "atan2",
     .primitive = "atan2",
     .kind = OpKind::Pure,
     .glsl = call("atan"),
     .hlsl = call("atan2"),
     .binary = [](double y, double x) { return std::atan2(y, x); }},
    {.op = Op::Exp,
     .name = "exp",
     .primitive = "exp",
     .kind = OpKind::Pure,
     .glsl = call("exp"),
     .hlsl = call("exp"),
     .unary = [](double x) { return std::exp(x); }},
    {.op = Op::Log,
     .name = "log",
     .primitive = "log",
     .kind = OpKind::Pure,
     .glsl = call("log"),
     .hlsl = call("log"),
     .unary = [](double x) { return std::log(x); }},
    {.op = Op::Sign,
     .name = "sign",
     .primitive = "sign",
     .kind = OpKind::Pure,
     .glsl = call("sign"),
     .hlsl = call("sign"),
     .unary = [](double x) { return x > 0   ? 1.0
                                    : x < 0 ? -1.0
                                            : 0.0; }},
    {.op = Op::Floor,
     .name = "floor",
     .primitive = "floor",
     .kind = OpKind::Pure,
     .glsl = call("floor"),
     .hlsl = call("floor"),
     .unary = [](double x) { return std::floor(x); }},
    {.op = Op::Fract,
     .name = "fract",
     .primitive = "fract",
     .kind = OpKind::Pure,
     .glsl = call("fract"),
     .hlsl = call("frac"),
     .unary = [](double x) { return x - std::floor(x); }},
    // The math library's primitives. round is IEEE's roundTiesToEven on every path: GLSL's round()
    // may round halves either way, so GLSL writes roundEven; HLSL's round is round-to-nearest-even
    // (glslang lowers it to RoundEven); the CPU's nearbyint rounds so in the default rounding mode.
    {.op = Op::Tan,
     .name = "tan",
     .primitive = "tan",
     .kind = OpKind::Pure,
     .glsl = call("tan"),
     .hlsl = call("tan"),
     .unary = [](double x) { return std::tan(x); }},
    {.op = Op::Asin,
     .name = "asin",
     .primitive = "asin",
     .kind = OpKind::Pure,
     .glsl = call("asin"),
     .hlsl = call("asin"),
     .unary = [](double x) { return std::asin(x); }},
    {.op = Op::Acos,
     .name = "acos",
     .primitive = "acos",
     .kind = OpKind::Pure,
     .glsl = call("acos"),
     .hlsl = call("acos"),
     .unary = [](double x) { return std::acos(x); }},
    {.op = Op::Atan,
     .name = "atan",
     .primitive = "atan",
     .kind = OpKind::Pure,
     .glsl = call("atan"),
     .hlsl = call("atan"),
     .unary = [](double x) { return std::atan(x); }},
    {.op = Op::Exp2,
     .name = "exp2",
     .primitive = "exp2",
     .kind = OpKind::Pure,
     .glsl = call("exp2"),
     .hlsl = call("exp2"),
     .unary = [](double x) { return std::exp2(x); }},
    {.op = Op::Log2,
     .name = "log2",
     .primitive = "log2",
     .kind = OpKind::Pure,
     .glsl = call("log2"),
     .hlsl = call("log2"),
     .unary = [](double x) { return std::log2(x); }},
    {.op = Op::Ceil,
     .name = "ceil",
     .primitive = "ceil",
     .kind = OpKind::Pure,
     .glsl = call("ceil"),
     .hlsl = call("ceil"),
     .unary = [](double x) { return std::ceil(x); }},
    {.op = Op::Round,
     .name = "round",
     .primitive = "round",
     .kind = OpKind::Pure,
     .glsl = call("roundEven"),
     .hlsl = call("round"),
     .unary = [](double x) { return std::nearbyint(x); }},
    {.op = Op::Trunc,
     .name = "trunc",
     .primitive = "trunc",
     .kind = OpKind::Pure,
     .glsl = call("trunc"),
     .hlsl = call("trunc"),
     .unary = [](double x) { return std::trunc(x); }},
    // Screen-space derivatives (fragment stage only; type_check refuses them elsewhere). Pure, so
    // CSE merges them; the unary is what they are of a constant (0), for constant folding; the CPU
    // reference computes them across its quads (runtime/reference/interpreter.cpp).
    {.op = Op::Ddx,
     .name = "ddx",
     .primitive = "ddx",
     .kind = OpKind::Pure,
     .glsl = call("dFdx"),
     .hlsl = call("ddx"),
     .unary = [](double) { return 0.0; }},
    {.op = Op::Ddy,
     .name = "ddy",
     .primitive = "ddy",
     .kind = OpKind::Pure,
     .glsl = call("dFdy"),
     .hlsl = call("ddy"),
     .unary = [](double) { return 0.0; }},
    {.op = Op::Fwidth,
     .name = "fwidth",
     .primitive = "fwidth",
     .kind = OpKind::Pure,
     .glsl = call("fwidth"),
     .hlsl = call("fwidth"),
     .unary = [](double) { return 0.0; }},
    {.op = Op::Length,
     .name = "length",
     .primitive = "length",
     .kind = OpKind::Pure,
     .glsl = call("length"),
     .hlsl = call("length"),
     .evaluate = length},
    {.op = Op::Add,
     .name = "add",
     .primitive = "add",
     .kind = OpKind::Pure,
     .glsl = infix("+"),
     .hlsl = infix("+"),
     .binary = [](double a, double b) { return a + b; }},
    {.op = Op::Subtract,
     .name = "subtract",
     .primitive = "subtract",
     .kind = OpKind::Pure,
     .glsl = infix("-"),
     .hlsl = infix("-"),
     .binary = [](double a, double b) { return a - b; }},
    {.op = Op::Multiply,
     .name = "multiply",
     .primitive = "multiply",
     .kind = OpKind::Pure,
     .glsl = infix("*"),
     .hlsl = infix("*"),
     .binary = [](double a, double b) { return a * b; }},
    {.op = Op::Divide,
     .name = "divide",
     .primitive = "divide",
     .kind = OpKind::Pure,
     .glsl = infix("/"),
     .hlsl = infix("/"),
     .binary = [](double a, double b) { return a / b; }},
    {.op = Op::Min,
     .name = "min",
     .primitive = "min",
     .kind = OpKind::Pure,
     .glsl = call("min"),
     .hlsl = call("min"),
     .binary = [](double a, double b) { return std::min(a, b); }},
    {.op = Op::Max,
     .name = "max",
     .primitive = "max",
     .kind = OpKind::Pure,
     .glsl = call("max"),
     .hlsl = call("max"),
     .binary = [](double a, double b) { return std::max(a, b); }},
    {.op = Op::Pow,
     .name = "pow",
     .primitive = "pow",
     .kind = OpKind::Pure,
     .glsl = call("pow"),
     .hlsl = call("pow"),
     .binary = [](double a, double b) { return std::pow(a, b); }},
    {.op = Op::Dot,
     .name = "dot",
     .primitive = "dot",
     .kind = OpKind::Pure,
     .glsl = call("dot"),
     .hlsl = call("dot"),
     .evaluate = dotProduct},
    {.op = Op::Cross,
     .name = "cross",
     .primitive = "cross",
     .kind = OpKind::Pure,
     .glsl = call("cross"),
     .hlsl = call("cross"),
     .evaluate = cross},
    {.op = Op::Reflect, .name = "reflect", .primitive = "reflect", .kind = OpKind::Pure, .evaluate = reflect},
    {.op = Op::Step,
     .name = "step",
     .primitive = "step",
     .kind = OpKind::Pure,
     .glsl = call("step"),
     .hlsl = call("step"),
     .binary = [](double edge, double x) { return x < edge ? 0.0 : 1.0; }},
    // Comparisons: GLSL compares vectors with functions (lessThanEqual), HLSL with its operators.
    {.op = Op::LessEqual,
     .name = "less_equal",
     .primitive = "less_equal",
     .kind = OpKind::Pure,
     .evaluate = compare<isLessEqual>},
    {.op = Op::Equal,
     .name = "equal",
     .primitive = "equal",
     .kind = OpKind::Pure,
     .evaluate = compare<isEqual>},
    {.op = Op::Clamp,
     .name = "clamp",
     .primitive = "clamp",
     .kind = OpKind::Pure,
     .glsl = call("clamp"),
     .hlsl = call("clamp"),
     .evaluate = clamp},
    {.op = Op::Lerp,
     .name = "lerp",
     .primitive = "lerp",
     .kind = OpKind::Pure,
     .glsl = call("mix"),
     .hlsl = call("lerp"),
     .evaluate = lerp},
    {.op = Op::Smoothstep,
     .name = "smoothstep",
     .primitive = "smoothstep",
     .kind = OpKind::Pure,
     .glsl = call("smoothstep"),
     .hlsl = call("smoothstep"),
     .evaluate = smoothstepEach},
    {.op = Op::Select, .name = "select", .primitive = "select", .kind = OpKind::Pure, .evaluate = select},
    {.op = Op::Swizzle, .name = "swizzle", .primitive = "swizzle", .kind = OpKind::Pure, .evaluate = swizzle},
    {.op = Op::Combine, .name = "combine", .primitive = "combine", .kind = OpKind::Pure, .evaluate = combine},
    {.op = Op::Sample, .name = "sample", .primitive = "sample", .kind = OpKind::Effect},
    {.op = Op::ImageSample,
     .name = "image_sample",
     .primitive = "image_sample",
     .kind = OpKind::Effect,
     .reads = Reads::Image},
    {.op = Op::LightSum,
     .name = "light_sum",
     .primitive = "light_sum",
     .kind = OpKind::Effect,
     .reads = Reads::Lights},
    // Noise: helper functions in the generated source (backend/noise_helpers.cpp), overloaded on the
    // width of p; fbm's octave count is printed by the expression printer.
    {.op = Op::ValueNoise,
     .name = "value_noise",
     .primitive = "value_noise",
     .kind = OpKind::Pure,
     .glsl = call("fenyx_value_noise"),
     .hlsl = call("fenyx_value_noise"),
     .evaluate = evaluateValueNoise},
    {.op = Op::PerlinNoise,
     .name = "perlin_noise",
     .primitive = "perlin_noise",
     .kind = OpKind::Pure,
     .glsl = call("fenyx_perlin_noise"),
     .hlsl = call("fenyx_perlin_noise"),
     .evaluate = evaluatePerlinNoise},
    {.op = Op::CellularNoise,
     .name = "cellular_noise",
     .primitive = "cellular_noise",
     .kind = OpKind::Pure,
     .glsl = call("fenyx_cellular_noise"),
     .hlsl = call("fenyx_cellular_noise"),
     .evaluate = evaluateCellularNoise},
    {.op = Op::Fbm, .name = "fbm", .primitive = "fbm", .kind = OpKind::Pure, .evaluate = evaluateFbm},
    // Integer and boolean ops. Their int and uint forms compute in ir/integer_math.cpp.
    {.op = Op::Less, .name = "less", .primitive = "less", .kind = OpKind::Pure, .evaluate = compare<isLess>},
    {.op = Op::Greater,
     .name = "greater",
     .primitive = "greater",
     .kind = OpKind::Pure,
     .evaluate = compare<isGreater>},
    {.op = Op::GreaterEqual,
     .name = "greater_equal",
     .primitive = "greater_equal",
     .kind = OpKind::Pure,
     .evaluate = compare<isGreaterEqual>},
    {.op = Op::NotEqual,
     .name = "not_equal",
     .primitive = "not_equal",
     .kind = OpKind::Pure,
     .evaluate = compare<isNotEqual>},
    {.op = Op::And,
     .name = "and",
     .primitive = "and",
     .kind = OpKind::Pure,
     .binary = [](double a, double b) { return a != 0.0 && b != 0.0 ? 1.0 : 0.0; }},
    {.op = Op::Or,
     .name = "or",
     .primitive = "or",
     .kind = OpKind::Pure,
     .binary = [](double a, double b) { return a != 0.0 || b != 0.0 ? 1.0 : 0.0; }},
    {.op = Op::Not,
     .name = "not",
     .primitive = "not",
     .kind = OpKind::Pure,
     .unary = [](double a) { return a != 0.0 ? 0.0 : 1.0; }},
    {.op = Op::All, .name = "all", .primitive = "all", .kind = OpKind::Pure, .evaluate = all},
    {.op = Op::Any, .name = "any", .primitive = "any", .kind = OpKind::Pure, .evaluate = any},
    {.op = Op::Mod,
     .name = "mod",
     .primitive = "mod",
     .kind = OpKind::Pure,
     .binary = [](double x, double y) { return x - y * std::floor(x / y); }},
    {.op = Op::BitAnd,
     .name = "bit_and",
     .primitive = "bit_and",
     .kind = OpKind::Pure,
     .glsl = infix("&"),
     .hlsl = infix("&"),
     .evaluate = integerOnly},
    {.op = Op::BitOr,
     .name = "bit_or",
     .primitive = "bit_or",
     .kind = OpKind::Pure,
     .glsl = infix("|"),
     .hlsl = infix("|"),
     .evaluate = integerOnly},
    {.op = Op::BitXor,
     .name = "bit_xor",
     .primitive = "bit_xor",
     .kind = OpKind::Pure,
     .glsl = infix("^"),
     .hlsl = infix("^"),
     .evaluate = integerOnly},
    {.op = Op::BitNot,
     .name = "bit_not",
     .primitive = "bit_not",
     .kind = OpKind::Pure,
     .evaluate = integerOnly},
    {.op = Op::ShiftLeft,
     .name = "shift_left",
     .primitive = "shift_left",
     .kind = OpKind::Pure,
     .evaluate = integerOnly},
    {.op = Op::ShiftRight,
     .name = "shift_right",
     .primitive = "shift_right",
     .kind = OpKind::Pure,
     .evaluate = integerOnly},
    {.op = Op::ToFloat,
     .name = "to_float",
     .primitive = "to_float",
     .kind = OpKind::Pure,
     .evaluate = convert},
    {.op = Op::ToInt, .name = "to_int", .primitive = "to_int", .kind = OpKind::Pure, .evaluate = convert},
    {.op = Op::ToUint, .name = "to_uint", .primitive = "to_uint", .kind = OpKind::Pure, .evaluate = convert},
    {.op = Op::AsFloat,
     .name = "as_float",
     .primitive = "as_float",
     .kind = OpKind::Pure,
     .evaluate = reinterpret},
    {.op = Op::AsInt, .name = "as_int", .primitive = "as_int", .kind = OpKind::Pure, .evaluate = reinterpret},
    {.op = Op::AsUint,
     .name = "as_uint",
     .primitive = "as_uint",
     .kind = OpKind::Pure,
     .evaluate = reinterpret},
    // Matrices: the same matrices in both languages (HLSL's constructor takes rows, so the printer
    // transposes it; mul is the dialect's transform: GLSL a * b, HLSL mul(a, b), which takes a
    // vector b as a column). HLSL has no inverse: a helper function.
    {.op = Op::MatrixFromColumns,
     .name = "matrix_from_columns",
     .primitive = "matrix_from_columns",
     .kind = OpKind::Pure,
     .evaluate = evaluateMatrixFromColumns},
    {.op = Op::MatrixColumn,
     .name = "matrix_column",
     .primitive = "matrix_column",
     .kind = OpKind::Pure,
     .evaluate = evaluateMatrixColumn},
    {.op = Op::Mul, .name = "mul", .primitive = "mul", .kind = OpKind::Pure, .evaluate = evaluateMul},
    {.op = Op::Transpose,
     .name = "transpose",
     .primitive = "transpose",
     .kind = OpKind::Pure,
     .glsl = call("transpose"),
     .hlsl = call("transpose"),
     .evaluate = evaluateTranspose},
    {.op = Op::Inverse,
     .name = "inverse",
     .primitive = "inverse",
     .kind = OpKind::Pure,
     .glsl = call("inverse"),
     .hlsl = call("fenyx_inverse"),
     .evaluate = evaluateInverse},
    {.op = Op::Determinant,
     .name = "determinant",
     .primitive = "determinant",
     .kind = OpKind::Pure,
     .glsl = call("determinant"),
     .hlsl = call("determinant"),
     .evaluate = evaluateDeterminant},
    // The frame's matrices, which the steps of `transform` read (printed as FenyxFrame's members).
    {.op = Op::FrameWorld,
     .name = "frame_world",
     .primitive = "frame_world",
     .kind = OpKind::Leaf,
     .reads = Reads::Frame},
    {.op = Op::FrameWorldInverse,
     .name = "frame_world_inverse",
     .primitive = "frame_world_inverse",
     .kind = OpKind::Leaf,
     .reads = Reads::Frame},
    {.op = Op::FrameNormalMatrix,
     .name = "frame_normal_matrix",
     .primitive = "frame_normal_matrix",
     .kind = OpKind::Leaf,
     .reads = Reads::Frame},
    {.op = Op::FrameView,
     .name = "frame_view",
     .primitive = "frame_view",
     .kind = OpKind::Leaf,
     .reads = Reads::Frame},
    {.op = Op::FrameViewInverse,
     .name = "frame_view_inverse",
     .primitive = "frame_view_inverse",
     .kind = OpKind::Leaf,
     .reads = Reads::Frame},
};

#pragma GCC diagnostic pop

static_assert(std::size(kOps) == size_t(Op::Count_), "one row per op");

constexpr bool inOpOrder() {
  for (size_t i = 0; i < std::size(kOps); ++i)
    if (kOps[i].op != Op(i)) return false;
  return true;
}
static_assert(inOpOrder(), "the rows of kOps follow the order of enum Op");

}  // namespace

const OpInfo& opInfo(Op op) {
  return kOps[size_t(op)];
}

std::span<const OpInfo> opTable() {
  return kOps;
}

const OpInfo* findPrimitive(std::string_view stdlibName) {
  static const std::map<std::string_view, const OpInfo*> byPrimitive = [] {
    std::map<std::string_view, const OpInfo*> m;
    for (const OpInfo& info : kOps)
      if (!info.primitive.empty()) m.emplace(info.primitive, &info);
    return m;
  }();
  auto it = byPrimitive.find(stdlibName);
  return it == byPrimitive.end() ? nullptr : it->second;
}

}  // namespace fenyx::ir
