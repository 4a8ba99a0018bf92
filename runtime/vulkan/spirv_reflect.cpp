#include "spirv_reflect.h"

#include <map>

namespace fenyx::vk {

namespace {

constexpr uint32_t kMagic = 0x07230203;
constexpr uint32_t kHeaderWords = 5;
// Opcodes, decorations and enumerants from the SPIR-V specification.
constexpr uint32_t kOpEntryPoint = 15, kOpExecutionMode = 16, kOpDecorate = 71, kOpVariable = 59;
constexpr uint32_t kExecutionModeLocalSize = 17;
constexpr uint32_t kDecorationLocation = 30;
constexpr uint32_t kStorageClassInput = 1;
constexpr uint32_t kExecutionModelVertex = 0, kExecutionModelTessControl = 1,
                   kExecutionModelTessEvaluation = 2, kExecutionModelGeometry = 3,
                   kExecutionModelFragment = 4, kExecutionModelCompute = 5;

// A literal string starting at words[0]: its text and how many words it takes.
std::string literalString(const uint32_t* words, size_t available, size_t* used) {
  std::string text;
  for (size_t w = 0; w < available; ++w) {
    for (int b = 0; b < 4; ++b) {
      char c = static_cast<char>((words[w] >> (8 * b)) & 0xff);
      if (c == '\0') {
        *used = w + 1;
        return text;
      }
      text += c;
    }
  }
  *used = available;
  return text;
}

}  // namespace

bool reflectEntryPoint(const std::vector<uint32_t>& code, Stage stage, const std::string& name,
                       SpirvEntryPoint* out, std::string* error) {
  const char* stageName = stage == Stage::Vertex           ? "vertex"
                          : stage == Stage::Geometry       ? "geometry"
                          : stage == Stage::Compute        ? "compute"
                          : stage == Stage::TessControl    ? "tessellation control"
                          : stage == Stage::TessEvaluation ? "tessellation evaluation"
                                                           : "fragment";
  if (code.size() < kHeaderWords || code[0] != kMagic) {
    *error = std::string(stageName) + " shader is not SPIR-V (no magic number)";
    return false;
  }
  const uint32_t model = stage == Stage::Vertex           ? kExecutionModelVertex
                         : stage == Stage::Geometry       ? kExecutionModelGeometry
                         : stage == Stage::Compute        ? kExecutionModelCompute
                         : stage == Stage::TessControl    ? kExecutionModelTessControl
                         : stage == Stage::TessEvaluation ? kExecutionModelTessEvaluation
                                                          : kExecutionModelFragment;
  bool found = false;
  uint32_t entryId = 0;
  std::vector<uint32_t> interface;
  std::map<uint32_t, std::array<uint32_t, 3>> localSizes;  // entry point id -> LocalSize
  std::map<uint32_t, uint32_t> locations;                  // id -> Location
  std::set<uint32_t> inputs;                               // ids of Input variables
  for (size_t at = kHeaderWords; at < code.size();) {
    uint32_t count = code[at] >> 16, opcode = code[at] & 0xffff;
    if (count == 0 || at + count > code.size()) {
      *error =
          std::string(stageName) + " shader SPIR-V is truncated or malformed at word " + std::to_string(at);
      return false;
    }
    const uint32_t* operands = &code[at + 1];
    size_t operandCount = count - 1;
    if (opcode == kOpEntryPoint && operandCount >= 3 && operands[0] == model && !found) {
      size_t used = 0;
      if (literalString(operands + 2, operandCount - 2, &used) == name) {
        found = true;
        entryId = operands[1];
        interface.assign(operands + 2 + used, operands + operandCount);
      }
    } else if (opcode == kOpExecutionMode && operandCount >= 5 && operands[1] == kExecutionModeLocalSize) {
      localSizes[operands[0]] = {operands[2], operands[3], operands[4]};
    } else if (opcode == kOpDecorate && operandCount >= 3 && operands[1] == kDecorationLocation) {
      locations[operands[0]] = operands[2];
    } else if (opcode == kOpVariable && operandCount >= 3 && operands[2] == kStorageClassInput) {
      inputs.insert(operands[1]);
    }
    at += count;
  }
  if (!found) {
    *error = std::string(stageName) + " shader has no " + stageName + " entry point named '" + name + "'";
    return false;
  }
  out->inputLocations.clear();
  auto localSize = localSizes.find(entryId);
  out->localSize = localSize != localSizes.end() ? localSize->second : std::array<uint32_t, 3>{0, 0, 0};
  for (uint32_t id : interface) {
    auto location = locations.find(id);
    if (inputs.count(id) && location != locations.end()) out->inputLocations.insert(location->second);
  }
  return true;
}

}  // namespace fenyx::vk
