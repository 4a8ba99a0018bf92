// Uniform buffer contents for the Vulkan (and OpenGL) renderers, built from the layout alone by the
// one packer (layout/uniform_bytes.h). Pure CPU code, so it is tested without a device.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "binding_plan.h"
#include "layout/uniform_bytes.h"

namespace fenyx::vk {

using fenyx::UniformValues;

// (*blocks)[i] holds the bytes of layout.uniformBlocks[i]; errors as packUniformBlocks's.
bool fillUniformBlocks(const MaterialPlan& layout, const UniformValues& values,
                       std::vector<std::vector<uint8_t>>* blocks, std::string* error);
// The same for any list of blocks (a post-process layout's); (*blocks)[i] holds uniformBlocks[i].
bool fillUniformBlocks(const std::vector<UniformBlock>& uniformBlocks, const UniformValues& values,
                       std::vector<std::vector<uint8_t>>* blocks, std::string* error);

}  // namespace fenyx::vk
