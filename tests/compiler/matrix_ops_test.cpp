// The matrix types and ops in the compiler (docs/formats.md, "Matrices and spaces"): float3x3 and
// float4x4 parameters land in the layout row-major, three or four rows of 16 bytes, and the SPIR-V
// of both languages agrees with it; HLSL writes a matrix built from columns as the transpose of its
// row constructor and gets fenyx_inverse only for the sizes it inverts; constant matrices fold; and
// bad matrix input is diagnosed at its JSON pointer, with no implicit conversion into a matrix.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fenyx/compiler.h"
#include "ir/ir_text.h"
#include "passes/passes.h"
#include "test_support.h"

namespace fenyx::test {
namespace {

using nlohmann::json;

std::string graphWith(const std::string& nodes, const std::string& output) {
  return R"({"fenyx": 1, "name": "bad", "nodes": {)" + nodes + R"(}, "output": ")" + output + R"("})";
}

// Every matrix op on parameters of both sizes, summed into a float4.
constexpr const char* kMatrices = R"({"fenyx": 1, "name": "matrices", "nodes": {
  "a": {"op": "parameter", "type": "float3x3", "default": [1, 0, 0, 0, 2, 0, 0, 0, 4]},
  "f": {"op": "parameter", "type": "float"},
  "b": {"op": "parameter", "type": "float4x4"},
  "v": {"op": "parameter", "type": "float3", "default": [1, 2, 3]},
  "ia": {"op": "inverse", "inputs": {"a": "a"}},
  "ta": {"op": "transpose", "inputs": {"a": "ia"}},
  "aa": {"op": "mul", "inputs": {"a": "ta", "b": "a"}},
  "av": {"op": "mul", "inputs": {"a": "aa", "b": "v"}},
  "d": {"op": "determinant", "inputs": {"a": "b"}},
  "built": {"op": "matrix_from_columns", "inputs": {"x": [1, 0, 0, 0], "y": [0, 1, 0, 0], "z": [0, 0, 1, 0], "w": "b.out"}},
  "bb": {"op": "mul", "inputs": {"a": "built", "b": "b"}},
  "c": {"op": "matrix_column", "column": 3, "inputs": {"a": "bb"}},
  "color": {"op": "combine", "inputs": {"x": "av", "w": "d"}},
  "sum": {"op": "add", "inputs": {"a": "color", "b": "c"}},
  "out": {"op": "multiply", "inputs": {"a": "sum", "b": "f"}}
}, "output": "out"})";

std::string withoutColumnW(std::string text) {
  // "w": "b.out" is not a float4 column: the working graph takes b's column 3 instead.
  const std::string from = R"("w": "b.out")", to = R"("w": "b3")";
  text.replace(text.find(from), from.size(), to);
  const std::string anchor = R"("d": {)";
  text.insert(text.find(anchor), R"("b3": {"op": "matrix_column", "column": 3, "inputs": {"a": "b"}},
  )");
  return text;
}

