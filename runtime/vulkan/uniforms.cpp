#include "uniforms.h"

namespace fenyx::vk {

bool fillUniformBlocks(const MaterialPlan& layout, const UniformValues& values,
                       std::vector<std::vector<uint8_t>>* blocks, std::string* error) {
  return fillUniformBlocks(layout.uniformBlocks, values, blocks, error);
}

bool fillUniformBlocks(const std::vector<UniformBlock>& uniformBlocks, const UniformValues& values,
                       std::vector<std::vector<uint8_t>>* blocks, std::string* error) {
  const std::vector<PackedBlock> packed(uniformBlocks.begin(), uniformBlocks.end());
  return packUniformBlocks(packed, values, blocks, error);
}

}  // namespace fenyx::vk
