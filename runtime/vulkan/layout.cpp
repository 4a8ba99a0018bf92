#include "layout.h"

#include <algorithm>
#include <cstddef>
#include <map>
#include <set>

#include "scene/mesh.h"

namespace fenyx::vk {

using Json = nlohmann::ordered_json;

uint32_t componentCount(MemberType type) {
  switch (type) {
    case MemberType::Float:
    case MemberType::Uint:
      return 1;
    case MemberType::Float2:
      return 2;
    case MemberType::Float3:
      return 3;
    case MemberType::Float4:
      return 4;
    case MemberType::Float4x4:
      return 16;
  }
  return 1;
}

uint32_t elementBytes(MemberType type) {
  return componentCount(type) * 4;
}

namespace {

// Reads one document, stopping at the first problem: the error names where it is.
class Reader {
 public:
  // A post-process's resources name the compute stage, a material's the vertex and fragment stages.
  explicit Reader(std::string* error, bool compute = false) : error_(error), compute_(compute) {}

  bool fail(const std::string& pointer, const std::string& message) {
    *error_ = "layout " + (pointer.empty() ? std::string("/") : pointer) + ": " + message;
    return false;
  }

  static std::string at(const std::string& pointer, const std::string& key) { return pointer + "/" + key; }
  static std::string at(const std::string& pointer, size_t index) {
    return pointer + "/" + std::to_string(index);
  }

  // An optional array field; absent means empty.
  bool array(const Json& object, const char* key, const std::string& pointer, const Json** out) {
    static const Json kEmpty = Json::array();
    auto it = object.find(key);
    if (it == object.end()) {
      *out = &kEmpty;
      return true;
    }
    if (!it->is_array()) return fail(at(pointer, key), "expected an array");
    *out = &*it;
    return true;
  }

  bool string(const Json& object, const char* key, const std::string& pointer, std::string* out,
              bool required = true) {
    auto it = object.find(key);
    if (it == object.end()) return required ? fail(at(pointer, key), "missing required string") : true;
    if (!it->is_string() || it->get_ref<const std::string&>().empty())
      return fail(at(pointer, key), "expected a non-empty string");
    *out = it->get<std::string>();
    return true;
  }

  bool integer(const Json& object, const char* key, const std::string& pointer, uint32_t* out,
               bool required = true) {
    auto it = object.find(key);
    if (it == object.end()) return required ? fail(at(pointer, key), "missing required integer") : true;
    // Parsed documents hold non-negative integers as unsigned, documents built in code as signed.
    bool fits = it->is_number_unsigned()  ? it->get<uint64_t>() <= UINT32_MAX
                : it->is_number_integer() ? it->get<int64_t>() >= 0 && it->get<int64_t>() <= UINT32_MAX
                                          : false;
    if (!fits) return fail(at(pointer, key), "expected a non-negative integer");
    *out = it->get<uint32_t>();
    return true;
  }

  // "stages": ["vertex", "fragment"] (or ["compute"]) -> StageBits; an empty array gives 0 (not bound).
  bool stages(const Json& object, const std::string& pointer, uint32_t* out) {
    auto it = object.find("stages");
    if (it == object.end() || !it->is_array())
      return fail(at(pointer, "stages"), "expected an array of stages");
    *out = 0;
    for (size_t i = 0; i < it->size(); ++i) {
      const Json& stage = (*it)[i];
      if (compute_ && stage == "compute")
        *out |= kStageCompute;
      else if (!compute_ && stage == "vertex")
        *out |= kStageVertex;
      else if (!compute_ && stage == "fragment")
        *out |= kStageFragment;
      else if (!compute_ && stage == "tessellation_control")
        *out |= kStageTessControl;
      else if (!compute_ && stage == "tessellation_evaluation")
        *out |= kStageTessEvaluation;
      else if (!compute_ && stage == "geometry")
        *out |= kStageGeometry;
      else
        return fail(at(at(pointer, "stages"), i),
                    compute_
                        ? "expected \"compute\""
                        : "expected \"vertex\", \"tessellation_control\", \"tessellation_evaluation\" or "
                          "\"fragment\"");
    }
    return true;
  }

