// Broken glTF files, written here, each refused with one diagnostic through the scene's usual mesh
// error (`FILE: /mesh: error: cannot load mesh 'm.gltf': ...`) and no Scene.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <functional>
#include <limits>

#include "gltf_writer.h"
#include "scene/gltf.h"
#include "scene/scene.h"
#include "test_support.h"

namespace fenyx {
namespace {

using test::GltfWriter;
using test::TempDir;
using Json = GltfWriter::Json;

// A valid file: one indexed triangle with normals, uv0 and a normalized-ushort uv1, in scene 0.
// Accessors: 0 POSITION, 1 NORMAL, 2 TEXCOORD_0, 3 TEXCOORD_1, 4 indices; one view each.
GltfWriter goodTriangle() {
  GltfWriter w;
  Json prim = {
      {"attributes",
       {{"POSITION", w.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3")},
        {"NORMAL", w.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3")},
        {"TEXCOORD_0", w.floats({0, 0, 1, 0, 0, 1}, "VEC2")},
        {"TEXCOORD_1", w.accessor(std::vector<uint16_t>{0, 0, 65535, 0, 0, 65535}, "VEC2", 5123, true)}}},
      {"indices", w.accessor(std::vector<uint16_t>{0, 1, 2}, "SCALAR", 5123)}};
  w.scene({w.node(prim)});
  return w;
}

void setFloat(GltfWriter& w, size_t byteOffset, float value) {
  std::memcpy(&w.bin[byteOffset], &value, 4);
}

struct Case {
  const char* name;
  std::function<void(GltfWriter&)> breakIt;
  std::string message;  // after "cannot load mesh 'm.gltf': "
};

// clang-format off
const Case kCases[] = {
    {"IndexOutOfRange", [](GltfWriter& w) { w.bin[w.doc["bufferViews"][4]["byteOffset"].get<size_t>() + 4] = 3; },
     "mesh 0 primitive 0: index 2 is 3, but the primitive has 3 vertices"},
    {"AccessorPastItsView", [](GltfWriter& w) { w.doc["accessors"][0]["count"] = 4; },
     "mesh 0 primitive 0: accessor 0 (POSITION) (4 elements from byte 0) reaches past the end of buffer view 0 (36 bytes)"},
    // A count in the JSON is compared with the real bytes before anything is allocated for it.
    {"HugeCountIsNotTrusted", [](GltfWriter& w) { w.doc["accessors"][0]["count"] = 4000000000u; },
     "mesh 0 primitive 0: accessor 0 (POSITION) (4000000000 elements from byte 0) reaches past the end of buffer view 0 (36 bytes)"},
    {"AccessorOffsetPastItsView", [](GltfWriter& w) { w.doc["accessors"][0]["byteOffset"] = 40; },
     "mesh 0 primitive 0: accessor 0 (POSITION) (3 elements from byte 40) reaches past the end of buffer view 0 (36 bytes)"},
    {"ViewPastItsBuffer", [](GltfWriter& w) { w.doc["bufferViews"][0]["byteLength"] = 100000; },
     "mesh 0 primitive 0: buffer view 0 (bytes 0 to 100000) lies outside buffer 0 (114 bytes)"},
    {"ViewOfAMissingBuffer", [](GltfWriter& w) { w.doc["bufferViews"][0]["buffer"] = 3; },
     "mesh 0 primitive 0: buffer view 0 names buffer 3, but the file has 1 buffers"},
    {"MissingAccessor", [](GltfWriter& w) { w.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 17; },
     "mesh 0 primitive 0: NORMAL names accessor 17, but the file has 5 accessors"},
    {"WrongAccessorType", [](GltfWriter& w) { w.doc["accessors"][0]["type"] = "VEC2"; },
     "mesh 0 primitive 0: accessor 0 (POSITION) has type VEC2, expected VEC3"},
    {"WrongComponentType", [](GltfWriter& w) { w.doc["accessors"][0]["componentType"] = 5123; },
     "mesh 0 primitive 0: accessor 0 (POSITION) has unsigned short components, expected float"},
    {"UnnormalizedUv", [](GltfWriter& w) { w.doc["accessors"][3].erase("normalized"); },
     "mesh 0 primitive 0: accessor 3 (TEXCOORD_1) has unsigned short components, expected float, or normalized unsigned byte or unsigned short"},
    {"FloatIndices", [](GltfWriter& w) { w.doc["accessors"][4]["componentType"] = 5126; w.doc["accessors"][4]["count"] = 1; },
     "mesh 0 primitive 0: accessor 4 (indices) has float components, expected unsigned byte, unsigned short or unsigned int"},
    {"InfinitePosition", [](GltfWriter& w) { setFloat(w, 12, std::numeric_limits<float>::infinity()); },
     "mesh 0 primitive 0: accessor 0 (POSITION) has a non-finite value in element 1"},
    {"NanNormal", [](GltfWriter& w) { setFloat(w, 36 + 8, std::numeric_limits<float>::quiet_NaN()); },
     "mesh 0 primitive 0: accessor 1 (NORMAL) has a non-finite value in element 0"},
    {"ZeroNormal", [](GltfWriter& w) { setFloat(w, 36 + 8, 0); },
     "mesh 0 primitive 0: NORMAL of vertex 0 has length 0"},
    {"StrideSmallerThanAnElement", [](GltfWriter& w) { w.doc["bufferViews"][0]["byteStride"] = 8; },
     "mesh 0 primitive 0: accessor 0 (POSITION): byteStride 8 of buffer view 0 is smaller than its 12-byte elements"},
    {"SparseAccessor", [](GltfWriter& w) {
       w.doc["accessors"][0]["sparse"] = {{"count", 1}, {"indices", {{"bufferView", 4}, {"componentType", 5123}}},
                                          {"values", {{"bufferView", 0}}}}; },
     "mesh 0 primitive 0: accessor 0 (POSITION) is sparse, and sparse accessors are not supported"},
    {"AttributeCountsDiffer", [](GltfWriter& w) { w.doc["accessors"][1]["count"] = 2; },
     "mesh 0 primitive 0: accessor 1 (NORMAL) has 2 elements, but POSITION has 3"},
    {"NoPosition", [](GltfWriter& w) { w.doc["meshes"][0]["primitives"][0]["attributes"].erase("POSITION"); },
     "mesh 0 primitive 0 has no POSITION attribute"},
    {"Points", [](GltfWriter& w) { w.doc["meshes"][0]["primitives"][0]["mode"] = 0; },
     "mesh 0 primitive 0: primitive mode 0 (points) is not supported"},
    {"Lines", [](GltfWriter& w) { w.doc["meshes"][0]["primitives"][0]["mode"] = 1; },
     "mesh 0 primitive 0: primitive mode 1 (lines) is not supported"},
    {"LineStrip", [](GltfWriter& w) { w.doc["meshes"][0]["primitives"][0]["mode"] = 3; },
     "mesh 0 primitive 0: primitive mode 3 (line strip) is not supported"},
    {"NoTriangles", [](GltfWriter& w) { w.doc["accessors"][4]["count"] = 2; },
     "the default scene has no triangles"},
    {"NoNodes", [](GltfWriter& w) { w.doc["scenes"][0]["nodes"] = Json::array(); },
     "the default scene has no triangles"},
    {"MissingMesh", [](GltfWriter& w) { w.doc["nodes"][0]["mesh"] = 4; },
     "node 0 names mesh 4, but the file has 1 meshes"},
    {"MissingDefaultScene", [](GltfWriter& w) { w.doc["scene"] = 2; },
     "the default scene 2 does not exist (the file has 1 scenes)"},
    {"NodeCycle", [](GltfWriter& w) {
       w.doc["nodes"].push_back({{"children", {2}}});
       w.doc["nodes"].push_back({{"children", {1}}}); },
     "node 1 is its own ancestor (the node hierarchy has a cycle)"},
    {"TwoParents", [](GltfWriter& w) {
       w.doc["nodes"].push_back({{"children", {0}}});
       w.doc["nodes"].push_back({{"children", {0}}}); },
     "node 0 has more than one parent (nodes 1 and 2)"},
    {"NonFiniteTransformIsOutOfFloatRange", [](GltfWriter& w) { w.doc["nodes"][0]["scale"] = {1e39, 1, 1}; },
     "mesh 0 primitive 0: vertex 1 is not finite under its node's transform"},
    {"BadMatrix", [](GltfWriter& w) { w.doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2}; },
     "node 0 has a matrix whose last row is not (0, 0, 0, 1)"},
    {"Version1", [](GltfWriter& w) { w.doc["asset"]["version"] = "1.0"; },
     "unsupported gltf version '1.0' (expected 2.0)"},
    {"DracoRequired", [](GltfWriter& w) { w.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"}; },
     "required extension 'KHR_draco_mesh_compression' is not supported"},
};
// clang-format on

std::string sceneText(const std::string& mesh) {
  return R"({"fenyx": 1, "material": "m.json", "camera": {"eye": [0, 0, 5], "orthographic": {}}, "mesh": ")" +
         mesh + R"("})";
}

// The diagnostics of a scene in `dir` whose mesh is `mesh`.
std::string diagnose(const TempDir& dir, const std::string& mesh, const SceneLimits& limits = {}) {
  DiagnosticList diags;
  const std::optional<Scene> scene = parseScene(sceneText(mesh), dir.file("s.json"), diags, limits);
  EXPECT_FALSE(scene.has_value());
  return diags.format();
}

std::string expected(const TempDir& dir, const std::string& mesh, const std::string& message) {
  return dir.file("s.json") + ": /mesh: error: cannot load mesh '" + mesh + "': " + message + "\n";
}

class GltfErrors : public ::testing::TestWithParam<Case> {};

TEST_P(GltfErrors, OneDiagnosticEach) {
  const Case& c = GetParam();
  TempDir dir;
  GltfWriter w = goodTriangle();
  {  // the unbroken file loads: the case's one change is what breaks it
    dir.write("good.gltf", w.dataUriGltf());
    DiagnosticList diags;
    ASSERT_TRUE(parseScene(sceneText("good.gltf"), dir.file("s.json"), diags).has_value()) << diags.format();
  }
  c.breakIt(w);
  dir.write("m.gltf", w.dataUriGltf());
  EXPECT_EQ(diagnose(dir, "m.gltf"), expected(dir, "m.gltf", c.message));
}

INSTANTIATE_TEST_SUITE_P(Broken, GltfErrors, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.name);
                         });

