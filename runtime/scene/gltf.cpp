// loadGltf (gltf.h): tinygltf parses the file (its reads through gltf_files.h), gltf_accessors.h
// checks every accessor against the real buffer sizes, and this file walks the default scene's
// node tree and bakes every primitive, under its node's world transform, into one fenyx::Mesh.
#include "scene/gltf.h"

#include <tiny_gltf.h>

#include <cmath>
#include <new>
#include <string_view>

#include "base/input_file.h"
#include "base/json.h"
#include "math/linalg.h"
#include "scene/gltf_accessors.h"
#include "scene/gltf_files.h"
#include "scene/tangents.h"

namespace fenyx {

using math::operator+;
using math::operator-;
using math::operator*;

namespace {

using gltfio::AccessorRule;
using gltfio::AccessorView;

// Extensions that change how geometry is stored: a file that requires one cannot be read without
// it. Others (materials, lights, texture transforms) do not touch the mesh, which is all fenyx imports.
constexpr std::string_view kGeometryExtensions[] = {"KHR_draco_mesh_compression", "EXT_meshopt_compression",
                                                    "KHR_mesh_quantization", "EXT_mesh_gpu_instancing"};

// Images are not decoded: materials are not imported. tinygltf hands over the bytes it read.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
               void*) {
  return true;
}

bool allFinite(const std::vector<double>& values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

// A node's local transform: its column-major `matrix`, or T * R * S from translation, the unit
// quaternion rotation (x, y, z, w) and scale. "" on success.
std::string localTransform(const tinygltf::Node& node, math::Mat4& out) {
  if (!allFinite(node.matrix) || !allFinite(node.translation) || !allFinite(node.rotation) ||
      !allFinite(node.scale))
    return "has a non-finite transform";
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16)
      return "has a matrix of " + std::to_string(node.matrix.size()) + " numbers, expected 16";
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) out.at(r, c) = node.matrix[size_t(c) * 4 + size_t(r)];
    if (out.at(3, 0) != 0 || out.at(3, 1) != 0 || out.at(3, 2) != 0 || out.at(3, 3) != 1)
      return "has a matrix whose last row is not (0, 0, 0, 1)";
    return "";
  }
  if ((!node.translation.empty() && node.translation.size() != 3) ||
      (!node.rotation.empty() && node.rotation.size() != 4) ||
      (!node.scale.empty() && node.scale.size() != 3))
    return "has a translation, rotation or scale of the wrong length (expected 3, 4 and 3 numbers)";
  const math::Vec3 t = node.translation.empty()
                           ? math::Vec3{0, 0, 0}
                           : math::Vec3{node.translation[0], node.translation[1], node.translation[2]};
  const math::Vec3 s =
      node.scale.empty() ? math::Vec3{1, 1, 1} : math::Vec3{node.scale[0], node.scale[1], node.scale[2]};
  double x = 0, y = 0, z = 0, w = 1;
  if (!node.rotation.empty()) {
    x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
    const double len = std::sqrt(x * x + y * y + z * z + w * w);
    if (!(len > 1e-6)) return "has a zero rotation quaternion";
    x /= len, y /= len, z /= len, w /= len;  // exporters round; the spec wants unit length
  }
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                          {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                          {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  out = math::Mat4::identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.at(i, j) = r[i][j] * s[size_t(j)];
    out.at(i, 3) = t[size_t(i)];
  }
  return "";
}

// Whether the upper 3x3 is singular, judged against Hadamard's bound as the scene's world
// transform is (README.md: World transform), so that the test does not depend on the model's scale.
bool singular(const math::Mat4& m) {
  double bound = 1;
  for (int r = 0; r < 3; ++r) bound *= math::length({m.at(r, 0), m.at(r, 1), m.at(r, 2)});
  return !(std::fabs(math::determinant3(m)) > 1e-12 * bound);
}

math::Vec3 unitOr(const math::Vec3& v, const math::Vec3& fallback) {
  const double len = math::length(v);
  return len > 0 && std::isfinite(len) ? v * (1.0 / len) : fallback;
}

struct Builder {
  const tinygltf::Model& model;
  size_t maxVertices;
  Mesh out;
  size_t corners = 0;  // triangle corners so far (out.indices.size(), checked before growing)

  // One primitive under `world`; "" on success. `where` names it for messages.
  std::string addPrimitive(const tinygltf::Primitive& prim, const math::Mat4& world,
                           const std::string& where);
};

