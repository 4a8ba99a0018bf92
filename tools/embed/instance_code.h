// fenyx-embed --instance: C++ constants of a material instance (NAME.instance.json, docs/formats.md
// "Material instances"): its material block's bytes, ready to copy into the base's FenyxMaterial
// buffer, beside the base's own generated header (its SPIR-V and block structs).
#pragma once

#include <string>

namespace fenyx::embed {

struct InstanceCode {
  std::string header, source;
};

// `text` is NAME.instance.json; `ns` the namespace (the instance's constants are in ns::NAME);
// `headerName` what the source includes. Throws std::runtime_error naming the field at fault.
InstanceCode instanceCode(const std::string& text, const std::string& ns, const std::string& headerName);

}  // namespace fenyx::embed
