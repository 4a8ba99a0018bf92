// Uniform block bytes from a layout alone: each block is `size` zero bytes, and every
// "Block.member" value the caller gives is written at the member's offset (and array stride, and
// matrix layout). The one packer: the Vulkan and OpenGL runtimes, the WebGL export and the
// compiler's material instances (NAME.instance.json) all fill blocks with it.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "base/types.h"
#include "layout/model.h"

namespace fenyx {

// Where one member's values go.
struct PackedMember {
  std::string name;
  std::string pointer;  // JSON pointer of the member in layout.json, for error messages
  Type type = Type::Float;
  uint32_t offset = 0;
  uint32_t arraySize = 0;  // 0: not an array
  uint32_t arrayStride = 0;
  bool rowMajor = false;  // a matrix: row r at offset + 16*r (else column c at offset + 16*c)
  uint32_t elements() const { return arraySize ? arraySize : 1; }
};

struct PackedBlock {
  std::string name;
  uint32_t size = 0;
  std::vector<PackedMember> members;
};

// The blocks of `layout` as the packer takes them, pointers "/uniform_blocks/i/members/j".
std::vector<PackedBlock> packedBlocks(const Layout& layout);
PackedBlock packedBlock(const UniformBlock& block, size_t index);

using UniformValues = std::map<std::string, std::vector<double>>;

// (*blocks)[i] holds the bytes of uniformBlocks[i]. A key that matches no member, more values than
// a member takes, a non-integer or negative value for a uint, or a finite value outside the float
// range is an error naming the member; missing values stay zero.
bool packUniformBlocks(const std::vector<PackedBlock>& uniformBlocks, const UniformValues& values,
                       std::vector<std::vector<uint8_t>>* blocks, std::string* error);

// A parameter's value as the packer takes it: a vector's components; a matrix row by row (the
// documents hold its columns one after another).
std::vector<double> parameterUniformValues(Type type, const std::array<double, kMaxValueComponents>& v);

}  // namespace fenyx
