#include "frontend/sampler_fields.h"

namespace fenyx {

namespace {

// A string member that must be one of `names`; reports at its pointer otherwise.
template <typename T, typename Parse>
bool readChoice(const JsonValue& v, const std::string& pointer, const std::string& file, const char* names,
                Parse parse, T& out, DiagnosticList& diags) {
  if (!v.isString()) {
    diags.error(file, pointer,
                "expected a string (" + std::string(names) + "), got " + std::string(jsonKindName(v.kind)));
    return false;
  }
  const auto parsed = parse(v.string);
  if (!parsed) {
    diags.error(file, pointer, "unknown value '" + v.string + "' (expected " + names + ")");
    return false;
  }
  out = *parsed;
  return true;
}

constexpr const char* kWrapNames = "repeat, clamp or mirror";

bool readWrap(const JsonValue& v, const std::string& pointer, const std::string& file, TextureSampling& out,
              DiagnosticList& diags) {
  if (v.isArray()) {
    if (v.items.size() != 2) {
      diags.error(
          file, pointer,
          "expected a wrap mode or a pair [u, v] of them, got an array of " + std::to_string(v.items.size()));
      return false;
    }
    bool ok = readChoice(v.items[0], jsonPointerAppend(pointer, size_t(0)), file, kWrapNames,
                         parseTextureWrap, out.wrapU, diags);
    ok &= readChoice(v.items[1], jsonPointerAppend(pointer, size_t(1)), file, kWrapNames, parseTextureWrap,
                     out.wrapV, diags);
    return ok;
  }
  if (!readChoice(v, pointer, file, kWrapNames, parseTextureWrap, out.wrapU, diags)) return false;
  out.wrapV = out.wrapU;
  return true;
}

bool readSampler(const JsonValue& v, const std::string& pointer, const std::string& file,
                 TextureSampling& out, DiagnosticList& diags) {
  if (!v.isObject()) {
    diags.error(file, pointer,
                "expected an object {filter, mipmaps, wrap}, got " + std::string(jsonKindName(v.kind)));
    return false;
  }
  bool ok = true;
  for (const auto& [key, value] : v.members) {
    const std::string p = jsonPointerAppend(pointer, key);
    if (key == "filter") {
      ok &= readChoice(value, p, file, "nearest or linear", parseTextureFilter, out.filter, diags);
    } else if (key == "mipmaps") {
      if (value.kind != JsonValue::Kind::Bool) {
        diags.error(file, p, "expected true or false, got " + std::string(jsonKindName(value.kind)));
        ok = false;
      } else {
        out.mipmaps = value.boolean;
      }
    } else if (key == "wrap") {
      ok &= readWrap(value, p, file, out, diags);
    } else {
      diags.error(file, p, "unknown sampler field '" + key + "' (fields: filter, mipmaps, wrap)");
      ok = false;
    }
  }
  return ok;
}

}  // namespace

bool readSamplerFields(const JsonValue& node, const std::string& pointer, bool isTexture,
                       const std::string& file, TextureSampling& out, DiagnosticList& diags) {
  bool ok = true;
  for (const char* key : {"sampler", "color_space"}) {
    const JsonValue* v = node.find(key);
    if (!v) continue;
    const std::string p = jsonPointerAppend(pointer, key);
    if (!isTexture) {
      diags.error(file, p, "'" + std::string(key) + "' applies only to a texture2d parameter");
      ok = false;
    } else if (std::string_view(key) == "sampler") {
      ok &= readSampler(*v, p, file, out, diags);
    } else {
      ok &= readChoice(*v, p, file, "linear or srgb", parseColorSpace, out.colorSpace, diags);
    }
  }
  return ok;
}

}  // namespace fenyx
