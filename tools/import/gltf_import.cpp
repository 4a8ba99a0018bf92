#include "gltf_import.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "base/input_file.h"
#include "image/png.h"
#include "json_text.h"
#include "material_graph.h"
#include "scene/gltf.h"
#include "scene/gltf_files.h"
#include "scene/scene.h"
#include "scene_doc.h"

namespace fenyx::import {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// The extensions the importer carries over; every other one a file uses is named in a warning
// (material extensions per material, by material_graph.cpp).
const std::set<std::string> kHandledExtensions = {"KHR_texture_transform", "KHR_lights_punctual",
                                                  "KHR_materials_emissive_strength"};

// Keeps each image's encoded bytes as tinygltf read them (file, data URI or buffer view): the
// importer writes them out as PNG files, decoding only what is not PNG already.
bool keepImageBytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void*) {
  image->image.assign(bytes, bytes + size);
  return true;
}

// A name made of [A-Za-z0-9_], not starting with a digit: graph names are identifiers.
std::string identifier(const std::string& text, const std::string& fallback) {
  std::string out;
  for (unsigned char c : text) out += std::isalnum(c) ? char(c) : '_';
  while (out.find("__") != std::string::npos) out.replace(out.find("__"), 2, "_");
  while (!out.empty() && out.back() == '_') out.pop_back();
  while (!out.empty() && out.front() == '_') out.erase(0, 1);
  if (out.empty()) out = fallback;
  if (std::isdigit(static_cast<unsigned char>(out[0]))) out = "_" + out;
  return out;
}

bool isPng(const std::vector<unsigned char>& bytes) {
  static const unsigned char kMagic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return bytes.size() >= 8 && std::equal(kMagic, kMagic + 8, bytes.begin());
}

void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::string*>(context);
  out->append(static_cast<const char*>(data), size_t(size));
}

// The largest texture a scene loads.
const uint32_t kMaxImageDimension = SceneLimits{}.maxImageDimension;

// An image's PNG bytes: as they are when PNG, else decoded (JPEG and the other formats stb_image
// reads) and encoded as an RGBA PNG. "" when the bytes cannot be decoded, or when the image is
// larger than a scene takes (`tooLarge` then says so): a PNG is copied as it is, so its header is
// what is checked.
std::string pngBytes(const std::vector<unsigned char>& bytes, bool& tooLarge) {
  tooLarge = false;
  if (bytes.empty() || bytes.size() > size_t(INT32_MAX)) return "";
  uint32_t width = 0, height = 0;
  int w = 0, h = 0, channels = 0;
  std::string ignored;
  if (isPng(bytes)) {  // its IHDR as the scene reads it (stb_image refuses huge ones)
    readPngSize(bytes.data(), bytes.size(), width, height, ignored, UINT32_MAX);
  } else if (stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels)) {
    width = uint32_t(w);
    height = uint32_t(h);
  }
  tooLarge = width > kMaxImageDimension || height > kMaxImageDimension;
  if (tooLarge) return "";
  if (isPng(bytes)) return std::string(bytes.begin(), bytes.end());
  std::unique_ptr<unsigned char, void (*)(void*)> pixels(
      stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels, 4), stbi_image_free);
  if (!pixels || w <= 0 || h <= 0) return "";
  std::string out;
  if (!stbi_write_png_to_func(&appendBytes, &out, w, h, 4, pixels.get(), w * 4)) return "";
  return out;
}

// A buffer's relative URI as a safe path inside the output folder, or "" when it is not one.
std::string relativeUri(const std::string& uri) {
  if (uri.empty() || uri.find(':') != std::string::npos || uri[0] == '/' ||
      uri.find('\\') != std::string::npos)
    return "";
  std::string decoded;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      decoded += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      decoded += uri[i];
    }
  }
  for (const auto& part : fs::path(decoded))
    if (part == ".." || part == ".") return "";
  return decoded;
}

// Warnings for what the importer does not carry over at the level of the whole file.
void warnFileFeatures(const tinygltf::Model& model, const std::string& gltfName, DiagnosticList& warnings) {
  auto warn = [&](const std::string& at, const std::string& message) {
    warnings.warning(gltfName, at, message);
  };
  for (size_t i = 0; i < model.extensionsUsed.size(); ++i) {
    const std::string& ext = model.extensionsUsed[i];
    if (!kHandledExtensions.count(ext) && !ext.starts_with("KHR_materials_"))
      warn("/extensionsUsed/" + std::to_string(i), "extension " + ext + " is not supported; ignored");
  }
  if (!model.animations.empty())
    warn("/animations", std::to_string(model.animations.size()) +
                            " animation(s) are not imported: the scenes show the nodes at rest");
  if (!model.skins.empty())
    warn("/skins",
         std::to_string(model.skins.size()) + " skin(s) are not imported: meshes are drawn unskinned");
  for (size_t m = 0; m < model.meshes.size(); ++m)
    for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p)
      if (!model.meshes[m].primitives[p].targets.empty()) {
        warn("/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(p) + "/targets",
             "morph targets are not imported: the base mesh is drawn");
      }
}