  // Everything bound lives in set 0 at a binding no other bound entry uses.
  bool binding(const Json& object, const std::string& pointer, uint32_t stageBits, uint32_t* out) {
    uint32_t set = 0;
    if (!integer(object, "set", pointer, &set, false) || !integer(object, "binding", pointer, out))
      return false;
    if (stageBits == 0) return true;
    if (set != 0)
      return fail(at(pointer, "set"), "only descriptor set 0 is supported, got " + std::to_string(set));
    auto [it, inserted] = bindings_.emplace(*out, pointer);
    if (!inserted)
      return fail(at(pointer, "binding"),
                  "binding " + std::to_string(*out) + " is already used by " + it->second);
    return true;
  }

 private:
  std::string* error_;
  bool compute_;
  std::map<uint32_t, std::string> bindings_;
};

bool parseMemberType(const std::string& name, MemberType* out) {
  static const std::map<std::string, MemberType> kTypes = {
      {"float", MemberType::Float},   {"float2", MemberType::Float2},     {"float3", MemberType::Float3},
      {"float4", MemberType::Float4}, {"float4x4", MemberType::Float4x4}, {"uint", MemberType::Uint}};
  auto it = kTypes.find(name);
  if (it == kTypes.end()) return false;
  *out = it->second;
  return true;
}

bool parseStages(Reader& r, const Json& doc, MaterialLayout* out) {
  auto it = doc.find("stages");
  if (it == doc.end() || !it->is_array()) return r.fail("/stages", "expected an array of shader stages");
  bool haveVertex = false, haveFragment = false, haveGeometry = false, haveControl = false,
       haveEvaluation = false;
  for (size_t i = 0; i < it->size(); ++i) {
    const Json& stage = (*it)[i];
    std::string pointer = Reader::at("/stages", i), kind, entry;
    if (!stage.is_object()) return r.fail(pointer, "expected an object");
    if (!r.string(stage, "stage", pointer, &kind) || !r.string(stage, "entry_point", pointer, &entry))
      return false;
    bool* have = kind == "vertex"                    ? &haveVertex
                 : kind == "fragment"                ? &haveFragment
                 : kind == "geometry"                ? &haveGeometry
                 : kind == "tessellation_control"    ? &haveControl
                 : kind == "tessellation_evaluation" ? &haveEvaluation
                                                     : nullptr;
    if (!have)
      return r.fail(
          Reader::at(pointer, "stage"),
          "expected \"vertex\", \"tessellation_control\", \"tessellation_evaluation\", \"geometry\" "
          "or \"fragment\", got \"" +
              kind + "\"");
    if (*have) return r.fail(pointer, "a second " + kind + " stage");
    if (entry.empty()) return r.fail(Reader::at(pointer, "entry_point"), "expected an entry point name");
    *have = true;
    (kind == "vertex"                 ? out->vertexEntry
     : kind == "fragment"             ? out->fragmentEntry
     : kind == "geometry"             ? out->geometryEntry
     : kind == "tessellation_control" ? out->tessControlEntry
                                      : out->tessEvaluationEntry) = entry;
  }
  out->points = doc.contains("sprites");
  if (out->points && !haveGeometry) return r.fail("/sprites", "sprites need a geometry stage");
  if (haveControl != haveEvaluation)
    return r.fail("/stages", "a tessellation control stage needs a tessellation evaluation stage and back");
  if (!haveVertex) return r.fail("/stages", "no vertex stage");
  if (!haveFragment) return r.fail("/stages", "no fragment stage");
  return true;
}

// The mesh supplies fenyx::Vertex; an input binds one of its fields by name.
bool parseVertexInputs(Reader& r, const Json& doc, MaterialLayout* out) {
  struct Field {
    uint32_t offset, components;
    const char* type;
  };
  static const std::map<std::string, Field> kFields = {
      {"position", {offsetof(Vertex, position), 3, "float3"}},
      {"normal", {offsetof(Vertex, normal), 3, "float3"}},
      {"uv", {offsetof(Vertex, uv), 2, "float2"}}};
  const Json* inputs = nullptr;
  if (!r.array(doc, "vertex_inputs", "", &inputs)) return false;
  std::set<uint32_t> locations;
  std::set<std::string> names;
  for (size_t i = 0; i < inputs->size(); ++i) {
    const Json& input = (*inputs)[i];
    std::string pointer = Reader::at("/vertex_inputs", i), type;
    VertexInput v;
    if (!input.is_object()) return r.fail(pointer, "expected an object");
    if (!r.string(input, "name", pointer, &v.name) || !r.integer(input, "location", pointer, &v.location) ||
        !r.string(input, "type", pointer, &type))
      return false;
    auto field = kFields.find(v.name);
    if (field == kFields.end())
      return r.fail(Reader::at(pointer, "name"),
                    "unknown vertex input '" + v.name + "' (the mesh provides position, normal and uv)");
    if (type != field->second.type)
      return r.fail(Reader::at(pointer, "type"),
                    "vertex input '" + v.name + "' must be " + field->second.type + ", got " + type);
    if (!names.insert(v.name).second) return r.fail(pointer, "vertex input '" + v.name + "' appears twice");
    if (!locations.insert(v.location).second)
      return r.fail(Reader::at(pointer, "location"),
                    "location " + std::to_string(v.location) + " is used twice");
    v.offset = field->second.offset;
    v.components = field->second.components;
    out->vertexInputs.push_back(std::move(v));
  }
  return true;
}

bool parseMember(Reader& r, const Json& member, const std::string& pointer, const UniformBlock& block,
                 UniformMember* m) {
  std::string type;
  if (!member.is_object()) return r.fail(pointer, "expected an object");
  m->pointer = pointer;
  if (!r.string(member, "name", pointer, &m->name) || !r.string(member, "type", pointer, &type) ||
      !r.integer(member, "offset", pointer, &m->offset))
    return false;
  if (!parseMemberType(type, &m->type))
    return r.fail(Reader::at(pointer, "type"),
                  "unsupported member type '" + type + "' (float, float2, float3, float4, float4x4, uint)");
  if (m->offset % 4 != 0) return r.fail(Reader::at(pointer, "offset"), "offset is not a multiple of 4");
  if (member.contains("array_size")) {
    if (!r.integer(member, "array_size", pointer, &m->arraySize) ||
        !r.integer(member, "array_stride", pointer, &m->arrayStride))
      return false;
    if (m->arraySize == 0) return r.fail(Reader::at(pointer, "array_size"), "array_size must be at least 1");
    if (m->arrayStride < elementBytes(m->type) || m->arrayStride % 4 != 0)
      return r.fail(
          Reader::at(pointer, "array_stride"),
          "array_stride must be a multiple of 4 and at least " + std::to_string(elementBytes(m->type)));
  }
  if (m->type == MemberType::Float4x4) {
    // GLSL and HLSL both default to column-major packing.
    std::string layout = "column_major";
    if (!r.string(member, "matrix_layout", pointer, &layout, false)) return false;
    if (layout != "row_major" && layout != "column_major")
      return r.fail(Reader::at(pointer, "matrix_layout"), "expected \"row_major\" or \"column_major\"");
    m->rowMajor = layout == "row_major";
  }
  uint64_t footprint = uint64_t(m->elements() - 1) * m->arrayStride + elementBytes(m->type);
  uint32_t size = 0;
  if (member.contains("size")) {
    if (!r.integer(member, "size", pointer, &size)) return false;
    if (size < footprint)
      return r.fail(Reader::at(pointer, "size"), "size " + std::to_string(size) + " is smaller than the " +
                                                     std::to_string(footprint) + " bytes its type takes");
  }
  uint64_t end = uint64_t(m->offset) + std::max<uint64_t>(footprint, size);
  if (end > block.size)
    return r.fail(pointer, "member '" + m->name + "' ends at byte " + std::to_string(end) +
                               ", past the end of block '" + block.name + "' (" + std::to_string(block.size) +
                               " bytes)");
  return true;
}

bool parseUniformBlocks(Reader& r, const Json& doc, std::vector<UniformBlock>* out) {
  const Json* blocks = nullptr;
  if (!r.array(doc, "uniform_blocks", "", &blocks)) return false;
  std::set<std::string> blockNames;
  for (size_t i = 0; i < blocks->size(); ++i) {
    const Json& json = (*blocks)[i];
    std::string pointer = Reader::at("/uniform_blocks", i);
    UniformBlock block;
    if (!json.is_object()) return r.fail(pointer, "expected an object");
    if (!r.string(json, "name", pointer, &block.name) || !r.stages(json, pointer, &block.stages) ||
        !r.binding(json, pointer, block.stages, &block.binding) ||
        !r.integer(json, "size", pointer, &block.size))
      return false;
    if (block.size == 0) return r.fail(Reader::at(pointer, "size"), "a uniform block cannot be empty");
    if (!blockNames.insert(block.name).second)
      return r.fail(Reader::at(pointer, "name"), "uniform block '" + block.name + "' appears twice");
    const Json* members = nullptr;
    if (!r.array(json, "members", pointer, &members)) return false;
    std::set<std::string> memberNames;
    for (size_t j = 0; j < members->size(); ++j) {
      UniformMember member;
      std::string memberPointer = Reader::at(Reader::at(pointer, "members"), j);
      if (!parseMember(r, (*members)[j], memberPointer, block, &member)) return false;
      if (!memberNames.insert(member.name).second)
        return r.fail(Reader::at(memberPointer, "name"), "member '" + member.name + "' appears twice");
      block.members.push_back(std::move(member));
    }
    out->push_back(std::move(block));
  }
  return true;
}

bool parseTextures(Reader& r, const Json& doc, MaterialLayout* out) {
  const Json* textures = nullptr;
  if (!r.array(doc, "textures", "", &textures)) return false;
  std::set<std::string> names;
  for (size_t i = 0; i < textures->size(); ++i) {
    const Json& json = (*textures)[i];
    std::string pointer = Reader::at("/textures", i);
    TextureBinding texture;
    if (!json.is_object()) return r.fail(pointer, "expected an object");
    if (!r.string(json, "name", pointer, &texture.name) || !r.stages(json, pointer, &texture.stages) ||
        !r.binding(json, pointer, texture.stages, &texture.binding))
      return false;
    if (!names.insert(texture.name).second)
      return r.fail(Reader::at(pointer, "name"), "texture '" + texture.name + "' appears twice");
    out->textures.push_back(std::move(texture));
  }
  return true;
}

// Every sampler is linear + repeat (formats-v1 section 2); say so rather than silently ignore another.
bool parseSamplers(Reader& r, const Json& doc, MaterialLayout* out) {
  const Json* samplers = nullptr;
  if (!r.array(doc, "samplers", "", &samplers)) return false;
  for (size_t i = 0; i < samplers->size(); ++i) {
    const Json& json = (*samplers)[i];
    std::string pointer = Reader::at("/samplers", i), filter = "linear", address = "repeat", texture;
    SamplerBinding sampler;
    if (!json.is_object()) return r.fail(pointer, "expected an object");
    if (!r.string(json, "name", pointer, &sampler.name) || !r.stages(json, pointer, &sampler.stages) ||
        !r.binding(json, pointer, sampler.stages, &sampler.binding) ||
        !r.string(json, "filter", pointer, &filter, false) ||
        !r.string(json, "address_mode", pointer, &address, false) ||
        !r.string(json, "texture", pointer, &texture, false))
      return false;
    if (filter != "linear")
      return r.fail(Reader::at(pointer, "filter"), "unsupported filter '" + filter + "' (linear)");
    if (address != "repeat")
      return r.fail(Reader::at(pointer, "address_mode"),
                    "unsupported address mode '" + address + "' (repeat)");
    bool known = texture.empty();
    for (const TextureBinding& t : out->textures) known = known || t.name == texture;
    if (!known) return r.fail(Reader::at(pointer, "texture"), "no texture named '" + texture + "'");
    out->samplers.push_back(std::move(sampler));
  }
  return true;
}

}  // namespace

bool parseLayout(const Json& document, MaterialLayout* out, std::string* error) {
  Reader r(error);
  *out = MaterialLayout{};
  if (!document.is_object()) return r.fail("", "expected a JSON object");
  auto version = document.find("fenyx_layout");
  if (version == document.end() || *version != 1) return r.fail("/fenyx_layout", "expected the integer 1");
  // Said plainly: its compute stage would otherwise be reported as an unknown material stage.
  auto kind = document.find("kind");
  if (kind != document.end() && *kind == "post_process")
    return r.fail("/kind", "a post-process layout, not a material's (it belongs in DrawRequest::post)");
  return parseStages(r, document, out) && parseVertexInputs(r, document, out) &&
         parseUniformBlocks(r, document, &out->uniformBlocks) && parseTextures(r, document, out) &&
         parseSamplers(r, document, out);
}

namespace {

// "stages": exactly one compute stage, with the work group size the dispatch divides the image by.
bool parseComputeStage(Reader& r, const Json& doc, PostProcessLayout* out) {
  auto it = doc.find("stages");
  if (it == doc.end() || !it->is_array()) return r.fail("/stages", "expected an array of shader stages");
  if (it->size() != 1) return r.fail("/stages", "a post-process has exactly one stage, compute");
  const Json& stage = (*it)[0];
  const std::string pointer = "/stages/0";
  std::string kind;
  if (!stage.is_object()) return r.fail(pointer, "expected an object");
  if (!r.string(stage, "stage", pointer, &kind) ||
      !r.string(stage, "entry_point", pointer, &out->computeEntry))
    return false;
  if (kind != "compute")
    return r.fail(Reader::at(pointer, "stage"), "expected \"compute\", got \"" + kind + "\"");
  auto size = stage.find("local_size");
  const std::string sizePointer = Reader::at(pointer, "local_size");
  if (size == stage.end() || !size->is_array() || size->size() != 3)
    return r.fail(sizePointer, "expected an array of 3 positive integers");
  for (size_t i = 0; i < 3; ++i) {
    const Json& n = (*size)[i];
    bool positive = n.is_number_unsigned()  ? n.get<uint64_t>() >= 1 && n.get<uint64_t>() <= UINT32_MAX
                    : n.is_number_integer() ? n.get<int64_t>() >= 1 && n.get<int64_t>() <= UINT32_MAX
                                            : false;
    if (!positive) return r.fail(Reader::at(sizePointer, i), "expected a positive integer");
    out->localSize[i] = n.get<uint32_t>();
  }
  return true;
}

// The two storage images, by name: what each one is bound to is fixed by the renderer (source = the
// rendered image, target = the image read back), so the access each may have is fixed too.
bool parseStorageImages(Reader& r, const Json& doc, PostProcessLayout* out) {
  const Json* images = nullptr;
  if (!r.array(doc, "storage_images", "", &images)) return false;
  bool haveSource = false, haveTarget = false;
  for (size_t i = 0; i < images->size(); ++i) {
    const Json& json = (*images)[i];
    std::string pointer = Reader::at("/storage_images", i), format, access;
    StorageImageBinding image;
    if (!json.is_object()) return r.fail(pointer, "expected an object");
    if (!r.string(json, "name", pointer, &image.name)) return false;
    const bool source = image.name == "source";
    if (!source && image.name != "target")
      return r.fail(Reader::at(pointer, "name"), "unknown storage image '" + image.name +
                                                     "' (a post-process reads 'source' and writes 'target')");
    bool& have = source ? haveSource : haveTarget;
    if (have) return r.fail(Reader::at(pointer, "name"), "storage image '" + image.name + "' appears twice");
    have = true;
    if (!r.stages(json, pointer, &image.stages) || !r.binding(json, pointer, image.stages, &image.binding) ||
        !r.string(json, "format", pointer, &format) || !r.string(json, "access", pointer, &access))
      return false;
    if (format != "rgba8")
      return r.fail(Reader::at(pointer, "format"), "unsupported format '" + format + "' (rgba8)");
    const char* expected = source ? "read" : "write";
    if (access != expected)
      return r.fail(Reader::at(pointer, "access"), "storage image '" + image.name + "' must be \"" +
                                                       expected + "\", got \"" + access + "\"");
    (source ? out->source : out->target) = std::move(image);
  }
  if (!haveSource) return r.fail("/storage_images", "no 'source' storage image");
  if (!haveTarget) return r.fail("/storage_images", "no 'target' storage image");
  if (out->target.stages == 0)
    return r.fail("/storage_images", "the 'target' storage image is used by no stage; it is the result");
  return true;
}

// Nothing binds a post-process texture or sampler yet: refuse one rather than leave it unbound.
bool noneOf(Reader& r, const Json& doc, const char* key) {
  const Json* entries = nullptr;
  if (!r.array(doc, key, "", &entries)) return false;
  if (!entries->empty())
    return r.fail(Reader::at("", key), std::string("a post-process cannot bind ") + key +
                                           " (only its storage images and uniform blocks)");
  return true;
}

}  // namespace

bool parsePostProcessLayout(const Json& document, PostProcessLayout* out, std::string* error) {
  Reader r(error, /*compute=*/true);
  *out = PostProcessLayout{};
  if (!document.is_object()) return r.fail("", "expected a JSON object");
  auto version = document.find("fenyx_layout");
  if (version == document.end() || *version != 1) return r.fail("/fenyx_layout", "expected the integer 1");
  auto kind = document.find("kind");
  if (kind == document.end() || *kind != "post_process")
    return r.fail("/kind", "expected \"post_process\" (a post-process graph's layout)");
  return parseComputeStage(r, document, out) && parseStorageImages(r, document, out) &&
         parseUniformBlocks(r, document, &out->uniformBlocks) && noneOf(r, document, "textures") &&
         noneOf(r, document, "samplers");
}

}  // namespace fenyx::vk