// Triangle t of a list, strip or fan over the primitive's n corners, as glTF 2.0 section 3.7.2.1
// defines them (a strip's odd triangles reordered so that all keep the winding of the first).
std::array<size_t, 3> corner(int mode, size_t t) {
  if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) return {t, t + 1 + t % 2, t + 2 - t % 2};
  if (mode == TINYGLTF_MODE_TRIANGLE_FAN) return {t + 1, t + 2, 0};
  return {3 * t, 3 * t + 1, 3 * t + 2};
}

std::string Builder::addPrimitive(const tinygltf::Primitive& prim, const math::Mat4& world,
                                  const std::string& where) {
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  switch (mode) {
    case TINYGLTF_MODE_TRIANGLES:
    case TINYGLTF_MODE_TRIANGLE_STRIP:
    case TINYGLTF_MODE_TRIANGLE_FAN:
      break;
    case TINYGLTF_MODE_POINTS:
      return where + ": primitive mode 0 (points) is not supported";
    case TINYGLTF_MODE_LINE:
      return where + ": primitive mode 1 (lines) is not supported";
    case TINYGLTF_MODE_LINE_LOOP:
      return where + ": primitive mode 2 (line loop) is not supported";
    case 3:
      return where + ": primitive mode 3 (line strip) is not supported";
    default:
      return where + ": primitive mode " + std::to_string(mode) + " is not a glTF primitive mode";
  }
  if (prim.extensions.count("KHR_draco_mesh_compression"))
    return where + ": Draco-compressed primitives (KHR_draco_mesh_compression) are not supported";
  auto attribute = [&](const char* name) {
    const auto it = prim.attributes.find(name);
    return it == prim.attributes.end() ? -1 : it->second;
  };
  const int positionIndex = attribute("POSITION");
  if (positionIndex < 0) return where + " has no POSITION attribute";

  // Every accessor checked before any vertex is built: counts are trusted only from here on.
  AccessorView position, normal, tangent, uv0, uv1, color, indices;
  std::string bad = gltfio::checkAccessor(model, positionIndex, {"POSITION", TINYGLTF_TYPE_VEC3}, position);
  const size_t n = position.count;
  auto optional = [&](const AccessorRule& rule, AccessorView& view) {
    const int index = attribute(rule.name);
    if (index < 0 || !bad.empty()) return index >= 0;
    bad = gltfio::checkAccessor(model, index, rule, view);
    if (bad.empty() && view.count != n)
      bad = "accessor " + std::to_string(index) + " (" + rule.name + ") has " + std::to_string(view.count) +
            " elements, but POSITION has " + std::to_string(n);
    return true;
  };
  const bool hasNormal = optional({"NORMAL", TINYGLTF_TYPE_VEC3}, normal);
  const bool hasTangent = optional({"TANGENT", TINYGLTF_TYPE_VEC4}, tangent);
  const bool hasUv0 = optional({"TEXCOORD_0", TINYGLTF_TYPE_VEC2, -1, true, true}, uv0);
  const bool hasUv1 = optional({"TEXCOORD_1", TINYGLTF_TYPE_VEC2, -1, true, true}, uv1);
  const bool hasColor = optional({"COLOR_0", TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4, true, true}, color);
  const bool indexed = prim.indices >= 0;
  if (bad.empty() && indexed) {
    AccessorRule rule{"indices", TINYGLTF_TYPE_SCALAR};
    rule.allowFloat = false;
    rule.indices = true;
    bad = gltfio::checkAccessor(model, prim.indices, rule, indices);
  }
  if (!bad.empty()) return where + ": " + bad;

  const size_t cornersIn = indexed ? indices.count : n;
  const size_t triangles =
      mode == TINYGLTF_MODE_TRIANGLES ? cornersIn / 3 : (cornersIn >= 3 ? cornersIn - 2 : 0);
  if (triangles == 0) return "";
  // Without NORMAL, flat normals: one vertex per triangle corner.
  const size_t newVertices = hasNormal ? n : 3 * triangles;
  if (newVertices > maxVertices - out.vertices.size() || 3 * triangles > maxVertices - corners)
    return "the mesh has more than " + std::to_string(maxVertices) +
           " vertices or triangle corners (the limit)";

  auto vertexOf = [&](size_t k) -> size_t {  // corner k's vertex index
    return indexed ? size_t(indices.get(k, 0)) : k;
  };
  if (indexed)
    for (size_t k = 0; k < indices.count; ++k)
      if (vertexOf(k) >= n)
        return where + ": index " + std::to_string(k) + " is " + std::to_string(vertexOf(k)) +
               ", but the primitive has " + std::to_string(n) + " vertices";

  const math::Mat4 normalMatrix = math::normalMatrix(world);
  const bool mirrored = math::determinant3(world) < 0;
  auto read3 = [](const AccessorView& v, size_t i) {
    return math::Vec3{v.get(i, 0), v.get(i, 1), v.get(i, 2)};
  };
  auto makeVertex = [&](size_t i) -> std::optional<Vertex> {
    Vertex v{};
    const math::Vec3 p = math::transformPoint(world, read3(position, i));
    for (int a = 0; a < 3; ++a) v.position[a] = float(p[size_t(a)]);
    if (!std::isfinite(v.position[0]) || !std::isfinite(v.position[1]) || !std::isfinite(v.position[2]))
      return std::nullopt;
    if (hasNormal) {
      const math::Vec3 nn = unitOr(math::transformDirection(normalMatrix, read3(normal, i)), {0, 0, 0});
      for (int a = 0; a < 3; ++a) v.normal[a] = float(nn[size_t(a)]);
    }
    if (hasTangent) {
      const math::Vec3 t = unitOr(math::transformDirection(world, read3(tangent, i)), {0, 0, 0});
      for (int a = 0; a < 3; ++a) v.tangent[a] = float(t[size_t(a)]);
      v.tangent[3] = (tangent.get(i, 3) < 0 ? -1.0f : 1.0f) * (mirrored ? -1.0f : 1.0f);
    }
    if (hasUv0) v.uv[0] = float(uv0.get(i, 0)), v.uv[1] = float(uv0.get(i, 1));
    if (hasUv1) v.uv1[0] = float(uv1.get(i, 0)), v.uv1[1] = float(uv1.get(i, 1));
    if (hasColor)
      for (int a = 0; a < color.components; ++a) v.color[a] = float(color.get(i, a));
    return v;
  };
  // A normal or tangent that is zero (a broken exporter's placeholder) has no direction to give.
  auto zeroLength = [](const float* f) { return f[0] == 0 && f[1] == 0 && f[2] == 0; };

  Mesh prim1;
  prim1.vertices.reserve(newVertices);
  prim1.indices.reserve(3 * triangles);
  if (hasNormal) {
    for (size_t i = 0; i < n; ++i) {
      std::optional<Vertex> v = makeVertex(i);
      if (!v) return where + ": vertex " + std::to_string(i) + " is not finite under its node's transform";
      if (zeroLength(v->normal)) return where + ": NORMAL of vertex " + std::to_string(i) + " has length 0";
      if (hasTangent && zeroLength(v->tangent))
        return where + ": TANGENT of vertex " + std::to_string(i) + " has length 0";
      prim1.vertices.push_back(*v);
    }
  }
  for (size_t t = 0; t < triangles; ++t) {
    std::array<size_t, 3> c = corner(mode, t);
    // Under a mirroring transform the triangle turns clockwise seen from outside: reorder it back.
    if (mirrored) std::swap(c[1], c[2]);
    if (hasNormal) {
      for (size_t k : c) prim1.indices.push_back(uint32_t(vertexOf(k)));
      continue;
    }
    Vertex v[3];
    for (int k = 0; k < 3; ++k) {
      std::optional<Vertex> made = makeVertex(vertexOf(c[size_t(k)]));
      if (!made)
        return where + ": vertex " + std::to_string(vertexOf(c[size_t(k)])) +
               " is not finite under its node's transform";
      if (hasTangent && zeroLength(made->tangent))
        return where + ": TANGENT of vertex " + std::to_string(vertexOf(c[size_t(k)])) + " has length 0";
      v[k] = *made;
    }
    const math::Vec3 p0{v[0].position[0], v[0].position[1], v[0].position[2]},
        p1{v[1].position[0], v[1].position[1], v[1].position[2]},
        p2{v[2].position[0], v[2].position[1], v[2].position[2]};
    // A degenerate triangle covers no pixel: any unit normal will do.
    const math::Vec3 flat = unitOr(math::cross(p1 - p0, p2 - p0), {0, 0, 1});
    for (Vertex& vk : v) {
      for (int a = 0; a < 3; ++a) vk.normal[a] = float(flat[size_t(a)]);
      prim1.indices.push_back(uint32_t(prim1.vertices.size()));
      prim1.vertices.push_back(vk);
    }
  }
  if (!hasTangent) generateTangents(prim1);

  const uint32_t base = uint32_t(out.vertices.size());
  out.vertices.insert(out.vertices.end(), prim1.vertices.begin(), prim1.vertices.end());
  for (uint32_t i : prim1.indices) out.indices.push_back(base + i);
  corners += prim1.indices.size();
  return "";
}