TEST(MatrixOps, ParametersLandRowMajorInTheLayoutAndBothLanguagesAgree) {
  TempDir dir;
  writeFile(dir.path() / "matrices.json", withoutColumnW(kMatrices));
  const fs::path out = dir.path() / "out";
  const ProcessResult r = fenyx({"compile", "matrices.json", "-o", out.string()}, dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const json layout = json::parse(readFile(out / "matrices.layout.json"));
  json material;
  for (const json& b : layout.at("uniform_blocks"))
    if (b.at("name") == "FenyxMaterial") material = b;
  ASSERT_FALSE(material.is_null());
  // Each member on a 16-byte boundary; a float3x3 is three rows of 16 bytes, a float4x4 four.
  const json want = json::parse(R"([
    {"name": "a", "symbol": "p_a", "type": "float3x3", "offset": 0, "size": 48, "matrix_layout": "row_major"},
    {"name": "f", "symbol": "p_f", "type": "float", "offset": 48, "size": 4},
    {"name": "b", "symbol": "p_b", "type": "float4x4", "offset": 64, "size": 64, "matrix_layout": "row_major"},
    {"name": "v", "symbol": "p_v", "type": "float3", "offset": 128, "size": 12}])");
  EXPECT_EQ(material.at("members"), want) << material.dump(2);
  EXPECT_EQ(material.at("size"), 144);
  checkLayoutParity(out, "matrices");
  // The public API's view of the same members.
  const api::CompileResult c = api::compileString(withoutColumnW(kMatrices), "matrices.json");
  ASSERT_TRUE(c.ok()) << c.formattedDiagnostics();
  for (const api::UniformBlock& b : c.material->layout.uniformBlocks)
    if (b.name == "FenyxMaterial") {
      ASSERT_EQ(b.members.size(), 4u);
      EXPECT_EQ(b.members[0].type, api::ValueType::Float3x3);
      EXPECT_EQ(b.members[0].typeName, "float3x3");
      EXPECT_TRUE(b.members[0].rowMajor);
      EXPECT_EQ(b.members[2].type, api::ValueType::Float4x4);
    }
  const api::LoadResult loaded = api::parseGraph(withoutColumnW(kMatrices), "matrices.json");
  ASSERT_TRUE(loaded.graph);
  const std::vector<api::Parameter>& parameters = loaded.graph->parameters();
  ASSERT_EQ(parameters.size(), 4u);
  EXPECT_EQ(parameters[0].type, api::ParameterType::Float3x3);
  EXPECT_EQ(parameters[0].defaultValue, (std::vector<double>{1, 0, 0, 0, 2, 0, 0, 0, 4}));
  // Without a default, a matrix parameter is the identity.
  EXPECT_EQ(parameters[2].defaultValue,
            (std::vector<double>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}));
}

TEST(MatrixOps, HlslTransposesItsRowConstructorAndDeclaresOnlyTheInverseItCalls) {
  const api::CompileResult r = api::compileString(withoutColumnW(kMatrices), "matrices.json");
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  const std::string& glsl = r.material->glsl.fragment.source;
  const std::string& hlsl = r.material->hlsl.fragment.source;
  EXPECT_NE(glsl.find("layout(offset = 0, row_major) mat3 p_a;"), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("inverse(p_a)"), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("mat4(vec4(1.0, 0.0, 0.0, 0.0), vec4(0.0, 1.0, 0.0, 0.0), vec4(0.0, 0.0, 1.0, 0.0), "),
            std::string::npos)
      << glsl;
  EXPECT_EQ(glsl.find("fenyx_inverse"), std::string::npos) << glsl;
  EXPECT_NE(hlsl.find("row_major float3x3 p_a : packoffset(c0);"), std::string::npos) << hlsl;
  EXPECT_NE(hlsl.find("row_major float4x4 p_b : packoffset(c4);"), std::string::npos) << hlsl;
  EXPECT_NE(hlsl.find("float3x3 fenyx_inverse(float3x3 m) {"), std::string::npos) << hlsl;
  EXPECT_EQ(hlsl.find("float4x4 fenyx_inverse"), std::string::npos) << "only the size it inverts\n" << hlsl;
  EXPECT_NE(hlsl.find("transpose(float4x4(float4(1.0, 0.0, 0.0, 0.0), "), std::string::npos) << hlsl;
  EXPECT_NE(hlsl.find("mul(t"), std::string::npos) << hlsl;
  EXPECT_NE(hlsl.find("transpose(t"), std::string::npos) << "matrix_column of HLSL's rows\n" << hlsl;
  EXPECT_FALSE(r.material->hlsl.fragment.spirv.empty());
  EXPECT_FALSE(r.material->glsl.fragment.spirv.empty());
}

