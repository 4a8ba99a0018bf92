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
  const std::optional<ir::NoiseKind> kind =
      noise && noise->isString() ? ir::findNoiseKind(noise->string) : std::nullopt;
  if (!kind) {
    diags.error(file, doc.pointer + "/noise", "fbm needs 'noise': \"value\", \"perlin\" or \"cellular\"");
    ok = false;
  } else {
    doc.noise = int(*kind);
  }
  return ok;
}

}  // namespace fenyx
