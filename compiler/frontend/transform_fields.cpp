#include "frontend/transform_fields.h"

#include <array>
#include <optional>

namespace fenyx {

namespace {

constexpr std::array<const char*, 4> kSpaces = {"object", "world", "view", "tangent"};
constexpr std::array<const char*, 3> kKinds = {"point", "vector", "normal"};

// The index of field `name`'s string among `names`; a diagnostic naming them when it is not one.
template <size_t N>
std::optional<size_t> readChoice(const JsonValue& node, const char* name,
                                 const std::array<const char*, N>& names, const NodeDoc& doc,
                                 const std::string& file, DiagnosticList& diags) {
  std::string list;
  for (size_t i = 0; i < N; ++i) list += std::string(i ? (i + 1 == N ? " or " : ", ") : "") + names[i];
  const std::string pointer = doc.pointer + "/" + name;
  const JsonValue* v = node.find(name);
  if (!v) {
    diags.error(file, pointer, std::string("transform needs '") + name + "' (" + list + ")");
    return std::nullopt;
  }
  if (v->isString())
    for (size_t i = 0; i < N; ++i)
      if (v->string == names[i]) return i;
  diags.error(file, pointer,
              std::string("'") + name + "' must be " + list + ", got " +
                  (v->isString() ? quoteJsonText(v->string) : std::string(jsonKindName(v->kind))));
  return std::nullopt;
}

}  // namespace

bool readTransformFields(const JsonValue& node, NodeDoc& doc, const std::string& file,
                         DiagnosticList& diags) {
  const std::optional<size_t> from = readChoice(node, "from", kSpaces, doc, file, diags);
  const std::optional<size_t> to = readChoice(node, "to", kSpaces, doc, file, diags);
  const std::optional<size_t> kind = readChoice(node, "kind", kKinds, doc, file, diags);
  if (!from || !to || !kind) return false;
  doc.transform = {Space(*from), Space(*to), TransformKind(*kind)};
  return true;
}

std::vector<std::string> transformSteps(const TransformFields& t) {
  if (t.from == t.to) return {};
  const std::string kind = kKinds[size_t(t.kind)];
  std::vector<std::string> steps;
  if (t.from != Space::World) steps.push_back(std::string(kSpaces[size_t(t.from)]) + "_to_world_" + kind);
  if (t.to != Space::World) steps.push_back("world_to_" + std::string(kSpaces[size_t(t.to)]) + "_" + kind);
  return steps;
}

}  // namespace fenyx
