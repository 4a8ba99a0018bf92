// A graph's render_state in layout.json (the blend factors spelled out), read back to the same bytes,
// and its diagnostics.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "driver/compile.h"
#include "fenyx/compiler.h"
#include "layout/read_json.h"

namespace fenyx::test {
namespace {

using nlohmann::json;

std::string graphWith(const std::string& state) {
  return R"({"fenyx": 1, "name": "g", "nodes": {"c": {"op": "constant", "value": [1, 0, 0, 0.5]}},
             "output": "c", "render_state": )" +
         state + "}";
}

TEST(RenderState, LayoutCarriesItWithTheBlendEquations) {
  api::CompileResult r = api::compileString(graphWith(R"({"blend": "blend", "cull": "back"})"), "g.json");
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  const json layout = json::parse(r.material->layoutJson);
  EXPECT_EQ(layout.at("render_state"), json::parse(R"({"blend": "blend", "premultiplied": false,
                "color_blend": {"src": "src_alpha", "dst": "one_minus_src_alpha", "op": "add"},
                "alpha_blend": {"src": "one", "dst": "one_minus_src_alpha", "op": "add"},
                "cull": "back", "front_face": "counter_clockwise", "double_sided": false,
                "depth_test": true, "depth_compare": "less", "depth_write": false})"));
  // Read back by the one layout reader: the same bytes again.
  const LayoutReadResult read = readLayoutJson(r.material->layoutJson);
  ASSERT_TRUE(read.layout) << read.error;
  ASSERT_TRUE(read.layout->renderState.has_value());
  EXPECT_EQ(layoutJson(*read.layout, read.fileBase), r.material->layoutJson);
  // A factor edited by hand that does not follow from the blend is an error, not ignored.
  json edited = layout;
  edited["render_state"]["color_blend"]["src"] = "one";
  EXPECT_EQ(readLayoutJson(edited.dump()).error,
            "layout /render_state/color_blend/src: expected \"src_alpha\"");
  // The API's view.
  EXPECT_EQ(r.material->layout.renderState.colorSrc, "src_alpha");
  EXPECT_EQ(r.material->layout.renderState.cull, "back");
  EXPECT_FALSE(r.material->layout.renderState.depthWrite);
  // No render_state: none in layout.json (every other material's layout as before), the defaults.
  api::CompileResult plain = api::compileString(
      R"({"fenyx": 1, "nodes": {"c": {"op": "constant", "value": [1, 0, 0, 1]}}, "output": "c"})", "p.json");
  ASSERT_TRUE(plain.ok());
  EXPECT_FALSE(json::parse(plain.material->layoutJson).contains("render_state"));
  EXPECT_EQ(plain.material->layout.renderState.blend, "opaque");
  EXPECT_TRUE(plain.material->layout.renderState.depthWrite);
}

TEST(RenderState, MaskedDiscardsBelowTheCutoffInBothLanguages) {
  api::CompileResult r =
      api::compileString(graphWith(R"({"blend": "masked", "alpha_cutoff": 0.25})"), "g.json");
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  EXPECT_NE(r.material->glsl.fragment.source.find(".a < 0.25) discard;"), std::string::npos);
  EXPECT_NE(r.material->hlsl.fragment.source.find(".a < 0.25) discard;"), std::string::npos);
}

TEST(RenderState, BadValuesAreOneDiagnosticEachAtTheirPointer) {
  const api::CompileResult r = api::compileString(
      graphWith(R"({"blend": "glass", "cull": 1, "depth_write": "no", "alpha_cutoff": 0.5, "stencil": 1})"),
      "g.json");
  EXPECT_EQ(r.status, api::Status::InputError);
  EXPECT_EQ(
      r.formattedDiagnostics(),
      "g.json: /render_state/stencil: error: unknown field 'stencil' (fields: blend, premultiplied, "
      "alpha_cutoff, cull, double_sided, depth_test, depth_write)\n"
      "g.json: /render_state/blend: error: expected one of \"opaque\", \"masked\", \"blend\", \"additive\"\n"
      "g.json: /render_state/cull: error: expected one of \"none\", \"back\", \"front\"\n"
      "g.json: /render_state/depth_write: error: expected true or false\n"
      "g.json: /render_state/alpha_cutoff: error: only \"blend\": \"masked\" has an alpha cutoff\n");
  const api::CompileResult post = api::compileString(
      R"({"fenyx": 1, "kind": "post_process", "nodes": {"c": {"op": "image"}}, "output": "c",
          "render_state": {"blend": "blend"}})",
      "p.json");
  EXPECT_EQ(post.formattedDiagnostics(),
            "p.json: /render_state: error: a post-process graph writes every pixel once: it has no render "
            "state\n");
}

}  // namespace
}  // namespace fenyx::test
