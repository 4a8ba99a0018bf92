// fenyx/embedded.h: the types of the code that `fenyx_add_materials(... EMBED)` generates.
//
// For each material NAME, fenyx-embed writes NAME.h and NAME.cpp into the build tree. NAME.h
// declares, in namespace fenyx::materials::NAME (or the NAMESPACE given to fenyx_add_materials):
//
//   - one struct per uniform block of NAME.layout.json (FenyxFrame, FenyxLights, FenyxMaterial),
//     its members at exactly the layout's offsets, checked by static_assert(offsetof(...) == ...)
//     and static_assert(sizeof(...) == size). Fill one with ordinary assignments and copy it into
//     the GPU buffer as it is:
//         fenyx::materials::red::FenyxMaterial m;
//         m.diffuseColor = {0.8f, 0.1f, 0.1f, 1.0f};
//         std::memcpy(mappedBuffer, &m, sizeof m);
//     Member types: float -> float, float2/3/4 -> std::array<float, 2/3/4>, float4x4 ->
//     std::array<float, 16> (row-major: element 4 * row + column), float3x3 -> std::array<float, 12>
//     (row-major, each row 16 bytes: element 4 * row + column, 4 * row + 3 unused), uint -> uint32_t; arrays
//     -> std::array of elements 16 bytes apart (fenyx::embed::Padded where a type is smaller); gaps are
//     explicit `_pad_OFFSET` members. Each struct also has static constexpr kName, kSet, kBinding, kSize and
//     kBlock (a fenyx::embed::Block describing it).
//   - the SPIR-V of the four stages as uint32_t arrays (glslVertexSpirv, glslFragmentSpirv,
//     hlslVertexSpirv, hlslFragmentSpirv; std::size() gives the word count; only the languages
//     compiled: with fenyx_add_materials(SHADER_TARGETS glsl) there are no hlsl arrays, and
//     material.hlslVertex / hlslFragment are {nullptr, 0, entry point}), the entry points
//     (vertexEntryPoint, fragmentEntryPoint), the layout text (layoutJson), the textures
//     (namespace textures: one fenyx::embed::Texture per texture parameter) and `material`, a
//     fenyx::embed::Material that ties it all together for generic code.
//
// A material with static parameters (docs/formats.md, "Static switches and variants") has all of
// that once per variant, in ns::NAME::VALUES (ns::NAME::use_normal_map_true_quality_high, with
// `variantKey` beside `name`), and in ns::NAME the table `variants` (fenyx::embed::Variant, in
// NAME.variants.json's order), `variantCount`, `defaultVariantKey` and findVariant(key):
//     const fenyx::embed::Material* m =
//     fenyx::materials::brick::findVariant("use_normal_map=true,quality=high");
//
// Generated code needs only this header and the C++17 standard library; link nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace fenyx::embed {

// Int..Bool4: 32-bit values each; a bool is stored as a uint 1 or 0, as std140 and cbuffers do.
enum class Type : std::uint8_t {
  Float,
  Float2,
  Float3,
  Float4,
  Float4x4,
  Uint,
  Int,
  Int2,
  Int3,
  Int4,
  Uint2,
  Uint3,
  Uint4,
  Bool,
  Bool2,
  Bool3,
  Bool4,
  Float3x3
};

// Values of one element: 1 to 4, 9 for a Float3x3, 16 for a Float4x4.
constexpr std::uint32_t componentCount(Type t) {
  switch (t) {
    case Type::Float4x4:
      return 16;
    case Type::Float2:
    case Type::Int2:
    case Type::Uint2:
    case Type::Bool2:
      return 2;
    case Type::Float3:
    case Type::Int3:
    case Type::Uint3:
    case Type::Bool3:
      return 3;
    case Type::Float4:
    case Type::Int4:
    case Type::Uint4:
    case Type::Bool4:
      return 4;
    case Type::Float3x3:
      return 9;
    default:
      return 1;
  }
}

// Whether the element's values are signed 32-bit integers, unsigned ones (bools too), or floats.
constexpr bool isSignedInteger(Type t) {
  return t == Type::Int || t == Type::Int2 || t == Type::Int3 || t == Type::Int4;
}
constexpr bool isUnsignedInteger(Type t) {
  return t == Type::Uint || t == Type::Uint2 || t == Type::Uint3 || t == Type::Uint4 || t == Type::Bool ||
         t == Type::Bool2 || t == Type::Bool3 || t == Type::Bool4;
}

// An array element followed by padding up to the array's stride (e.g. a float 16 bytes apart).
template <class T, std::size_t PadBytes>
struct Padded {
  T value{};
  unsigned char pad_[PadBytes]{};

  Padded() = default;
  Padded(const T& v) : value(v) {}  // NOLINT: implicit, so that `array[i] = v` reads naturally
  Padded& operator=(const T& v) {
    value = v;
    return *this;
  }
  operator T&() { return value; }
  operator const T&() const { return value; }
};

struct Member {
  const char* name;    // the layout's name (a parameter's name for FenyxMaterial)
  const char* symbol;  // the identifier in the shaders
  Type type;
  std::uint32_t offset, size;
  std::uint32_t arraySize, arrayStride;  // 0, 0: not an array
  bool rowMajor;                         // float3x3, float4x4
};

struct Block {
  const char* name;
  std::uint32_t set, binding, size;
  bool vertex, fragment;  // the stages that read it
  const Member* members;
  std::size_t memberCount;
};

