#include "frontend/render_state_doc.h"

#include <set>

namespace fenyx {

RenderState readRenderState(const JsonValue& value, const std::string& path, DiagnosticList& diags) {
  RenderState state;
  const std::string base = "/render_state";
  if (!value.isObject()) {
    diags.error(path, base,
                "expected an object (fields: blend, premultiplied, alpha_cutoff, cull, "
                "double_sided, depth_test, depth_write)");
    return state;
  }
  static const std::set<std::string> kFields = {"blend",        "premultiplied", "alpha_cutoff", "cull",
                                                "double_sided", "depth_test",    "depth_write"};
  for (const auto& [key, member] : value.members) {
    (void)member;
    if (!kFields.count(key))
      diags.error(
          path, jsonPointerAppend(base, key),
          "unknown field '" + key +
              "' (fields: blend, premultiplied, alpha_cutoff, cull, double_sided, depth_test, depth_write)");
  }
  auto name = [&](const char* key, auto parse, const char* choices, auto& out) {
    const JsonValue* v = value.find(key);
    if (!v) return;
    const auto parsed = v->isString() ? parse(v->string) : std::nullopt;
    if (!parsed)
      diags.error(path, jsonPointerAppend(base, key), std::string("expected one of ") + choices);
    else
      out = *parsed;
  };
  auto flag = [&](const char* key, bool& out) {
    const JsonValue* v = value.find(key);
    if (!v) return false;
    if (v->kind != JsonValue::Kind::Bool)
      diags.error(path, jsonPointerAppend(base, key), "expected true or false");
    else
      out = v->boolean;
    return true;
  };
  BlendMode blend = BlendMode::Opaque;
  name("blend", parseBlendMode, "\"opaque\", \"masked\", \"blend\", \"additive\"", blend);
  // Transparent surfaces do not hide what is drawn after them, as engines default.
  state.setBlend(blend);
  name("cull", parseCullMode, "\"none\", \"back\", \"front\"", state.cull);
  flag("depth_write", state.depthWrite);
  flag("depth_test", state.depthTest);
  flag("double_sided", state.doubleSided);
  if (flag("premultiplied", state.premultiplied) && state.blend != BlendMode::Blend)
    diags.error(path, base + "/premultiplied", "only \"blend\": \"blend\" has a premultiplied form");
  if (const JsonValue* cutoff = value.find("alpha_cutoff")) {
    if (state.blend != BlendMode::Masked)
      diags.error(path, base + "/alpha_cutoff", "only \"blend\": \"masked\" has an alpha cutoff");
    else if (!cutoff->isNumber() || !(cutoff->number >= 0 && cutoff->number <= 1))
      diags.error(path, base + "/alpha_cutoff", "expected a number from 0 to 1");
    else
      state.alphaCutoff = cutoff->number;
  }
  return state;
}

}  // namespace fenyx
