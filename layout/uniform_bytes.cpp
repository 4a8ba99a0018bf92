#include "layout/uniform_bytes.h"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace fenyx {

namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

// Byte position of value k of one element, relative to the element's start. Values of a matrix
// come in row-major order (k = n*row + column) whatever the memory layout; each row or column of
// the layout takes 16 bytes, a float3x3's too.
uint32_t componentOffset(const PackedMember& member, uint32_t k) {
  const uint32_t n = uint32_t(matrixSize(member.type));
  if (n == 0) return 4 * k;
  uint32_t row = k / n, column = k % n;
  return member.rowMajor ? 16 * row + 4 * column : 16 * column + 4 * row;
}

bool encode(const PackedMember& member, const std::string& key, double value, uint8_t bytes[4],
            std::string* error) {
  const Scalar scalar = scalarOf(member.type);
  if (scalar == Scalar::Uint || scalar == Scalar::Int || scalar == Scalar::Bool) {
    // A bool is stored as a 32-bit 1 or 0 (std140 and cbuffers give it 4 bytes), an int in two's
    // complement.
    const double low = scalar == Scalar::Int ? double(INT32_MIN) : 0.0;
    const double high = scalar == Scalar::Int    ? double(INT32_MAX)
                        : scalar == Scalar::Bool ? 1.0
                                                 : double(UINT32_MAX);
    if (!(value >= low && value <= high && value == std::floor(value))) {
      *error = "uniform '" + key + "' is a" + (scalar == Scalar::Int ? "n " : " ") +
               std::string(scalarName(scalar)) + " and cannot hold " + number(value);
      return false;
    }
    const uint32_t u = scalar == Scalar::Int ? static_cast<uint32_t>(static_cast<int32_t>(value))
                                             : static_cast<uint32_t>(value);
    std::memcpy(bytes, &u, 4);
    return true;
  }
  // Converting a finite double beyond FLT_MAX to float is undefined behaviour, not infinity.
  if (std::isfinite(value) && std::fabs(value) > double(FLT_MAX)) {
    *error = "uniform '" + key + "' value " + number(value) + " is outside the float range";
    return false;
  }
  float f = static_cast<float>(value);
  std::memcpy(bytes, &f, 4);
  return true;
}

}  // namespace

static std::string memberPointer(size_t block, size_t member) {
  return "/uniform_blocks/" + std::to_string(block) + "/members/" + std::to_string(member);
}

PackedBlock packedBlock(const UniformBlock& b, size_t index) {
  PackedBlock block{b.name, b.size, {}};
  for (size_t j = 0; j < b.members.size(); ++j) {
    const BlockMember& m = b.members[j];
    block.members.push_back({m.name, memberPointer(index, j), m.type, m.offset, m.arraySize, m.arrayStride,
                             isMatrix(m.type) && m.rowMajor});
  }
  return block;
}

std::vector<PackedBlock> packedBlocks(const Layout& layout) {
  std::vector<PackedBlock> blocks;
  for (size_t i = 0; i < layout.blocks.size(); ++i) blocks.push_back(packedBlock(layout.blocks[i], i));
  return blocks;
}

std::vector<double> parameterUniformValues(Type type, const std::array<double, kMaxValueComponents>& v) {
  const int n = matrixSize(type);
  if (n == 0) return std::vector<double>(v.begin(), v.begin() + widthOf(type));
  std::vector<double> rows;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) rows.push_back(v[size_t(c * n + r)]);
  return rows;
}

bool packUniformBlocks(const std::vector<PackedBlock>& uniformBlocks, const UniformValues& values,
                       std::vector<std::vector<uint8_t>>* blocks, std::string* error) {
  std::map<std::string, std::pair<size_t, const PackedMember*>> members;
  std::vector<std::vector<uint8_t>> result(uniformBlocks.size());
  for (size_t b = 0; b < uniformBlocks.size(); ++b) {
    const PackedBlock& block = uniformBlocks[b];
    result[b].assign(block.size, 0);
    for (const PackedMember& member : block.members) members[block.name + "." + member.name] = {b, &member};
  }
  for (const auto& [key, data] : values) {
    auto it = members.find(key);
    if (it == members.end()) {
      *error = "uniform '" + key + "' matches no member of the layout (expected \"Block.member\")";
      return false;
    }
    const PackedMember& member = *it->second.second;
    const uint32_t perElement = uint32_t(memberComponents(member.type));
    const size_t capacity = size_t(member.elements()) * perElement;
    if (data.size() > capacity) {
      *error = "uniform '" + key + "' has " + std::to_string(data.size()) + " values, member " +
               member.pointer + " takes at most " + std::to_string(capacity);
      return false;
    }
    std::vector<uint8_t>& bytes = result[it->second.first];
    for (size_t i = 0; i < data.size(); ++i) {
      uint32_t element = static_cast<uint32_t>(i / perElement), k = static_cast<uint32_t>(i % perElement);
      // readLayoutJson checked that offset + footprint fits in the block.
      size_t at = size_t(member.offset) + size_t(element) * member.arrayStride + componentOffset(member, k);
      if (!encode(member, key, data[i], &bytes[at], error)) return false;
    }
  }
  *blocks = std::move(result);
  return true;
}

}  // namespace fenyx