// A constant matrix is matrix_from_columns of constant columns; ops of constant matrices fold to
// constants (a vector) or to constant columns (a matrix).
TEST(MatrixOps, ConstantMatricesFold) {
  std::string error;
  std::optional<ir::Module> m = ir::parseIr(R"(%0: float3 = constant [2, 0, 0]
%1: float3 = constant [1, 4, 0]
%2: float3 = constant [0, 0, 0.5]
%3: float3x3 = matrix_from_columns %0, %1, %2
%4: float3x3 = inverse %3
%5: float3x3 = transpose %4
%6: float3 = constant [1, 2, 3]
%7: float3 = mul %5, %6
%8: float = determinant %3
%9: float3 = matrix_column %4 column 1
%10: float4 = combine %7, %8
output %10
)",
                                            error);
  ASSERT_TRUE(m) << error;
  const ir::Module folded = passes::runPipeline(*m, {});
  const ir::Inst& out = folded.at(folded.output);
  ASSERT_EQ(out.op, ir::Op::Constant) << ir::dump(folded);
  // M (rows): [2 1 0; 0 4 0; 0 0 0.5]; its inverse: [0.5 -0.125 0; 0 0.25 0; 0 0 2]; transposed
  // times (1, 2, 3): (0.5, -0.125 + 0.5, 6); det 4.
  EXPECT_DOUBLE_EQ(out.value[0], 0.5);
  EXPECT_DOUBLE_EQ(out.value[1], 0.375);
  EXPECT_DOUBLE_EQ(out.value[2], 6);
  EXPECT_DOUBLE_EQ(out.value[3], 4);
  EXPECT_NE(ir::dump(*m).find("matrix_column %4 column 1"), std::string::npos) << ir::dump(*m);
}

TEST(MatrixOps, BadMatrixInputIsDiagnosedAtItsPointer) {
  const std::string nodes = R"(
    "m": {"op": "parameter", "type": "float3x3"},
    "q": {"op": "parameter", "type": "float4x4"},
    "v": {"op": "parameter", "type": "float4"},
    "floatIntoMatrix": {"op": "transpose", "inputs": {"a": 1}},
    "vectorIntoMatrix": {"op": "inverse", "inputs": {"a": "v"}},
    "matrixIntoNumeric": {"op": "add", "inputs": {"a": "m", "b": "m"}},
    "wrongWidth": {"op": "mul", "inputs": {"a": "m", "b": "v"}},
    "wrongSize": {"op": "mul", "inputs": {"a": "m", "b": "q"}},
    "floatTimes": {"op": "mul", "inputs": {"a": "m", "b": 2}},
    "mixedColumns": {"op": "matrix_from_columns", "inputs": {"x": [1, 0, 0], "y": [0, 1, 0], "z": "v"}},
    "fourFloat3": {"op": "matrix_from_columns", "inputs": {"x": [1, 0, 0], "y": [0, 1, 0], "z": [0, 0, 1], "w": [0, 0, 0]}},
    "pastTheEnd": {"op": "matrix_column", "column": 3, "inputs": {"a": "m"}},
    "out": {"op": "constant", "value": [0, 0, 0, 1]})";
  bool ok = true;
  EXPECT_EQ(
      checkText(graphWith(nodes, "out"), "bad.json", &ok),
      "bad.json: /nodes/floatIntoMatrix/inputs/a: error: expected a float3x3 or a float4x4, got float "
      "(constant)\n"
      "bad.json: /nodes/vectorIntoMatrix/inputs/a: error: expected a float3x3 or a float4x4, got float4 "
      "from node 'v'\n"
      "bad.json: /nodes/matrixIntoNumeric/inputs/a: error: expected a numeric value, got float3x3 from "
      "node 'm'\n"
      "bad.json: /nodes/matrixIntoNumeric/inputs/b: error: expected a numeric value, got float3x3 from "
      "node 'm'\n"
      "bad.json: /nodes/wrongWidth/inputs/b: error: mul of a float3x3 takes a float3 or a float3x3, got "
      "float4\n"
      "bad.json: /nodes/wrongSize/inputs/b: error: mul of a float3x3 takes a float3 or a float3x3, got "
      "float4x4\n"
      "bad.json: /nodes/floatTimes/inputs/b: error: expected a float3x3, a float4x4, a float3 or a float4, "
      "got float (constant)\n"
      "bad.json: /nodes/mixedColumns/inputs/z: error: a column of a float3x3 is a float3, got float4\n"
      "bad.json: /nodes/fourFloat3/inputs/x: error: a column of a float4x4 is a float4, got float3\n"
      "bad.json: /nodes/fourFloat3/inputs/y: error: a column of a float4x4 is a float4, got float3\n"
      "bad.json: /nodes/fourFloat3/inputs/z: error: a column of a float4x4 is a float4, got float3\n"
      "bad.json: /nodes/fourFloat3/inputs/w: error: a column of a float4x4 is a float4, got float3\n"
      "bad.json: /nodes/pastTheEnd/column: error: column 3 is out of range for a float3x3 (0 to 2)\n");
  EXPECT_FALSE(ok);
}

