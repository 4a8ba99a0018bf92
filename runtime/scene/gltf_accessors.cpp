#include "scene/gltf_accessors.h"

#include <cmath>
#include <cstring>

namespace fenyx::gltfio {
namespace {

int componentsOf(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    default:
      return 0;  // matrices are never a vertex attribute fenyx reads
  }
}

const char* typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "an unknown type";
  }
}

size_t componentBytes(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      return 8;
    default:
      return 0;
  }
}

std::string componentName(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return "byte";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return "unsigned byte";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return "short";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return "unsigned short";
    case TINYGLTF_COMPONENT_TYPE_INT:
      return "int";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return "unsigned int";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return "float";
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      return "double";
    default:
      return std::to_string(componentType);
  }
}

std::string allowedTypes(const AccessorRule& rule) {
  std::string s = typeName(rule.type);
  if (rule.altType >= 0) s += std::string(" or ") + typeName(rule.altType);
  return s;
}

std::string allowedComponents(const AccessorRule& rule) {
  if (rule.indices) return "unsigned byte, unsigned short or unsigned int";
  if (rule.allowNormalizedUnsigned) return "float, or normalized unsigned byte or unsigned short";
  return "float";
}

bool componentAllowed(const AccessorRule& rule, int componentType, bool normalized) {
  if (rule.indices)
    return !normalized && (componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                           componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                           componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  if (componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) return rule.allowFloat;
  if (componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
      componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
    return rule.allowNormalizedUnsigned && normalized;
  return false;
}

}  // namespace

double AccessorView::get(size_t i, int c) const {
  const unsigned char* p = data + i * stride + size_t(c) * componentBytes(componentType);
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? double(*p) / 255.0 : double(*p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? double(v) / 65535.0 : double(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return double(v);
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return double(v);
    }
  }
}

std::string checkAccessor(const tinygltf::Model& model, int index, const AccessorRule& rule,
                          AccessorView& out) {
  const std::string name = std::string(rule.name);
  if (index < 0 || size_t(index) >= model.accessors.size())
    return name + " names accessor " + std::to_string(index) + ", but the file has " +
           std::to_string(model.accessors.size()) + " accessors";
  const tinygltf::Accessor& a = model.accessors[size_t(index)];
  const std::string what = "accessor " + std::to_string(index) + " (" + name + ")";
  if (a.sparse.isSparse) return what + " is sparse, and sparse accessors are not supported";
  if (a.type != rule.type && (rule.altType < 0 || a.type != rule.altType))
    return what + " has type " + typeName(a.type) + ", expected " + allowedTypes(rule);
  if (!componentAllowed(rule, a.componentType, a.normalized))
    return what + " has " + (a.normalized ? "normalized " : "") + componentName(a.componentType) +
           " components, expected " + allowedComponents(rule);
  if (a.bufferView < 0 || size_t(a.bufferView) >= model.bufferViews.size())
    return what + " has no buffer view (buffer view " + std::to_string(a.bufferView) + " of " +
           std::to_string(model.bufferViews.size()) + ")";
  const tinygltf::BufferView& view = model.bufferViews[size_t(a.bufferView)];
  const std::string viewName = "buffer view " + std::to_string(a.bufferView);
  if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
    return viewName + " names buffer " + std::to_string(view.buffer) + ", but the file has " +
           std::to_string(model.buffers.size()) + " buffers";
  const size_t bufferBytes = model.buffers[size_t(view.buffer)].data.size();
  if (view.byteOffset > bufferBytes || view.byteLength > bufferBytes - view.byteOffset)
    return viewName + " (bytes " + std::to_string(view.byteOffset) + " to " +
           std::to_string(uint64_t(view.byteOffset) + uint64_t(view.byteLength)) + ") lies outside buffer " +
           std::to_string(view.buffer) + " (" + std::to_string(bufferBytes) + " bytes)";

  const int components = componentsOf(a.type);
  const size_t elementBytes = size_t(components) * componentBytes(a.componentType);
  const size_t stride = view.byteStride ? view.byteStride : elementBytes;
  if (stride < elementBytes)
    return what + ": byteStride " + std::to_string(stride) + " of " + viewName + " is smaller than its " +
           std::to_string(elementBytes) + "-byte elements";
  // Every element inside the view, without forming a product from the untrusted count first.
  if (a.count > 0) {
    const size_t available = a.byteOffset <= view.byteLength ? view.byteLength - a.byteOffset : 0;
    if (a.byteOffset > view.byteLength || elementBytes > available ||
        (a.count - 1) > (available - elementBytes) / stride)
      return what + " (" + std::to_string(a.count) + " elements from byte " + std::to_string(a.byteOffset) +
             ") reaches past the end of " + viewName + " (" + std::to_string(view.byteLength) + " bytes)";
  }

  AccessorView v;
  v.data = model.buffers[size_t(view.buffer)].data.data() + view.byteOffset + a.byteOffset;
  v.count = a.count;
  v.stride = stride;
  v.componentType = a.componentType;
  v.components = components;
  v.normalized = a.normalized;
  if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
    for (size_t i = 0; i < v.count; ++i)
      for (int c = 0; c < components; ++c)
        if (!std::isfinite(v.get(i, c)))
          return what + " has a non-finite value in element " + std::to_string(i);
  }
  out = v;
  return "";
}

}  // namespace fenyx::gltfio
