#include "base/variant_names.h"

namespace fenyx {

std::string variantKey(const StaticValues& values) {
  std::string key;
  for (const auto& [name, value] : values) key += (key.empty() ? "" : ",") + name + "=" + value;
  return key;
}

std::string variantStem(const std::string& material, const StaticValues& values) {
  std::string stem = material;
  for (const auto& [name, value] : values) stem += "." + name + "-" + value;
  return stem;
}

}  // namespace fenyx
