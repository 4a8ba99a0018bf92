// The typed IR: a material lowered to primitive ops in SSA form. Values live in one arena;
// blocks order them. Block 0 is the fragment's main body; each light_sum owns a block that is
// evaluated once per light (a loop over the dynamic light array, or unrolled for static lights).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "base/texture_sampling.h"
#include "base/types.h"
#include "frontend/node_library.h"

namespace fenyx::ir {

using ValueId = uint32_t;
constexpr ValueId kNone = ~0u;

enum class Op : uint8_t {
  // Leaves.
  Constant,             // value
  Parameter,            // index: parameter index
  Texture,              // index: parameter index (a texture2d parameter)
  Uv,                   // the interpolated uv0
  WorldPosition,        // the interpolated world position
  InterpolatedNormal,   // the interpolated world normal, not renormalized
  FaceNormal,           // the triangle's unit world normal (a geometry stage computes it)
  Barycentric,          // the pixel's barycentric coordinates in its triangle (geometry stage)
  InterpolatedTangent,  // the interpolated world tangent (xyz not renormalized) and handedness (w)
  VertexColor,          // the interpolated vertex colour
  Uv1,                  // the interpolated second uv set
  PixelCoord,           // post-process: the pixel's centre in pixels
  ImageSize,            // post-process: the image's size in pixels
  EyePosition,
  AmbientLight,
  FragCoord,      // the fragment's pixel centre in pixels
  FrontFacing,    // 1 on a front face, 0 on a back face (a float)
  ViewportSize,   // the render target's width and height in pixels (a frame uniform)
  CameraForward,  // the unit direction the camera looks along, world space (a frame uniform)
  Time,           // seconds (a frame uniform)
  LightField,     // index: field of the light being summed (inside a light_sum block)
  LightUniform,   // index: light number, field: field (static lights, after unrolling)
  // Conversion.
  Splat,  // a float broadcast to `type`
  // Componentwise and geometric math.
  Negate,
  Abs,
  Saturate,
  Normalize,
  Sqrt,
  Sin,
  Cos,
  Atan2,  // args: y, x
  Exp,
  Log,  // natural
  Sign,
  Floor,
  Fract,
  // The math library's primitives (issue 14): componentwise, as their GLSL/HLSL namesakes.
  Tan,
  Asin,
  Acos,
  Atan,  // of one argument: (-pi/2, pi/2)
  Exp2,
  Log2,
  Ceil,
  Round,  // halves to even (GLSL roundEven, HLSL round)
  Trunc,
  Ddx,  // screen-space derivatives across the 2x2 quad: fragment stage only
  Ddy,
  Fwidth,  // |ddx| + |ddy|
  Length,
  Add,
  Subtract,
  Multiply,
  Divide,
  Min,
  Max,
  Pow,
  Dot,
  Cross,
  Reflect,
  Step,
  LessEqual,
  Equal,  // comparisons giving a bool as wide as their operands (the others below)
  Clamp,
  Lerp,
  Smoothstep,
  Select,       // args: bool condition, a (if true), b
  Swizzle,      // index: the components, 2 bits each; field: their count
  Combine,      // args concatenated
  Sample,       // args: texture, uv
  ImageSample,  // post-process: args[0] a float2 offset in pixels; the rendered image there
  LightSum,     // args[0]: the per-light value in block `index`; the sum over all lights
  // Noise (ir/noise.h): args[0] is a float2 or float3 point; the result a float.
  ValueNoise,
  PerlinNoise,
  CellularNoise,
  Fbm,  // args: p, lacunarity, gain; index: the octave count; field: the NoiseKind it sums
  // Integer and boolean ops (docs/formats.md "Integer and boolean types"). On int and uint, Add,
  // Subtract, Multiply and Negate wrap; Divide and Mod are defined at 0 (ir/integer_math.h).
  Less,
  Greater,
  GreaterEqual,
  NotEqual,
  And,
  Or,
  Not,
  All,
  Any,
  Mod,  // x - y * floor(x / y); the floored remainder on int and uint
  BitAnd,
  BitOr,
  BitXor,
  BitNot,
  ShiftLeft,  // by n & 31
  ShiftRight,
  ToFloat,
  ToInt,
  ToUint,
  AsFloat,  // bit casts
  AsInt,
  AsUint,
  // Matrices (ir/matrix_ops.h): a matrix value holds its columns one after another.
  MatrixFromColumns,  // args: the 3 or 4 columns
  MatrixColumn,       // index: which column
  Mul,                // matrix * matrix, or matrix * column vector
  Transpose,
  Inverse,  // GLSL's inverse(); HLSL a helper (backend/matrix_helpers.cpp)
  Determinant,
  // The frame's matrices (leaves; the steps of `transform` read them; layout/model.h: FenyxFrame).
  FrameWorld,
  FrameWorldInverse,
  FrameNormalMatrix,
  FrameView,
  FrameViewInverse,
  Count_
};

std::string_view opName(Op op);

// The interpolated values the stages pass to the fragment stage, by location (layout.h).
enum class Varying : uint8_t {
  WorldPosition,
  WorldNormal,
  Uv,
  FaceNormal,
  Barycentric,
  WorldTangent,
  Color,
  Uv1,
  Count
};
// Whether a varying is computed per triangle by a geometry stage (not by the vertex stage).
inline bool fromGeometryStage(Varying v) {
  return v == Varying::FaceNormal || v == Varying::Barycentric;
}

struct Inst {
  Op op = Op::Constant;
  Type type = Type::Float;
  uint8_t argc = 0;
  std::array<ValueId, 4> args{kNone, kNone, kNone, kNone};
  std::array<double, 4> value{};
  uint32_t index = 0;
  uint32_t field = 0;
  uint32_t origin = 0;  // into Module::origins
  uint32_t block = 0;
};

// Where an instruction came from, for comments and for mapping shader errors back to the graph.
struct Origin {
  int node = -1;        // the user node's index in document order; -1 for none
  std::string op;       // the user node's op
  std::string detail;   // the stdlib-internal node path, e.g. "lightFactor.attenuation"
  std::string pointer;  // the user node's JSON pointer
  // Inside an inlined node definition: the steps from the user node down to the definition's node
  // ("in node 'b' (op mylib.brick): lib/brick.json: /nodes/m"), as a diagnostic's trace; and that
  // node's op, which names its temporary as the same node written in a graph would be named.
  std::string trace;
  std::string nameHint;
};

struct Block {
  std::vector<ValueId> insts;
  ValueId owner = kNone;  // the LightSum that owns this block; kNone for main
};

struct Parameter {
  std::string name;
  Type type = Type::Float;
  ConstValue defaultValue;              // numeric parameters
  std::string textureDefault;           // texture parameters: a PNG path (resolved), possibly empty
  std::string textureDefaultAsWritten;  // the same path relative to the graph file, as written
  TextureSampling sampling;             // texture parameters: sampler state and colour space
  std::string pointer;
};

struct Module {
  std::string name;
  std::string file;
  std::vector<Inst> insts;
  std::vector<Block> blocks;
  std::vector<Origin> origins;
  std::vector<Parameter> parameters;  // in document order
  ValueId output = kNone;             // a float4
  bool outputIsSurface = false;
  bool postProcess = false;  // a post-process graph: compiled to a compute stage

  ValueId emit(Inst inst, uint32_t block);
  const Inst& at(ValueId v) const { return insts[v]; }
};

// Swizzle components packed as Inst::index, 2 bits each.
uint32_t packSwizzle(const std::string& components);
inline int swizzleComponent(uint32_t packed, int i) {
  return int((packed >> (2 * i)) & 3u);
}

// A textual dump, one instruction per line, for tests and --dump-ir.
std::string dump(const Module& m);

}  // namespace fenyx::ir