TEST(MatrixOps, BadMatrixFieldsAndValuesAreDiagnosedAtTheirPointers) {
  const std::string nodes = R"(
    "short": {"op": "parameter", "type": "float3x3", "default": [1, 0, 0, 0]},
    "scalar": {"op": "parameter", "type": "float4x4", "default": 1},
    "badElement": {"op": "parameter", "type": "float3x3", "default": [1, 0, 0, 0, 1, 0, 0, 0, "x"]},
    "wrongCount": {"op": "constant", "type": "float4x4", "value": [1, 0, 0, 0, 1, 0, 0, 0, 1]},
    "noType": {"op": "constant", "value": [1, 0, 0, 0, 1, 0, 0, 0, 1]},
    "noColumn": {"op": "matrix_column", "inputs": {"a": "short"}},
    "textColumn": {"op": "matrix_column", "column": "x", "inputs": {"a": "short"}},
    "bigColumn": {"op": "matrix_column", "column": 4, "inputs": {"a": "short"}},
    "m": {"op": "parameter", "type": "float4x4"})";
  EXPECT_EQ(
      checkText(graphWith(nodes, "m"), "bad.json"),
      "bad.json: /nodes/short/default: error: expected 9 numbers for a float3x3 (its columns one after "
      "another; no scalar broadcast into a matrix), got 4 numbers\n"
      "bad.json: /nodes/scalar/default: error: expected 16 numbers for a float4x4 (its columns one after "
      "another; no scalar broadcast into a matrix), got number\n"
      "bad.json: /nodes/badElement/default/8: error: expected a finite float\n"
      "bad.json: /nodes/wrongCount/value: error: expected 16 numbers for a float4x4 (its columns one "
      "after another; no scalar broadcast into a matrix), got 9 numbers\n"
      "bad.json: /nodes/noType/value: error: expected an array of 2 to 4 numbers, got 9 elements\n"
      "bad.json: /nodes/noColumn/column: error: matrix_column needs 'column' (an integer from 0 to 3)\n"
      "bad.json: /nodes/textColumn/column: error: column must be an integer from 0 to 3, got string\n"
      "bad.json: /nodes/bigColumn/column: error: column must be an integer from 0 to 3, got 4\n"
      "bad.json: /output: error: expected a surface or a float4, got float4x4 from node 'm'\n");
}

// The CLI: exit 1, one line per problem, nothing written.
TEST(MatrixOps, TheCliRefusesAMatrixOutputAndWritesNothing) {
  TempDir dir;
  writeFile(dir.path() / "bad.json",
            graphWith(R"("m": {"op": "constant", "type": "float3x3", "value": [1, 0, 0, 0, 1, 0, 0, 0, 1]},
                          "t": {"op": "transpose", "inputs": {"a": "m"}})",
                      "t"));
  const fs::path out = dir.path() / "out";
  const ProcessResult r = fenyx({"compile", "bad.json", "-o", out.string()}, dir.path());
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_EQ(r.err, "bad.json: /output: error: expected a surface or a float4, got float3x3 from node 't'\n");
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out));
}

}  // namespace
}  // namespace fenyx::test