TEST(GltfFiles, MissingBuffer) {
  TempDir dir;
  dir.write("m.gltf", goodTriangle().externalGltf("m.bin"));
  EXPECT_EQ(diagnose(dir, "m.gltf"), expected(dir, "m.gltf", "cannot read buffer 'm.bin': file not found"));
}

TEST(GltfFiles, BufferOfTheWrongSize) {
  TempDir dir;
  GltfWriter w = goodTriangle();
  dir.write("m.bin", w.bin.substr(0, 100));
  dir.write("m.gltf", w.externalGltf("m.bin"));
  const std::string out = diagnose(dir, "m.gltf");
  EXPECT_NE(out.find("cannot load mesh 'm.gltf': invalid gltf file: file size mismatch"), std::string::npos)
      << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
}

TEST(GltfFiles, BufferThatIsADirectory) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "m.bin");
  dir.write("m.gltf", goodTriangle().externalGltf("m.bin"));
  EXPECT_EQ(diagnose(dir, "m.gltf"),
            expected(dir, "m.gltf", "cannot read buffer 'm.bin': is a directory, not a file"));
}

// A buffer over kMaxGltfFileBytes is refused on its size, before a byte of it is read (the file
// is sparse: it costs no disk).
TEST(GltfFiles, BufferOverTheSizeLimitIsNotRead) {
  TempDir dir;
  dir.write("m.bin", "");
  std::filesystem::resize_file(dir.file("m.bin"), kMaxGltfFileBytes + 1);
  dir.write("m.gltf", goodTriangle().externalGltf("m.bin"));
  EXPECT_EQ(diagnose(dir, "m.gltf"),
            expected(dir, "m.gltf", "cannot read buffer 'm.bin': file is larger than 256 MiB"));
}

