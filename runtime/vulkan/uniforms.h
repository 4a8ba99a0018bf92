// Uniform buffer contents built from the layout alone: each block is `size` zero bytes, and every
// "Block.member" value the caller gives is written at the member's offset (and array stride, and
// matrix layout). Pure CPU code, so it is tested without a device.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "binding_plan.h"

namespace fenyx::vk {

using UniformValues = std::map<std::string, std::vector<double>>;

// (*blocks)[i] holds the bytes of layout.uniformBlocks[i]. A key that matches no member, more values
// than a member takes, a non-integer or negative value for a uint, or a finite value outside the
// float range is an error naming the member; missing values stay zero.
bool fillUniformBlocks(const MaterialPlan& layout, const UniformValues& values,
                       std::vector<std::vector<uint8_t>>* blocks, std::string* error);
// The same for any list of blocks (a post-process layout's); (*blocks)[i] holds uniformBlocks[i].
bool fillUniformBlocks(const std::vector<UniformBlock>& uniformBlocks, const UniformValues& values,
                       std::vector<std::vector<uint8_t>>* blocks, std::string* error);

}  // namespace fenyx::vk