// The sampler to create for a texture (docs/formats.md, "Texture sampling"), so an engine samples
// as fenyx's renderers do. Filter: Vulkan VK_FILTER_NEAREST/LINEAR for min and mag, D3D POINT/LINEAR.
// Wrap: VK_SAMPLER_ADDRESS_MODE_REPEAT / CLAMP_TO_EDGE / MIRRORED_REPEAT, D3D WRAP / CLAMP / MIRROR.
// mipmaps: upload the full chain (2x2 box filter, see the docs) and use mipmapMode LINEAR with
// maxLod = VK_LOD_CLAMP_NONE; without it, level 0 only (maxLod 0). srgb: create the image view with
// VK_FORMAT_R8G8B8A8_SRGB (DXGI_FORMAT_R8G8B8A8_UNORM_SRGB) so texels are decoded before filtering.
enum class Filter : std::uint8_t { Linear, Nearest };
enum class Wrap : std::uint8_t { Repeat, Clamp, Mirror };

struct Texture {
  const char* name;            // the parameter's name
  std::uint32_t set, binding;  // the sampled image
  std::uint32_t samplerBinding;
  bool fragment;            // false when the optimizer removed every use
  const char* defaultPath;  // the graph's default PNG, absolute, as resolved at build time ("" if none)
  Filter filter = Filter::Linear;
  Wrap wrapU = Wrap::Repeat, wrapV = Wrap::Repeat;
  bool mipmaps = false;
  bool srgb = false;  // colour space srgb (false: linear, texels read as they are)
};

// The material's render state (docs/formats.md, "Render state"): how to build its pipeline.
enum class BlendMode { Opaque, Masked, Blend, Additive };
enum class CullMode { None, Back, Front };  // front faces are counter-clockwise
enum class BlendFactor { Zero, One, SrcAlpha, OneMinusSrcAlpha };
struct RenderState {
  BlendMode blend;
  bool premultiplied;
  float alphaCutoff;  // Masked: the fragment shader discards below it
  CullMode cull;
  bool doubleSided;
  bool depthTest;  // compare LESS
  bool depthWrite;
  bool blendEnable;  // Blend and Additive: result = src * source + dst * destination, op add
  BlendFactor srcColor, dstColor, srcAlpha, dstAlpha;
};

struct VertexInput {
  const char* name;  // position, normal, uv, tangent, color, uv1
  std::uint32_t location;
  Type type;
  const char* semantic;  // HLSL
};

struct Spirv {
  const std::uint32_t* words;
  std::size_t wordCount;
  const char* entryPoint;
};

struct Material {
  const char* name;
  Spirv glslVertex, glslFragment, hlslVertex, hlslFragment;
  const Block* blocks;
  std::size_t blockCount;
  const Texture* textures;
  std::size_t textureCount;
  const VertexInput* vertexInputs;
  std::size_t vertexInputCount;
  const char* layoutJson;  // NAME.layout.json as fenyx compile wrote it
};

// One variant of a material with static parameters (fenyx_add_materials of a graph with
// `"static": true`: NAME.h then has ns::NAME::variants and ns::NAME::findVariant, and each variant's
// constants in a namespace of their own). `key` names its values, NAME=VALUE for each static
// parameter in the graph's order, joined by commas: "use_normal_map=true,quality=high".
struct Variant {
  const char* key;
  const Material* material;
};

// The material of the variant whose key is `key`, or nullptr when none is.
inline const Material* findVariant(const Variant* variants, std::size_t count, std::string_view key) {
  for (std::size_t i = 0; i < count; ++i)
    if (key == variants[i].key) return variants[i].material;
  return nullptr;
}

// Reads the members of a block back out of its bytes, keyed "Block.member": the form that
// fenyx::vk::DrawRequest::uniforms takes, so a struct filled by assignment feeds fenyx's own
// Vulkan runtime exactly as its bytes would feed a GPU buffer.
inline std::map<std::string, std::vector<double>> uniformValues(const Block& block, const void* bytes,
                                                                std::size_t size) {
  std::map<std::string, std::vector<double>> out;
  const unsigned char* base = static_cast<const unsigned char*>(bytes);
  for (std::size_t i = 0; i < block.memberCount; ++i) {
    const Member& m = block.members[i];
    const std::uint32_t elements = m.arraySize ? m.arraySize : 1;
    const std::uint32_t n = componentCount(m.type);
    std::vector<double>& values = out[std::string(block.name) + "." + m.name];
    for (std::uint32_t e = 0; e < elements; ++e) {
      for (std::uint32_t k = 0; k < n; ++k) {
        std::uint32_t at = m.offset + e * m.arrayStride;
        if (m.type == Type::Float4x4 || m.type == Type::Float3x3) {  // values row by row
          const std::uint32_t side = m.type == Type::Float4x4 ? 4 : 3;
          at += m.rowMajor ? 16 * (k / side) + 4 * (k % side) : 16 * (k % side) + 4 * (k / side);
        } else {
          at += 4 * k;
        }
        if (std::size_t(at) + 4 > size) return out;
        if (isUnsignedInteger(m.type)) {
          std::uint32_t u;
          std::memcpy(&u, base + at, 4);
          values.push_back(double(u));
        } else if (isSignedInteger(m.type)) {
          std::int32_t v;
          std::memcpy(&v, base + at, 4);
          values.push_back(double(v));
        } else {
          float f;
          std::memcpy(&f, base + at, 4);
          values.push_back(double(f));
        }
      }
    }
  }
  return out;
}

// The same for a generated block struct (anything with a static kBlock).
template <class BlockStruct>
std::map<std::string, std::vector<double>> uniformValues(const BlockStruct& s) {
  return uniformValues(BlockStruct::kBlock, &s, sizeof s);
}

}  // namespace fenyx::embed
