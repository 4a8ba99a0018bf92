#include "frontend/fbm_fields.h"

#include "ir/noise.h"

namespace fenyx {

bool readFbmFields(const JsonValue& node, NodeDoc& doc, const std::string& file, DiagnosticList& diags) {
  bool ok = true;
  const std::string range = "an integer from 1 to " + std::to_string(ir::kMaxFbmOctaves);
  const JsonValue* octaves = node.find("octaves");
  if (!octaves) {
    diags.error(file, doc.pointer + "/octaves", "fbm needs 'octaves' (" + range + ")");
    ok = false;
  } else if (!octaves->isNumber() || !octaves->isInteger || octaves->number < 1 ||
             octaves->number > ir::kMaxFbmOctaves) {
    const std::string got = octaves->isNumber() ? octaves->string : std::string(jsonKindName(octaves->kind));
    diags.error(file, doc.pointer + "/octaves", "octaves must be " + range + ", got " + got);
    ok = false;
  } else {
    doc.octaves = int(octaves->number);
  }
  const JsonValue* noise = node.find("noise");
  static constexpr const char* kNames[] = {"value", "perlin", "cellular"};
  int kind = -1;
  if (noise && noise->isString())
    for (int k = 0; k < 3; ++k)
      if (noise->string == kNames[k]) kind = k;
  if (kind < 0) {
    diags.error(file, doc.pointer + "/noise", "fbm needs 'noise': \"value\", \"perlin\" or \"cellular\"");
    ok = false;
  } else {
    doc.noise = kind;
  }
  return ok;
}

}  // namespace fenyx
