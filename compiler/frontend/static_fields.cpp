#include "frontend/static_fields.h"

#include <algorithm>

#include "base/names.h"
#include "driver/budgets.h"

namespace fenyx {

bool declaresStatic(const JsonValue& node) {
  const JsonValue* s = node.find("static");
  return s && !(s->kind == JsonValue::Kind::Bool && !s->boolean);
}

bool readStaticParameter(const JsonValue& node, NodeDoc& doc, const std::string& file,
                         DiagnosticList& diags) {
  const JsonValue* flag = node.find("static");
  if (flag->kind != JsonValue::Kind::Bool) {
    diags.error(file, doc.pointer + "/static",
                "expected true or false, got " + std::string(jsonKindName(flag->kind)));
    return false;
  }
  const JsonValue* type = node.find("type");
  const std::string typePointer = doc.pointer + "/type";
  if (!type || !type->isString() || (type->string != "bool" && type->string != "enum")) {
    diags.error(file, typePointer,
                "a static parameter has type bool or enum (with its \"values\")" +
                    std::string(type && type->isString() ? ", got '" + type->string + "'" : ""));
    return false;
  }
  for (const char* field : {"sampler", "color_space"})
    if (node.find(field)) {
      diags.error(file, doc.pointer + "/" + field,
                  std::string("'") + field + "' belongs to a texture2d parameter");
      return false;
    }
  doc.isStatic = true;
  doc.parameterType = Type::Uint;  // an enum's value index; a static parameter is never a uniform
  const JsonValue* values = node.find("values");
  const JsonValue* def = node.find("default");
  const std::string defPointer = doc.pointer + "/default";
  if (type->string == "bool") {
    if (values) {
      diags.error(file, doc.pointer + "/values", "a static bool's values are false and true: drop 'values'");
      return false;
    }
    doc.staticValues = {"false", "true"};
    if (def && def->kind != JsonValue::Kind::Bool) {
      diags.error(file, defPointer, "expected true or false, got " + std::string(jsonKindName(def->kind)));
      return false;
    }
    doc.parameterType = Type::Bool;
    doc.staticDefault = def && def->boolean ? 1 : 0;
    return true;
  }
  const std::string valuesPointer = doc.pointer + "/values";
  if (!values || !values->isArray() || values->items.empty()) {
    diags.error(file, valuesPointer, "a static enum needs \"values\": an array of one or more names");
    return false;
  }
  // Each value is a variant of the material, so more values than a material may have variants is
  // refused here, before anything is done per value (a static_switch's missing-branch errors each
  // list the values).
  if (values->items.size() > budgets::kMaxVariants) {
    diags.error(file, valuesPointer,
                "a static enum has at most " + std::to_string(budgets::kMaxVariants) +
                    " values (each value is a variant, and a material has at most that many), got " +
                    std::to_string(values->items.size()));
    return false;
  }
  bool ok = true;
  for (size_t i = 0; i < values->items.size(); ++i) {
    const JsonValue& v = values->items[i];
    const std::string at = jsonPointerAppend(valuesPointer, i);
    if (!v.isString() || !isIdentifier(v.string)) {
      diags.error(file, at, "expected a name ([A-Za-z_][A-Za-z0-9_]*)");
      ok = false;
    } else if (v.string == "switch") {
      // A static_switch names its branches after the values, beside its own 'switch' input.
      diags.error(file, at,
                  "'switch' cannot be a value: a static_switch's branch would be its 'switch' input");
      ok = false;
    } else if (std::find(doc.staticValues.begin(), doc.staticValues.end(), v.string) !=
               doc.staticValues.end()) {
      diags.error(file, at, "'" + v.string + "' is listed twice");
      ok = false;
    } else {
      doc.staticValues.push_back(v.string);
    }
  }
  if (!ok) return false;
  if (!def) return true;  // the first value
  const auto it = def->isString() ? std::find(doc.staticValues.begin(), doc.staticValues.end(), def->string)
                                  : doc.staticValues.end();
  if (it == doc.staticValues.end()) {
    std::string names;
    for (const std::string& n : doc.staticValues) names += (names.empty() ? "" : ", ") + n;
    diags.error(file, defPointer, "expected one of the values (" + names + ")");
    return false;
  }
  doc.staticDefault = int(it - doc.staticValues.begin());
  return true;
}

bool checkNotStaticFields(const JsonValue& node, const NodeDoc& doc, const std::string& file,
                          DiagnosticList& diags) {
  if (!node.find("values")) return true;
  diags.error(file, doc.pointer + "/values",
              "'values' belongs to a static enum parameter (\"type\": \"enum\", \"static\": true)");
  return false;
}

}  // namespace fenyx