// A FIFO as a buffer would block tinygltf's own reader forever: fenyx's reader refuses it at once.
TEST(GltfFiles, BufferThatIsAFifoDoesNotBlock) {
  TempDir dir;
  ASSERT_EQ(::mkfifo(dir.file("m.bin").c_str(), 0600), 0);
  dir.write("m.gltf", goodTriangle().externalGltf("m.bin"));
  EXPECT_EQ(diagnose(dir, "m.gltf"),
            expected(dir, "m.gltf", "cannot read buffer 'm.bin': not a regular file (a fifo)"));
}

// A buffer outside the scene's folder tree is refused by the scene's path policy, and accepted
// once --allow-path (SceneLimits::paths) names its folder.
TEST(GltfFiles, BuffersFollowTheScenesPathPolicy) {
  TempDir outer;
  GltfWriter w = goodTriangle();
  outer.write("outside.bin", w.bin);
  outer.write("scene/m.gltf", w.externalGltf("../outside.bin"));
  DiagnosticList diags;
  const std::string scenePath = outer.file("scene/s.json");
  EXPECT_FALSE(parseScene(sceneText("m.gltf"), scenePath, diags).has_value());
  const std::string out = diags.format();
  EXPECT_EQ(
      out.rfind(
          scenePath + ": /mesh: error: cannot load mesh 'm.gltf': cannot read buffer '../outside.bin': ", 0),
      0u)
      << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  SceneLimits limits;
  limits.paths.allowedDirs = {outer.path().string()};
  DiagnosticList allowed;
  EXPECT_TRUE(parseScene(sceneText("m.gltf"), scenePath, allowed, limits).has_value()) << allowed.format();
}

