// The IR's op table against the node library (stdlib/nodes.json) and against itself: every
// primitive has exactly one row and every row's primitive exists, so neither can miss an op; each
// row carries what its kind needs (an evaluator for pure ops, a spelling or a printer hook).
#include "ir/op_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "frontend/node_library.h"
#include "test_support.h"

namespace fenyx::test {
namespace {

TEST(OpTable, EveryPrimitiveOfTheLibraryHasARow) {
  const NodeLibrary& lib = NodeLibrary::builtin();
  for (const std::string& name : lib.primitiveNames()) {
    const ir::OpInfo* info = ir::findPrimitive(name);
    ASSERT_NE(info, nullptr) << "stdlib primitive '" << name << "' has no row in compiler/ir/op_table.cpp";
    EXPECT_EQ(info->primitive, name);
  }
}

TEST(OpTable, EveryRowNamesAPrimitiveOfTheLibrary) {
  const NodeLibrary& lib = NodeLibrary::builtin();
  for (const ir::OpInfo& info : ir::opTable()) {
    if (info.primitive.empty()) continue;  // internal: constant, parameter, splat, light_uniform...
    const OpDef* def = lib.find(std::string(info.primitive));
    ASSERT_NE(def, nullptr) << "op table row '" << info.name << "' names '" << info.primitive
                            << "', which stdlib/nodes.json does not define";
    EXPECT_TRUE(def->primitive) << info.primitive << " is a compound in stdlib/nodes.json";
  }
}

TEST(OpTable, RowsAreCompleteForTheirKind) {
  std::set<std::string_view> names, primitives;
  for (const ir::OpInfo& info : ir::opTable()) {
    SCOPED_TRACE(std::string(info.name));
    EXPECT_TRUE(names.insert(info.name).second) << "two rows share the name";
    if (!info.primitive.empty()) {
      EXPECT_TRUE(primitives.insert(info.primitive).second);
    }
    const int evaluators = (info.unary != nullptr) + (info.binary != nullptr) + (info.evaluate != nullptr);
    EXPECT_EQ(evaluators, info.kind == ir::OpKind::Pure ? 1 : 0) << "pure ops and only they evaluate";
    for (const ir::Spelling& s : {info.glsl, info.hlsl}) {
      EXPECT_EQ(s.text != nullptr, s.form != ir::Form::Hook) << "a call or operator needs its text";
      if (info.kind != ir::OpKind::Pure) {
        EXPECT_EQ(s.form, ir::Form::Hook) << "leaves and effects are hooks";
      }
    }
    EXPECT_EQ(info.glsl.form, info.hlsl.form) << "both languages write the op in the same form";
    EXPECT_EQ(info.reads == ir::Reads::Varying, info.varying != ir::Varying::Count);
  }
}

// Constant folding evaluates the new ops from their rows: the values of the formulas.
TEST(OpTable, NewOpsFoldToTheirFormulas) {
  const std::optional<std::array<double, 4>> out = foldedOutput(R"(%0: float = constant [1]
%1: float = constant [-1]
%2: float = atan2 %0, %1
%3: float = exp %0
%4: float = constant [0.5]
%5: float = log %4
%6: float3 = constant [-2, 0, 5]
%7: float3 = sign %6
%8: float3 = combine %2, %3, %5
%9: float3 = add %8, %7
%10: float4 = combine %9, %0
output %10
)");
  ASSERT_TRUE(out);
  EXPECT_DOUBLE_EQ((*out)[0], 3 * std::numbers::pi / 4 - 1);  // atan2(1, -1) + sign(-2)
  EXPECT_DOUBLE_EQ((*out)[1], std::numbers::e + 0);           // exp(1) + sign(0)
  EXPECT_DOUBLE_EQ((*out)[2], std::log(0.5) + 1);             // log(0.5) + sign(5)
  EXPECT_DOUBLE_EQ((*out)[3], 1);
}

}  // namespace
}  // namespace fenyx::test
