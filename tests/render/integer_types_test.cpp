// The int, uint and bool types of issue 14 (docs/formats.md "Integer and boolean types") on the GLSL
// path, the HLSL path and the CPU reference, at chosen inputs (op_cells.h: the inputs are uniforms,
// so the GPU computes every op). The expected values come from the documented definitions, written
// out here on 64-bit integers; results that need every bit (wrapping, the minimum int) are compared
// exactly on the GPU (`equals`), small ones are shown as colours.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "op_cells.h"

namespace fenyx::rtest {
namespace {

constexpr int64_t kIntMin = -2147483648LL, kIntMax = 2147483647LL;
constexpr int64_t kTwo32 = 4294967296LL;

// A 64-bit result brought into int's range the way two's complement wraps it.
int64_t wrapInt(int64_t x) {
  int64_t r = ((x % kTwo32) + kTwo32) % kTwo32;
  return r > kIntMax ? r - kTwo32 : r;
}
int64_t wrapUint(int64_t x) {
  return ((x % kTwo32) + kTwo32) % kTwo32;
}
// Division truncated towards zero, a / 0 = a, min / -1 = min.
int64_t divInt(int64_t a, int64_t b) {
  if (b == 0) return a;
  return wrapInt(a / b);  // C++ truncates; min / -1 = 2^31 wraps to min
}
// x - y * floor(x / y) on exact integers, mod(x, 0) = x.
int64_t modFloored(int64_t x, int64_t y) {
  if (y == 0) return x;
  const int64_t q = x / y - ((x % y != 0 && ((x < 0) != (y < 0))) ? 1 : 0);
  return x - y * q;
}

std::vector<double> ds(std::initializer_list<int64_t> v) {
  std::vector<double> out;
  for (int64_t x : v) out.push_back(double(x));
  return out;
}
CellInput in(const std::string& port, const std::string& type, std::vector<double> v) {
  return {port, type, std::move(v)};
}
// A cell that passes when the op's value equals `expected` in every bit.
OpCell exact(const std::string& op, std::vector<CellInput> inputs, const std::string& type,
             std::vector<double> expected, const std::string& what) {
  OpCell c{op, std::move(inputs), {1, 1, 1, 1}, 1, {0, 0, 0, 0}, {1, 1, 1, 1}, what};
  c.equals = CellInput{"expected", type, std::move(expected)};
  return c;
}
// A cell showing a small int, uint or bool result as (v + 8) / 16.
OpCell shown(const std::string& op, std::vector<CellInput> inputs, const V4& expected, int width,
             const std::string& what) {
  OpCell c{op, std::move(inputs), expected, width, {8, 8, 8, 8}, {0.0625, 0.0625, 0.0625, 0.0625}, what};
  c.toFloat = true;
  return c;
}

using IntegerTypesTest = OpCellTest;

TEST_F(IntegerTypesTest, ArithmeticWrapsModulo2To32) {
  const int64_t big = 65536;
  checkCells({
      exact("add", {in("a", "int4", ds({kIntMax, -5, kIntMin, 100})), in("b", "int4", ds({1, 3, -1, -200}))},
            "int4", ds({wrapInt(kIntMax + 1), -2, wrapInt(kIntMin - 1), -100}), "int overflow wraps"),
      exact("subtract", {in("a", "uint2", ds({0, 5})), in("b", "uint2", ds({1, 7}))}, "uint2",
            ds({wrapUint(-1), wrapUint(5 - 7)}), "uint underflow wraps"),
      exact("multiply", {in("a", "int3", ds({big, -big, 46341})), in("b", "int3", ds({big, big, 46341}))},
            "int3", ds({wrapInt(big * big), wrapInt(-big * big), wrapInt(46341LL * 46341)}),
            "int products wrap"),
      exact("multiply", {in("a", "uint", ds({kTwo32 - 1})), in("b", "uint", ds({3}))}, "uint",
            ds({wrapUint((kTwo32 - 1) * 3)}), "uint products wrap"),
      exact("negate", {in("a", "int2", ds({kIntMin, 7}))}, "int2", ds({wrapInt(-kIntMin), -7}),
            "-(min int) is min int"),
      exact("abs", {in("a", "int3", ds({kIntMin, -7, 7}))}, "int3", ds({kIntMin, 7, 7}),
            "|min int| is min int"),
  });
}

TEST_F(IntegerTypesTest, DivisionAndModAreDefinedEverywhere) {
  const std::vector<int64_t> a{7, -7, 7, kIntMin}, b{2, 2, 0, -1};
  const std::vector<int64_t> x{-1, 1, 7, -7}, y{3, -3, 0, -1};
  const std::vector<int64_t> ua{7, kTwo32 - 1, 5, 9}, ub{2, 16, 0, 4};
  checkCells({
      exact("divide",
            {in("a", "int4", ds({a[0], a[1], a[2], a[3]})), in("b", "int4", ds({b[0], b[1], b[2], b[3]}))},
            "int4", ds({divInt(a[0], b[0]), divInt(a[1], b[1]), divInt(a[2], b[2]), divInt(a[3], b[3])}),
            "towards zero; a / 0 = a; min / -1 = min"),
      exact("divide",
            {in("a", "uint4", ds({ua[0], ua[1], ua[2], ua[3]})),
             in("b", "uint4", ds({ub[0], ub[1], ub[2], ub[3]}))},
            "uint4", ds({ua[0] / ub[0], ua[1] / ub[1], ua[2], ua[3] / ub[3]}), "uint; a / 0 = a"),
      exact("mod",
            {in("x", "int4", ds({x[0], x[1], x[2], x[3]})), in("y", "int4", ds({y[0], y[1], y[2], y[3]}))},
            "int4",
            ds({modFloored(x[0], y[0]), modFloored(x[1], y[1]), modFloored(x[2], y[2]),
                modFloored(x[3], y[3])}),
            "the sign of y; mod(x, 0) = x"),
      exact("mod", {in("x", "int2", ds({kIntMin, kIntMin})), in("y", "int2", ds({-1, 3}))}, "int2",
            ds({modFloored(kIntMin, -1), modFloored(kIntMin, 3)}), "of the minimum int"),
      exact("mod", {in("x", "uint3", ds({kTwo32 - 1, 7, 9})), in("y", "uint3", ds({10, 0, 4}))}, "uint3",
            ds({(kTwo32 - 1) % 10, 7, 9 % 4}), "uint; mod(x, 0) = x"),
  });
}

TEST_F(IntegerTypesTest, BitOperationsAndShifts) {
  const int64_t high = 0x80000000LL;
  checkCells({
      exact(
          "bit_and",
          {in("a", "uint3", ds({12, 0xF0F0F0F0LL, kTwo32 - 1})), in("b", "uint3", ds({10, 0xFF00FF00LL, 5}))},
          "uint3", ds({12 & 10, 0xF0F0F0F0LL & 0xFF00FF00LL, 5}), "and"),
      exact("bit_or", {in("a", "int2", ds({-16, 1})), in("b", "int2", ds({3, 6}))}, "int2", ds({-13, 7}),
            "or, two's complement"),
      exact("bit_xor", {in("a", "uint2", ds({12, kTwo32 - 1})), in("b", "uint2", ds({10, 1}))}, "uint2",
            ds({6, kTwo32 - 2}), "xor"),
      exact("bit_not", {in("a", "int3", ds({0, 5, kIntMin}))}, "int3", ds({-1, -6, kIntMax}), "not = -a - 1"),
      exact("shift_left", {in("a", "uint4", ds({1, 1, 3, 1})), in("n", "uint4", ds({31, 32, 33, 4}))},
            "uint4", ds({high, 1, 6, 16}), "by n mod 32"),
      exact("shift_right",
            {in("a", "int4", ds({-16, -1, kIntMin, 16})), in("n", "int4", ds({2, 31, 31, 36}))}, "int4",
            ds({-4, -1, -1, 1}), "int: arithmetic"),
      exact("shift_right", {in("a", "uint2", ds({high, kTwo32 - 1})), in("n", "uint2", ds({31, 28}))},
            "uint2", ds({1, 15}), "uint: logical"),
  });
}

TEST_F(IntegerTypesTest, ComparisonsAndLogic) {
  // Shown as (v + 8) / 16: a bool is 0 or 1, 1/16 apart.
  auto v = [](double a, double b, double c, double d) { return V4{a, b, c, d}; };
  checkCells({
      shown("less", {in("a", "int4", ds({1, 2, 3, -1})), in("b", "int4", ds({2, 2, 2, 2}))}, v(1, 0, 0, 1), 4,
            "int: -1 < 2"),
      shown("less", {in("a", "uint2", ds({kTwo32 - 1, 1})), in("b", "uint2", ds({2, 2}))}, v(0, 1, 0, 0), 2,
            "uint: 4294967295 > 2"),
      shown("greater_equal", {in("a", "float3", {0.5, -0.25, 2}), in("b", "float3", {0.5, 0, 3})},
            v(1, 0, 0, 0), 3, "float"),
      shown("not_equal", {in("a", "bool4", {1, 1, 0, 0}), in("b", "bool4", {1, 0, 1, 0})}, v(0, 1, 1, 0), 4,
            "bool"),
      shown("equal", {in("a", "int3", ds({kIntMin, 0, 5})), in("b", "int3", ds({kIntMin, -0, 6}))},
            v(1, 1, 0, 0), 3, "int"),
      shown("and", {in("a", "bool4", {1, 1, 0, 0}), in("b", "bool4", {1, 0, 1, 0})}, v(1, 0, 0, 0), 4, "and"),
      shown("or", {in("a", "bool4", {1, 1, 0, 0}), in("b", "bool4", {1, 0, 1, 0})}, v(1, 1, 1, 0), 4, "or"),
      shown("not", {in("a", "bool2", {1, 0})}, v(0, 1, 0, 0), 2, "not"),
      shown("all", {in("a", "bool3", {1, 1, 0})}, v(0, 0, 0, 0), 1, "all of 1, 1, 0"),
      shown("any", {in("a", "bool3", {0, 0, 1})}, v(1, 1, 1, 1), 1, "any of 0, 0, 1"),
      shown("all", {in("a", "bool", {1})}, v(1, 1, 1, 1), 1, "all of a bool"),
      shown("select",
            {in("condition", "bool4", {1, 0, 1, 0}), in("a", "int4", ds({1, 2, 3, 4})),
             in("b", "int4", ds({-1, -2, -3, -4}))},
            v(1, -2, 3, -4), 4, "per component"),
      shown("select",
            {in("condition", "bool", {0}), in("a", "uint3", ds({1, 2, 3})), in("b", "uint3", ds({4, 5, 6}))},
            v(4, 5, 6, 0), 3, "whole"),
  });
}

float asFloat(uint32_t u) {
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}
uint32_t bitsOf(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

TEST_F(IntegerTypesTest, ConversionsAndBitCasts) {
  auto v = [](double a, double b, double c, double d) { return V4{a, b, c, d}; };
  const uint32_t piBits = 0x40490fdbu;
  checkCells({
      shown("to_int", {in("a", "float4", {-2.75, 2.75, -0.5, 3})},
            v(std::trunc(-2.75), std::trunc(2.75), 0, 3), 4, "towards zero"),
      shown("to_uint", {in("a", "float2", {2.75, 7.5})}, v(2, 7, 0, 0), 2, "towards zero"),
      exact("to_uint", {in("a", "int2", ds({-1, kIntMin}))}, "uint2", ds({wrapUint(-1), wrapUint(kIntMin)}),
            "an int's bits kept"),
      exact("to_int", {in("a", "uint2", ds({kTwo32 - 1, 0x80000000LL}))}, "int2",
            ds({wrapInt(kTwo32 - 1), wrapInt(0x80000000LL)}), "a uint's bits kept"),
      shown("to_int", {in("a", "bool2", {1, 0})}, v(1, 0, 0, 0), 2, "bool: 1 or 0"),
      OpCell{"to_float",
             {in("a", "int3", ds({-3, 7, 2}))},
             {-3, 7, 2, 0},
             3,
             {8, 8, 8, 8},
             {0.0625, 0.0625, 0.0625, 0.0625},
             "int"},
      exact("to_float", {in("a", "uint", ds({16777217}))}, "float", {double(float(16777217.0))},
            "rounded to the nearest float"),
      exact("as_uint", {in("a", "float3", {1.0, -2.0, 0.15625})}, "uint3",
            ds({bitsOf(1.0f), bitsOf(-2.0f), bitsOf(0.15625f)}), "a float's bits"),
      exact("as_int", {in("a", "float2", {-2.0, 1.0})}, "int2",
            ds({int32_t(bitsOf(-2.0f)), int32_t(bitsOf(1.0f))}), "a float's bits, signed"),
      exact("as_float", {in("a", "uint2", ds({piBits, bitsOf(-0.5f)}))}, "float2",
            {double(asFloat(piBits)), -0.5}, "bits read as a float"),
      exact("as_float", {in("a", "int", ds({int32_t(bitsOf(-0.75f))}))}, "float", {-0.75}, "an int's bits"),
  });
}

// Number literals become ints or uints where T is one, and a scalar broadcasts within its element
// type: the literal is written in the graph (a CellInput without a type).
TEST_F(IntegerTypesTest, LiteralsAdoptTheIntegerTypeAndScalarsBroadcast) {
  checkCells({
      exact("add", {in("a", "int3", ds({1, 2, kIntMax})), in("b", "", {5})}, "int3",
            ds({6, 7, wrapInt(kIntMax + 5)}), "an int3 plus 5"),
      exact("multiply", {in("a", "uint2", ds({2, 3})), in("b", "", {4294967295.0})}, "uint2",
            ds({wrapUint(2 * (kTwo32 - 1)), wrapUint(3 * (kTwo32 - 1))}), "a uint2 times 4294967295"),
      exact("bit_xor", {in("a", "", {-1}), in("b", "int2", ds({0, 5}))}, "int2", ds({-1, -6}),
            "a literal first: T from the second input"),
      exact("divide", {in("a", "int4", ds({9, -9, 9, 9})), in("b", "int", ds({-2}))}, "int4",
            ds({divInt(9, -2), divInt(-9, -2), -4, -4}), "an int scalar broadcasts"),
      shown("select", {in("condition", "bool", {1}), in("a", "", {3}), in("b", "int2", ds({1, 2}))},
            V4{3, 3, 0, 0}, 2, "a literal into select's a"),
  });
}

// A scene sets int, uint and bool parameters (docs/formats.md "In scenes"); a value that is not
// whole, out of range or not a boolean is an error at its pointer, and no image is made.
TEST_F(IntegerTypesTest, SceneParametersSetIntUintAndBoolUniforms) {
  TempDir dir;
  const Json nodes = {
      {"counts", {{"op", "parameter"}, {"type", "int3"}, {"default", {0, 0, 0}}}},
      {"mask", {{"op", "parameter"}, {"type", "int"}, {"default", 0}}},
      {"offset", {{"op", "parameter"}, {"type", "uint"}, {"default", 0}}},
      {"flip", {{"op", "parameter"}, {"type", "bool2"}, {"default", {false, false}}}},
      {"masked", {{"op", "bit_and"}, {"inputs", {{"a", "counts"}, {"b", "mask"}}}}},
      {"picked", {{"op", "select"}, {"inputs", {{"condition", "flip"}, {"a", {1, 2}}, {"b", {-1, -2}}}}}},
      {"f", {{"op", "to_float"}, {"inputs", {{"a", "masked"}}}}},
      {"g", {{"op", "to_float"}, {"inputs", {{"a", "picked"}}}}},
      {"gx", {{"op", "swizzle"}, {"components", "x"}, {"inputs", {{"a", "g"}}}}},
      {"of", {{"op", "to_float"}, {"inputs", {{"a", "offset"}}}}},
      {"alpha", {{"op", "add"}, {"inputs", {{"a", "gx"}, {"b", "of"}}}}},
      {"v", {{"op", "combine"}, {"inputs", {{"x", "f"}, {"y", "alpha"}}}}},
      {"shown", {{"op", "multiply"}, {"inputs", {{"a", "v"}, {"b", 0.0625}}}}},
      {"shifted", {{"op", "add"}, {"inputs", {{"a", "shown"}, {"b", 0.5}}}}},
  };
  Json graph = {{"fenyx", 1}, {"name", "scene_ints"}, {"nodes", nodes}, {"output", "shifted"}};
  // (v + 8) / 16 per channel: counts & mask in rgb, the picked value in alpha.
  dir.write("material.json", graph);
  PlaneScene plane;
  plane.width = plane.height = 8;
  Json scene = planeSceneJson(plane);
  scene["parameters"] = {{"counts", {5, -3, 6}}, {"mask", 6}, {"offset", 2}, {"flip", {true, false}}};
  const std::string path = dir.write("scene.json", scene);
  const V4 expected{(double(5 & 6) + 8) / 16, (double(-3 & 6) + 8) / 16, (double(6 & 6) + 8) / 16,
                    (1.0 + 2 + 8) / 16};
  renderAndCheck(path, plane.width, plane.height,
                 {{4, 4, expected, "counts & mask; flip.x picks 1, plus offset"}}, allPaths());

  const std::vector<std::pair<Json, std::string>> bad = {
      {{{"counts", {5, 1.5, 6}}}, "/parameters/counts"},
      {{{"mask", 2147483648.0}}, "/parameters/mask"},
      {{{"offset", -1}}, "/parameters/offset"},
      {{{"offset", 4294967296.0}}, "/parameters/offset"},
      {{{"flip", 1}}, "/parameters/flip"},
      {{{"flip", {true, 0}}}, "/parameters/flip/1"},
  };
  for (const auto& [parameters, pointer] : bad) {
    scene["parameters"] = parameters;
    const std::string badPath = dir.write("bad.json", scene);
    for (const PathCase& p : allPaths()) {
      const RenderResult r = renderer().render(badPath, p.options);
      EXPECT_EQ(r.status, Status::InputError) << parameters.dump() << " on " << p.name;
      EXPECT_FALSE(r.image.has_value());
      EXPECT_NE(r.diags.format().find(badPath + ": " + pointer + ": error: "), std::string::npos)
          << r.diags.format();
    }
  }
}

}  // namespace
}  // namespace fenyx::rtest
