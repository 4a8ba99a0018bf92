// Internal to gltf.cpp: glTF accessors read only after every byte they name has been checked to
// lie inside their buffer view and buffer (tinygltf parses the numbers but checks none of this).
// A count or offset in the JSON is never trusted before it is compared with the real byte sizes.
#pragma once

#include <tiny_gltf.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace fenyx::gltfio {

// What an attribute may be: glTF 2.0's table of attribute types and component types.
struct AccessorRule {
  const char* name;                      // POSITION, NORMAL, ... or "indices", for messages
  int type;                              // TINYGLTF_TYPE_SCALAR, _VEC2, _VEC3, _VEC4
  int altType = -1;                      // a second allowed type (COLOR_0: VEC3 or VEC4), -1 for none
  bool allowFloat = true;                // float components
  bool allowNormalizedUnsigned = false;  // normalized unsigned byte and short (uv, colour)
  bool indices = false;                  // unsigned byte, short or int, not normalized
};

// A checked accessor: element i starts at data + i * stride, all count elements inside the buffer.
struct AccessorView {
  const unsigned char* data = nullptr;
  size_t count = 0, stride = 0;
  int componentType = 0, components = 0;
  bool normalized = false;
  // Component c of element i; normalized unsigned integers mapped to [0, 1] as glTF says
  // (c / 255, c / 65535), indices as they are.
  double get(size_t i, int c) const;
};

// Checks accessor `index` against `rule` and the file's buffers; "" and `out` set on success,
// else the message (naming the accessor, the rule's attribute and what is wrong). Float
// accessors are also checked to hold only finite values.
std::string checkAccessor(const tinygltf::Model& model, int index, const AccessorRule& rule,
                          AccessorView& out);

}  // namespace fenyx::gltfio