// The nodes to draw from: the default scene's, else scene 0's, else every node without a parent.
// Checks the whole hierarchy first: children in range, one parent each, no cycles.
std::string rootNodes(const tinygltf::Model& model, int chosenScene, std::vector<int>& roots) {
  const size_t count = model.nodes.size();
  std::vector<int> parent(count, -1);
  for (size_t i = 0; i < count; ++i)
    for (int c : model.nodes[i].children) {
      if (c < 0 || size_t(c) >= count)
        return "node " + std::to_string(i) + " names child " + std::to_string(c) + ", but the file has " +
               std::to_string(count) + " nodes";
      if (parent[size_t(c)] >= 0)
        return "node " + std::to_string(c) + " has more than one parent (nodes " +
               std::to_string(parent[size_t(c)]) + " and " + std::to_string(i) + ")";
      parent[size_t(c)] = int(i);
    }
  // With one parent each, a cycle is a loop of parent links: follow each chain once (linear time).
  std::vector<uint8_t> state(count, 0);  // 0 unseen, 1 on the chain being followed, 2 done
  for (size_t i = 0; i < count; ++i) {
    size_t j = i;
    while (state[j] == 0) {
      state[j] = 1;
      if (parent[j] < 0) break;
      j = size_t(parent[j]);
    }
    if (state[j] == 1 && parent[j] >= 0)
      return "node " + std::to_string(j) + " is its own ancestor (the node hierarchy has a cycle)";
    for (j = i; state[j] == 1; j = parent[j] < 0 ? j : size_t(parent[j])) {
      state[j] = 2;
      if (parent[j] < 0) break;
    }
  }

  int scene = chosenScene >= 0 ? chosenScene : model.defaultScene;
  if (scene >= 0 && size_t(scene) >= model.scenes.size())
    return std::string(chosenScene >= 0 ? "scene " : "the default scene ") + std::to_string(scene) +
           " does not exist (the file has " + std::to_string(model.scenes.size()) + " scenes)";
  if (scene < 0 && !model.scenes.empty()) scene = 0;
  roots.clear();
  if (scene < 0) {
    for (size_t i = 0; i < count; ++i)
      if (parent[i] < 0) roots.push_back(int(i));
    return "";
  }
  std::vector<uint8_t> listed(count, 0);
  for (int r : model.scenes[size_t(scene)].nodes) {
    const std::string where = "scene " + std::to_string(scene);
    if (r < 0 || size_t(r) >= count)
      return where + " names node " + std::to_string(r) + ", but the file has " + std::to_string(count) +
             " nodes";
    if (parent[size_t(r)] >= 0)
      return where + " names node " + std::to_string(r) + ", which is not a root (its parent is node " +
             std::to_string(parent[size_t(r)]) + ")";
    if (listed[size_t(r)]++) return where + " names node " + std::to_string(r) + " twice";
    roots.push_back(r);
  }
  return "";
}

}  // namespace

