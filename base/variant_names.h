// How a variant of a material with static parameters is named, written once for the compiler
// (which names the variant's files and layout after it) and the layout reader (which checks a
// layout's "variant" and finds the files it names): the key that `--variant`, the variants index
// and the layout say, and the stem of the variant's own files.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace fenyx {

// Each static parameter's name and its value's text ("true", "false" or an enum value's name), in
// the graph's (document) order.
using StaticValues = std::vector<std::pair<std::string, std::string>>;

// "quality=high,use_normal_map=true"; "" without static parameters.
std::string variantKey(const StaticValues& values);

// "NAME.quality-high.use_normal_map-true"; NAME alone without static parameters.
std::string variantStem(const std::string& material, const StaticValues& values);

}  // namespace fenyx