// The JSON pointer of the first number in v that is not finite (a factor times a strength that
// overflows), or "" when there is none: such a document would not read back.
std::string nonFinite(const Json& v, const std::string& at = "") {
  if (v.is_number_float() && !std::isfinite(v.get<double>())) return at.empty() ? "/" : at;
  if (v.is_object())
    for (auto it = v.begin(); it != v.end(); ++it)
      if (std::string bad = nonFinite(*it, at + "/" + it.key()); !bad.empty()) return bad;
  if (v.is_array())
    for (size_t i = 0; i < v.size(); ++i)
      if (std::string bad = nonFinite(v[i], at + "/" + std::to_string(i)); !bad.empty()) return bad;
  return "";
}

// Whether some primitive drawn with `material` has COLOR_0.
bool usesVertexColors(const tinygltf::Model& model, int material) {
  for (const tinygltf::Mesh& mesh : model.meshes)
    for (const tinygltf::Primitive& p : mesh.primitives)
      if (p.material == material && p.attributes.count("COLOR_0")) return true;
  return false;
}

std::string import(const std::string& path, const PathPolicy& policy, ImportResult& out) {
  GltfOptions options;
  options.documentPath = path;  // the glTF's files lie beside it (or where --allow-path says)
  options.paths = policy;
  tinygltf::Model model;
  if (std::string bad = gltfio::readModel(path, options, model, &keepImageBytes, nullptr); !bad.empty())
    return bad;
  if (model.materials.size() > kMaxImportedMaterials)
    return "the file has " + std::to_string(model.materials.size()) + " materials; fenyx imports at most " +
           std::to_string(kMaxImportedMaterials);
  if (model.scenes.size() > kMaxImportedScenes)
    return "the file has " + std::to_string(model.scenes.size()) + " scenes; fenyx imports at most " +
           std::to_string(kMaxImportedScenes);
  const std::string gltfName = fs::path(path).filename().string();
  const std::string stem = identifier(fs::path(path).stem().string(), "model");
  warnFileFeatures(model, gltfName, out.warnings);

  // The model and its external buffers, copied as they are (the scenes draw the copy).
  std::string modelBytes;
  if (const InputFileResult read = readInputFile(path, kMaxGltfFileBytes, modelBytes); !read)
    return read.message;
  out.files.push_back({gltfName, std::move(modelBytes)});
  const std::string folder = fs::path(path).parent_path().string();
  for (size_t b = 0; b < model.buffers.size(); ++b) {
    const std::string& uri = model.buffers[b].uri;
    if (uri.empty() || uri.starts_with("data:")) continue;
    const std::string relative = relativeUri(uri);
    if (relative.empty())
      return "buffer " + std::to_string(b) + "'s uri '" + uri +
             "' is not a relative path inside the model's folder, so the model cannot be copied";
    std::string bytes;
    const std::string file = (fs::path(folder) / relative).string();
    if (const InputFileResult read = readInputFile(file, kMaxGltfFileBytes, bytes); !read)
      return "cannot read buffer '" + uri + "': " + read.message;
    out.files.push_back({relative, std::move(bytes)});
  }

  // Images, as PNG files under STEM_textures/, written when a material samples them.
  std::map<int, std::string> imageFiles;
  std::vector<std::string> imageFailures(model.images.size());
  auto imageFile = [&](int image) -> std::string {
    if (auto it = imageFiles.find(image); it != imageFiles.end()) return it->second;
    const tinygltf::Image& img = model.images[size_t(image)];
    const std::string at = "/images/" + std::to_string(image);
    bool tooLarge = false;
    std::string png = pngBytes(img.image, tooLarge);
    if (png.empty()) {
      out.warnings.warning(
          gltfName, at,
          std::string(img.image.empty() ? "the image could not be read"
                      : tooLarge        ? "the image is larger than " + std::to_string(kMaxImageDimension) +
                                       " texels a side, the largest a scene loads"
                                 : "the image could not be decoded") +
              "; the textures using it are left out and their factors kept");
      return imageFiles[image] = "";
    }
    const std::string name = stem + "_textures/" + identifier(img.name, "image" + std::to_string(image)) +
                             "_" + std::to_string(image) + ".png";
    out.files.push_back({name, std::move(png)});
    return imageFiles[image] = name;
  };

  // Scenes first (they say which materials draw, and whether glTF's default one is needed).
  std::vector<int> sceneIndices;
  if (model.scenes.empty()) sceneIndices.push_back(-1);
  for (size_t s = 0; s < model.scenes.size(); ++s) sceneIndices.push_back(int(s));
  std::vector<SceneContents> contents(sceneIndices.size());
  bool defaultMaterial = false;
  for (size_t i = 0; i < sceneIndices.size(); ++i) {
    if (std::string bad = gatherScene(model, sceneIndices[i], contents[i]); !bad.empty()) return bad;
    for (int m : contents[i].materials) {
      if (m < -1 || m >= int(model.materials.size()))
        return "a primitive names material " + std::to_string(m) + ", but the file has " +
               std::to_string(model.materials.size());
      defaultMaterial |= m < 0;
    }
    // Each object's mesh, baked as `fenyx render` will bake it: a selection the mesh reader refuses
    // (lines, an index out of range, ...) is the import's error, never a scene that cannot render.
    // The baked vertices give the scene's bounds for the default camera.
    math::Vec3 lo{0, 0, 0}, hi{0, 0, 0};
    bool any = false;
    std::vector<int> drawn;
    for (int m : contents[i].materials) {
      GltfOptions selection = options;
      selection.scene = sceneIndices[i];
      selection.material = m;
      Mesh mesh;
      const std::string bad = gltfio::bakeModel(model, selection, mesh);
      if (bad.starts_with("the scene has no triangles")) continue;  // only on nodes scaled to nothing
      if (!bad.empty())
        return (sceneIndices[i] >= 0 ? "scene " + std::to_string(sceneIndices[i]) + ", " : std::string()) +
               "material " + std::to_string(m) + ": " + bad;
      drawn.push_back(m);
      for (const Vertex& v : mesh.vertices) {
        for (size_t k = 0; k < 3; ++k) {
          lo[k] = any ? std::min(lo[k], double(v.position[k])) : double(v.position[k]);
          hi[k] = any ? std::max(hi[k], double(v.position[k])) : double(v.position[k]);
        }
        any = true;
      }
    }
    contents[i].materials = std::move(drawn);
    contents[i].boundsMin = lo;
    contents[i].boundsMax = hi;
  }

  // One graph per material (and one for glTF's default material where a primitive names none).
  std::map<int, std::string> materialFiles;
  std::set<std::string> taken;
  MaterialSource source{model, gltfName, imageFile, out.warnings};
  for (int m = defaultMaterial ? -1 : 0; m < int(model.materials.size()); ++m) {
    std::string name =
        stem + "_" +
        (m < 0 ? "default" : identifier(model.materials[size_t(m)].name, "material" + std::to_string(m)));
    for (int k = 2; taken.count(name); ++k) name = stem + "_" + std::to_string(m) + "_" + std::to_string(k);
    taken.insert(name);
    materialFiles[m] = name + ".json";
    const Json graph = materialGraph(source, m, name, usesVertexColors(model, m));
    if (std::string bad = nonFinite(graph); !bad.empty())
      return "material " + std::to_string(m) + ": its graph would hold a value that is not finite (at " +
             bad + "): a factor overflows";
    out.files.push_back({name + ".json", documentText(graph)});
  }

  for (size_t i = 0; i < sceneIndices.size(); ++i) {
    const int s = sceneIndices[i];
    const std::string at = s >= 0 ? "/scenes/" + std::to_string(s) : std::string("/nodes");
    if (contents[i].materials.empty()) {
      out.warnings.warning(gltfName, at, "the scene draws no mesh; no scene file is written");
      continue;
    }
    std::vector<std::string> files;
    for (int m : contents[i].materials) files.push_back(materialFiles.at(m));
    SceneSource sceneSource{model, gltfName, gltfName, out.warnings};
    const std::string name = sceneIndices.size() == 1 ? stem : stem + "_scene" + std::to_string(s);
    const Json scene = sceneDocument(sceneSource, s, contents[i], files);
    if (std::string bad = nonFinite(scene); !bad.empty())
      return at.substr(1) + ": its scene would hold a value that is not finite (at " + bad + ")";
    out.files.push_back({name + ".scene.json", documentText(scene)});
  }
  if (materialFiles.empty() && !std::any_of(out.files.begin(), out.files.end(), [](const ImportedFile& f) {
        return f.name.ends_with(".scene.json");
      }))
    return "nothing to import: the file has no material and no scene that draws a mesh";
  return "";
}

}  // namespace

std::string importGltf(const std::string& path, const PathPolicy& policy, ImportResult& out) {
  try {
    return import(path, policy, out);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    return std::string("invalid gltf file: ") + e.what();
  }
}

}  // namespace fenyx::import