std::string gltfio::visitNodes(const tinygltf::Model& model, int scene,
                               const std::function<std::string(int, const math::Mat4&)>& visit) {
  std::vector<int> roots;
  if (std::string bad = rootNodes(model, scene, roots); !bad.empty()) return bad;
  // Depth first with an explicit stack (a hierarchy may be deeper than the C++ stack); the checks
  // above make it a forest, so every node is visited once.
  std::vector<std::pair<int, math::Mat4>> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, math::Mat4::identity()});
  while (!stack.empty()) {
    const auto [index, parentWorld] = stack.back();
    stack.pop_back();
    const tinygltf::Node& node = model.nodes[size_t(index)];
    const std::string where = "node " + std::to_string(index);
    math::Mat4 local;
    if (std::string bad = localTransform(node, local); !bad.empty()) return where + " " + bad;
    const math::Mat4 world = parentWorld * local;
    for (double v : world.m)
      if (!std::isfinite(v)) return where + ": its world transform is not finite";
    if (std::string bad = visit(index, world); !bad.empty()) return bad;
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back({*it, world});
  }
  return "";
}

std::string gltfio::checkVersion(const tinygltf::Model& model) {
  if (!model.asset.version.starts_with("2."))
    return "unsupported gltf version " + quoteJsonText(model.asset.version) + " (expected 2.0)";
  for (const std::string& ext : model.extensionsRequired)
    for (std::string_view geometry : kGeometryExtensions)
      if (ext == geometry) return "required extension " + quoteJsonText(ext) + " is not supported";
  return "";
}