TEST(GltfFiles, GlbTruncatedOrWithBadMagic) {
  TempDir dir;
  const std::string glb = goodTriangle().glb();
  dir.write("cut.glb", glb.substr(0, glb.size() - 8));
  dir.write("magic.glb", "glTX" + glb.substr(4));
  EXPECT_EQ(diagnose(dir, "cut.glb"), expected(dir, "cut.glb", "invalid gltf file: invalid glTF binary"));
  // Without the magic the content is read as JSON, and is not.
  const std::string out = diagnose(dir, "magic.glb");
  EXPECT_EQ(
      out.rfind(dir.file("s.json") + ": /mesh: error: cannot load mesh 'magic.glb': invalid gltf file: ", 0),
      0u)
      << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
}

// tinygltf quotes the whole data URI it cannot decode: the diagnostic is cut short.
TEST(GltfFiles, UndecodableDataUriIsNotQuotedWhole) {
  TempDir dir;
  GltfWriter w = goodTriangle();
  w.bin = std::string(30000, 'x');
  std::string text = w.dataUriGltf();
  text.replace(text.find(";base64,") + 8, 4, "!!!!");
  dir.write("m.gltf", text);
  const std::string out = diagnose(dir, "m.gltf");
  EXPECT_NE(
      out.find("cannot load mesh 'm.gltf': invalid gltf file: failed to decode 'uri' : data:application/"),
      std::string::npos)
      << out;
  EXPECT_LT(out.size(), 400u) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
}

TEST(GltfFiles, InvalidJson) {
  TempDir dir;
  dir.write("m.gltf", "{\"asset\": ");
  const std::string out = diagnose(dir, "m.gltf");
  EXPECT_EQ(
      out.rfind(dir.file("s.json") + ": /mesh: error: cannot load mesh 'm.gltf': invalid gltf file: ", 0), 0u)
      << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
}

// tinygltf converts `extras` recursively: 200,000 nested arrays overflowed its stack. The text is
// checked first, in a .gltf and in a .glb's JSON chunk.
TEST(GltfFiles, DeepNestingIsRefusedBeforeTinygltf) {
  TempDir dir;
  GltfWriter w = goodTriangle();
  w.doc["extras"] = "@";
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  std::string text = w.dataUriGltf();
  text.replace(text.find("\"@\""), 3, deep);
  dir.write("deep.gltf", text);
  const std::string message = "the gltf's JSON is nested deeper than 64 levels";
  EXPECT_EQ(diagnose(dir, "deep.gltf"), expected(dir, "deep.gltf", message));
  std::string glb = w.glb();
  const size_t at = glb.find("\"@\"");
  glb.replace(at, 3, deep + " ");  // 200,001 bytes for 3: the JSON chunk stays a multiple of 4 long
  uint32_t jsonLength;
  std::memcpy(&jsonLength, &glb[12], 4);
  jsonLength += uint32_t(deep.size() + 1 - 3);
  std::memcpy(&glb[12], &jsonLength, 4);
  dir.write("deep.glb", glb);
  EXPECT_EQ(diagnose(dir, "deep.glb"), expected(dir, "deep.glb", message));
  // Brackets inside strings are text, not nesting.
  w.doc["extras"] = std::string(1000, '[');
  dir.write("strings.gltf", w.dataUriGltf());
  DiagnosticList diags;
  EXPECT_TRUE(parseScene(sceneText("strings.gltf"), dir.file("s.json"), diags).has_value()) << diags.format();
}

TEST(GltfFiles, JsonOverItsLimit) {
  TempDir dir;
  std::string text = goodTriangle().dataUriGltf();
  text.insert(1, size_t(kMaxGltfJsonBytes), ' ');
  dir.write("big.gltf", text);
  EXPECT_EQ(diagnose(dir, "big.gltf"), expected(dir, "big.gltf",
                                                "the gltf's JSON is " + std::to_string(text.size()) +
                                                    " bytes, more than the limit of 64 MiB"));
}

TEST(GltfFiles, MissingFile) {
  TempDir dir;
  EXPECT_EQ(diagnose(dir, "none.glb"), expected(dir, "none.glb", "file not found"));
}

// The vertex bound, with a small limit (the real one, kMaxGltfVertices, needs 10 million vertices).
TEST(GltfFiles, VertexBound) {
  TempDir dir;
  const std::string path = dir.write("m.gltf", goodTriangle().dataUriGltf());
  Mesh mesh;
  std::string error;
  GltfOptions options;
  options.maxVertices = 3;
  EXPECT_TRUE(loadGltf(path, options, mesh, error)) << error;
  options.maxVertices = 2;
  EXPECT_FALSE(loadGltf(path, options, mesh, error));
  EXPECT_EQ(error, "the mesh has more than 2 vertices or triangle corners (the limit)");
  EXPECT_EQ(kMaxGltfVertices, kMaxObjVertices);
}

}  // namespace
}  // namespace fenyx