namespace {

std::string bake(const tinygltf::Model& model, const GltfOptions& options, Mesh& mesh) {
  if (std::string bad = gltfio::checkVersion(model); !bad.empty()) return bad;
  Builder builder{model, options.maxVertices, {}};
  const std::string visited =
      gltfio::visitNodes(model, options.scene, [&](int index, const math::Mat4& world) {
        const tinygltf::Node& node = model.nodes[size_t(index)];
        const std::string where = "node " + std::to_string(index);
        // A node scaled to nothing (a common way to hide one) covers no pixel: its meshes are left out.
        if (node.mesh < 0 || singular(world)) return std::string();
        if (size_t(node.mesh) >= model.meshes.size())
          return where + " names mesh " + std::to_string(node.mesh) + ", but the file has " +
                 std::to_string(model.meshes.size()) + " meshes";
        const tinygltf::Mesh& m = model.meshes[size_t(node.mesh)];
        for (size_t p = 0; p < m.primitives.size(); ++p) {
          if (options.material && m.primitives[p].material != *options.material) continue;
          const std::string primWhere =
              "mesh " + std::to_string(node.mesh) + " primitive " + std::to_string(p);
          if (std::string bad = builder.addPrimitive(m.primitives[p], world, primWhere); !bad.empty())
            return bad;
        }
        return std::string();
      });
  if (!visited.empty()) return visited;
  if (builder.out.indices.empty())
    return options.material ? "the scene has no triangles of material " + std::to_string(*options.material)
                            : std::string("the default scene has no triangles");
  mesh = std::move(builder.out);
  return "";
}

}  // namespace

std::string gltfio::readModel(const std::string& path, const GltfOptions& options, tinygltf::Model& model,
                              tinygltf::LoadImageDataFunction images, void* imageData) {
  std::string bytes;
  if (const InputFileResult read = readInputFile(path, kMaxGltfFileBytes, bytes); !read) return read.message;
  gltfio::FileReads reads{options, path, kMaxGltfTotalBytes - bytes.size(), {}};
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(gltfio::fileCallbacks(reads));
  loader.SetImageLoader(images ? images : &skipImage, imageData);
  std::string err, warn;
  const std::string base = gltfio::baseDirOf(path);
  // The content decides, not the name: a .glb starts with the magic "glTF".
  const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  if (std::string bad = gltfio::checkJsonText(binary ? gltfio::glbJsonChunk(bytes) : std::string_view(bytes));
      !bad.empty())
    return bad;
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                                       reinterpret_cast<const unsigned char*>(bytes.data()),
                                                       static_cast<unsigned int>(bytes.size()), base)
                         : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                                      static_cast<unsigned int>(bytes.size()), base);
  if (!ok) return gltfio::describeLoadError(err, reads);
  return gltfio::checkVersion(model);
}

std::string gltfio::bakeModel(const tinygltf::Model& model, const GltfOptions& options, Mesh& mesh) {
  return bake(model, options, mesh);
}

namespace {

bool load(const std::string& path, const GltfOptions& options, Mesh& mesh, std::string& error) {
  tinygltf::Model model;
  if (std::string bad = gltfio::readModel(path, options, model, nullptr, nullptr); !bad.empty()) {
    error = std::move(bad);
    return false;
  }
  if (std::string bad = bake(model, options, mesh); !bad.empty()) {
    error = std::move(bad);
    return false;
  }
  return true;
}

}  // namespace

bool loadGltf(const std::string& path, const GltfOptions& options, Mesh& mesh, std::string& error) {
  try {
    return load(path, options, mesh, error);
  } catch (const std::bad_alloc&) {
    throw;  // not the file's fault: the command's boundary reports it (exit 3)
  } catch (const std::exception& e) {
    // tinygltf's JSON layer may throw on input it cannot represent: a bad file, never a crash.
    error = std::string("invalid gltf file: ") + e.what();
    return false;
  }
}

}  // namespace fenyx
