// Malformed scene documents and the exact diagnostics they give (formats-v1 sections 2 and 5).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "scene/scene.h"
#include "test_support.h"

namespace fenyx {
namespace {

using test::TempDir;

struct Case {
  const char* name;
  std::string text;      // the document, or a members list spliced into a valid one (see below)
  std::string expected;  // the diagnostics, one line each
};

// A valid document with `members` added, or with a required member replaced when it names it.
std::string withMembers(const std::string& members) {
  std::string out = members.find(R"("fenyx")") == std::string::npos ? R"({"fenyx": 1)" : R"({"comment": "")";
  if (members.find(R"("material")") == std::string::npos) out += R"(, "material": "m.json")";
  if (members.find(R"("camera")") == std::string::npos)
    out += R"(, "camera": {"eye": [0, 0, 5], "orthographic": {"half_height": 1}})";
  return out + ", " + members + "}";
}

// Cases whose text is spliced into a valid document with withMembers.
Case member(const char* name, const std::string& members, std::string expected) {
  return {name, withMembers(members), std::move(expected)};
}

std::string diagnose(const std::string& text, const std::string& path = "s.json") {
  DiagnosticList diags;
  auto scene = parseScene(text, path, diags);
  EXPECT_EQ(scene.has_value(), !diags.hasErrors());
  return diags.format();
}

class SceneErrors : public ::testing::TestWithParam<Case> {};

TEST_P(SceneErrors, GiveExactDiagnostics) {
  const Case& c = GetParam();
  EXPECT_EQ(diagnose(c.text), c.expected) << c.text;
}

// clang-format off
const Case kDocumentCases[] = {
    {"InvalidJson", "{\"fenyx\": 1,\n  \"material\" \"m.json\"}",
     "s.json: /material: error: invalid JSON at line 2, column 21: syntax error while parsing object separator - unexpected string literal; expected ':'\n"},
    {"TruncatedJson", R"({"fenyx": 1, "lights": [)",
     "s.json: /lights: error: invalid JSON at line 1, column 25: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal\n"},
    {"NumberOverflow", R"({"fenyx": 1e400})",
     "s.json: /fenyx: error: invalid JSON at line 1, column 15: number overflow parsing '1e400'\n"},
    {"Empty", "", "s.json: /: error: the document is empty\n"},
    {"Whitespace", " \n\t ", "s.json: /: error: the document is empty\n"},
    {"NotAnObject", "[1, 2]", "s.json: /: error: expected an object, got array\n"},
    {"DuplicateKeys", R"({"fenyx": 1, "camera": {"eye": [0, 0, 1], "eye": [0, 0, 2]}, "fenyx": 1})",
     "s.json: /camera/eye: error: duplicate key 'eye'\n"
     "s.json: /fenyx: error: duplicate key 'fenyx'\n"},
    {"MissingRequired", "{}",
     "s.json: /fenyx: error: missing required key 'fenyx'\n"
     "s.json: /material: error: missing required key 'material'\n"
     "s.json: /camera: error: missing required key 'camera'\n"},
    {"VersionTwo", withMembers(R"("comment": "x")").replace(10, 1, "2"),
     "s.json: /fenyx: error: unsupported format version 2 (expected 1)\n"},
};

const Case kMemberCases[] = {
    member("VersionString", R"("fenyx": "1")", "s.json: /fenyx: error: expected the integer 1, got string\n"),
    member("UnknownKey", R"("lihgts": [])",
           "s.json: /lihgts: error: unknown key 'lihgts' (expected one of: fenyx, material, parameters, mesh, world, "
           "objects, camera, ambient, lights, width, height, background, post, time, output_encoding)\n"),
    member("MaterialNotString", R"("material": 3)", "s.json: /material: error: expected a string, got number\n"),
    member("MaterialEmpty", R"("material": "")", "s.json: /material: error: expected a path, got an empty string\n"),
    member("WidthString", R"("width": "256")", "s.json: /width: error: expected a positive integer, got string\n"),
    member("WidthZero", R"("width": 0)", "s.json: /width: error: expected a positive integer, got 0\n"),
    member("WidthFraction", R"("width": 2.5)", "s.json: /width: error: expected a positive integer, got 2.5\n"),
    member("WidthTooLarge", R"("width": 20000)", "s.json: /width: error: width 20000 is larger than the maximum 16384\n"),
    member("HeightNegative", R"("height": -3)", "s.json: /height: error: expected a positive integer, got -3\n"),
    member("UnknownMesh", R"("mesh": "torus")",
           "s.json: /mesh: error: unknown mesh 'torus' (expected plane, sphere, cube or a path to a .obj, .gltf or .glb file)\n"),
    member("MissingObj", R"("mesh": "meshes/none.obj")",
           "s.json: /mesh: error: cannot load mesh 'meshes/none.obj': file not found\n"),
    member("MeshNotString", R"("mesh": 3)", "s.json: /mesh: error: expected a string, got number\n"),
    member("MeshObjectWithoutPoints", R"("mesh": {"name": "plane"})",
           "s.json: /mesh/name: error: unknown key 'name' (expected one of: points)\n"
           "s.json: /mesh/points: error: missing required key 'points'\n"),
    member("ColorWrongLength", R"("ambient": [0.1, 0.2])",
           "s.json: /ambient: error: expected a color of 3 or 4 numbers (rgb or rgba), got 2 elements\n"),
    member("ColorElement", R"("background": [0, "red", 0, null])",
           "s.json: /background/1: error: expected a number, got string\n"
           "s.json: /background/3: error: expected a number, got null\n"),
    member("TimeString", R"("time": "noon")", "s.json: /time: error: expected a number, got string\n"),
    member("TimeTooLarge", R"("time": 1234567.5)",
           "s.json: /time: error: expected seconds from -1e6 to 1e6, got 1234567.5\n"),
    member("AbsurdNumber", R"("ambient": [1e10, 0, 0])",
           "s.json: /ambient/0: error: number out of range: 1e+10 (the magnitude limit is 1e9)\n"),
    // parameters
    member("ParametersNotObject", R"("parameters": [1])",
           "s.json: /parameters: error: expected an object of parameter values, got array\n"),
    member("ParameterValues", R"("parameters": {"a": null, "b": [1, 2, 3, 4, 5], "c": [1, "x"], "d": "", "e": [1], "f": [true, 1]})",
           "s.json: /parameters/a: error: expected a number, an array of 2 to 4, 9 or 16 numbers, a boolean or a png path, got null\n"
           "s.json: /parameters/b: error: expected an array of 2 to 4, 9 or 16 numbers, got 5 elements\n"
           "s.json: /parameters/c/1: error: expected a number, got string\n"
           "s.json: /parameters/d: error: expected a path, got an empty string\n"
           "s.json: /parameters/e: error: expected an array of 2 to 4, 9 or 16 numbers, got 1 element\n"
           "s.json: /parameters/f/1: error: expected true or false (the array's first element is a boolean), got number\n"),
    member("ParameterName", R"("parameters": {"1st": 1, "a/b": 2})",
           "s.json: /parameters/1st: error: parameter name '1st' is not an identifier\n"
           "s.json: /parameters/a~1b: error: parameter name 'a/b' is not an identifier\n"),
    // world
    member("WorldNotObject", R"("world": "identity")", "s.json: /world: error: expected an object, got string\n"),
    member("WorldUnknownKey", R"("world": {"rotate": [0, 0, 0]})",
           "s.json: /world/rotate: error: unknown key 'rotate' (expected one of: matrix, translate, rotate_deg, scale)\n"),
    member("MatrixLength", R"("world": {"matrix": [1, 0, 0, 0, 1, 0, 0, 0, 1]})",
           "s.json: /world/matrix: error: expected an array of 16 numbers, got 9 elements\n"),
    member("MatrixSingular", R"("world": {"matrix": [1, 2, 3, 0,  2, 4, 6, 0,  0, 0, 1, 0,  0, 0, 0, 1]})",
           "s.json: /world/matrix: error: the matrix is singular, so normals are undefined\n"),
    member("MatrixProjective", R"("world": {"matrix": [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 1, 0]})",
           "s.json: /world/matrix: error: the last row must be [0, 0, 0, 1] (an affine transform)\n"),
    member("MatrixAndTrs", R"("world": {"matrix": [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1], "scale": [1, 1, 1]})",
           "s.json: /world: error: 'matrix' cannot be combined with translate, rotate_deg or scale\n"),
    member("ScaleZero", R"("world": {"scale": [1, 0, 0]})",
           "s.json: /world/scale/1: error: scale must not be zero (normals would be undefined)\n"
           "s.json: /world/scale/2: error: scale must not be zero (normals would be undefined)\n"),
    member("TrsTypes", R"("world": {"translate": [0, 0], "rotate_deg": [0, "90", 0]})",
           "s.json: /world/translate: error: expected an array of 3 numbers, got 2 elements\n"
           "s.json: /world/rotate_deg/1: error: expected a number, got string\n"),
    // camera
    member("CameraNotObject", R"("camera": [0, 0, 5])", "s.json: /camera: error: expected an object, got array\n"),
    member("CameraMissingEyeAndProjection", R"("camera": {"target": [0, 0, 0]})",
           "s.json: /camera/eye: error: missing required key 'eye'\n"
           "s.json: /camera: error: missing 'orthographic' or 'perspective' (exactly one is required)\n"),
    member("CameraBothProjections", R"("camera": {"eye": [0, 0, 5], "orthographic": {}, "perspective": {}})",
           "s.json: /camera: error: 'orthographic' and 'perspective' cannot both be given\n"),
    member("CameraEyeIsTarget", R"("camera": {"eye": [1, 2, 3], "target": [1, 2, 3], "perspective": {}})",
           "s.json: /camera/eye: error: eye must differ from target\n"),
    member("CameraUpParallel", R"("camera": {"eye": [0, 5, 0], "perspective": {}})",
           "s.json: /camera/up: error: up must not be parallel to the view direction (target - eye)\n"),
    member("CameraUpZero", R"("camera": {"eye": [0, 0, 5], "up": [0, 0, 0], "perspective": {}})",
           "s.json: /camera/up: error: up must not be zero\n"),
    member("CameraNearFar", R"("camera": {"eye": [0, 0, 5], "perspective": {}, "near": 0, "far": -1})",
           "s.json: /camera/near: error: near must be positive, got 0\n"),
    member("CameraFarBeforeNear", R"("camera": {"eye": [0, 0, 5], "perspective": {}, "near": 2, "far": 2})",
           "s.json: /camera/far: error: far must be greater than near (2), got 2\n"),
    member("CameraFov", R"("camera": {"eye": [0, 0, 5], "perspective": {"fov_y_deg": 180}})",
           "s.json: /camera/perspective/fov_y_deg: error: fov_y_deg must be from 0.01 to 179 degrees, got 180\n"),
    member("CameraFovZero", R"("camera": {"eye": [0, 0, 5], "perspective": {"fov_y_deg": 0}})",
           "s.json: /camera/perspective/fov_y_deg: error: fov_y_deg must be from 0.01 to 179 degrees, got 0\n"),
    member("CameraHalfHeight", R"("camera": {"eye": [0, 0, 5], "orthographic": {"half_height": -1}})",
           "s.json: /camera/orthographic/half_height: error: half_height must be from 1e-6 to 1e6, got -1\n"),
    member("CameraProjectionKeys", R"("camera": {"eye": [0, 0, 5], "orthographic": {"fov_y_deg": 60}})",
           "s.json: /camera/orthographic/fov_y_deg: error: unknown key 'fov_y_deg' (expected one of: half_height)\n"),
    member("CameraUnknownKey", R"("camera": {"eye": [0, 0, 5], "fov": 60, "perspective": {}})",
           "s.json: /camera/fov: error: unknown key 'fov' (expected one of: eye, target, up, orthographic, "
           "perspective, near, far)\n"),
    // lights
    member("LightsNotArray", R"("lights": {"type": "point"})",
           "s.json: /lights: error: expected an array of lights, got object\n"),
    member("LightNotObject", R"("lights": ["sun"])", "s.json: /lights/0: error: expected a light object, got string\n"),
    member("LightType", R"("lights": [{"position": [0, 0, 1]}, {"type": "area"}, {"type": 3}])",
           "s.json: /lights/0/type: error: missing required key 'type'\n"
           "s.json: /lights/1/type: error: unknown light type 'area' (expected directional, point or spot)\n"
           "s.json: /lights/2/type: error: expected a string, got number\n"),
    member("LightMissingFields", R"("lights": [{"type": "directional"}, {"type": "point"}, {"type": "spot"}])",
           "s.json: /lights/0/direction: error: missing required key 'direction'\n"
           "s.json: /lights/1/position: error: missing required key 'position'\n"
           "s.json: /lights/2/direction: error: missing required key 'direction'\n"
           "s.json: /lights/2/position: error: missing required key 'position'\n"
           "s.json: /lights/2/cos_inner: error: missing required key 'cos_inner'\n"
           "s.json: /lights/2/cos_outer: error: missing required key 'cos_outer'\n"),
    member("LightZeroDirection", R"("lights": [{"type": "directional", "direction": [0, 0, 0]}])",
           "s.json: /lights/0/direction: error: direction must not be zero\n"),
    member("LightUnknownKey", R"("lights": [{"type": "point", "position": [0, 0, 1], "colour": [1, 1, 1]}])",
           "s.json: /lights/0/colour: error: unknown key 'colour' for a point light (expected one of: type, "
           "position, direction, cos_inner, cos_outer, diffuse, specular, attenuation)\n"),
    member("SpotCone", R"("lights": [{"type": "spot", "position": [0, 0, 3], "direction": [0, 0, -1],
                                     "cos_inner": 0.9, "cos_outer": 0.95}])",
           "s.json: /lights/0/cos_outer: error: cos_outer (0.95) must be less than cos_inner (0.9)\n"),
    member("SpotConeEqual", R"("lights": [{"type": "spot", "position": [0, 0, 3], "direction": [0, 0, -1],
                                          "cos_inner": 0.9, "cos_outer": 0.9}])",
           "s.json: /lights/0/cos_outer: error: cos_outer (0.9) must be less than cos_inner (0.9)\n"),
    member("SpotCosRange", R"("lights": [{"type": "spot", "position": [0, 0, 3], "direction": [0, 0, -1],
                                         "cos_inner": 1.5, "cos_outer": -2}])",
           "s.json: /lights/0/cos_inner: error: cos_inner must be between -1 and 1, got 1.5\n"
           "s.json: /lights/0/cos_outer: error: cos_outer must be between -1 and 1, got -2\n"),
    member("Attenuation", R"("lights": [{"type": "point", "position": [0, 0, 1], "attenuation": [1, -1, -0.5]},
                                       {"type": "point", "position": [0, 0, 1], "attenuation": [0, 0, 0]}])",
           "s.json: /lights/0/attenuation/1: error: attenuation must not be negative, got -1\n"
           "s.json: /lights/0/attenuation/2: error: attenuation must not be negative, got -0.5\n"
           "s.json: /lights/1/attenuation: error: attenuation must not be all zero (the light would be infinitely "
           "bright)\n"),
    member("LightColor", R"("lights": [{"type": "point", "position": [0, 0, 1], "diffuse": [1, 1], "specular": "white"}])",
           "s.json: /lights/0/diffuse: error: expected a color of 3 or 4 numbers (rgb or rgba), got 2 elements\n"
           "s.json: /lights/0/specular: error: expected a color of 3 or 4 numbers (rgb or rgba), got string\n"),
};
// clang-format on

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Document, SceneErrors, ::testing::ValuesIn(kDocumentCases), caseName);
INSTANTIATE_TEST_SUITE_P(Member, SceneErrors, ::testing::ValuesIn(kMemberCases), caseName);

TEST(SceneErrors, IndependentErrorsAreAllReportedInDocumentOrder) {
  // Errors in every part of the document; the camera and lights come before the material that is
  // wrong too, and each light is checked on its own.
  const std::string text = R"({
  "fenyx": 1,
  "camera": {"eye": [0, 0, 0], "orthographic": {"half_height": 0}, "near": -1},
  "lights": [
    {"type": "spot", "cos_outer": 0.99, "cos_inner": 0.5, "position": [0, 0, 1], "direction": [0, 0, -1],
     "colour": [1, 1, 1]},
    {"type": "directional", "direction": [0, 0, 0]},
    {"type": "point", "position": [0, 0, 1]}
  ],
  "material": 7,
  "mesh": "teapot",
  "world": {"scale": [0, 1, 1]},
  "width": 0,
  "height": 100000,
  "extra": true
})";
  EXPECT_EQ(
      diagnose(text, "scenes/bad.json"),
      "scenes/bad.json: /camera/eye: error: eye must differ from target\n"
      "scenes/bad.json: /camera/orthographic/half_height: error: half_height must be from 1e-6 to 1e6, got "
      "0\n"
      "scenes/bad.json: /camera/near: error: near must be positive, got -1\n"
      "scenes/bad.json: /lights/0/cos_outer: error: cos_outer (0.99) must be less than cos_inner (0.5)\n"
      "scenes/bad.json: /lights/0/colour: error: unknown key 'colour' for a spot light (expected one of: "
      "type, "
      "position, direction, cos_inner, cos_outer, diffuse, specular, attenuation)\n"
      "scenes/bad.json: /lights/1/direction: error: direction must not be zero\n"
      "scenes/bad.json: /material: error: expected a string, got number\n"
      "scenes/bad.json: /mesh: error: unknown mesh 'teapot' (expected plane, sphere, cube or a path to a "
      ".obj, .gltf or .glb file)\n"
      "scenes/bad.json: /world/scale/0: error: scale must not be zero (normals would be undefined)\n"
      "scenes/bad.json: /width: error: expected a positive integer, got 0\n"
      "scenes/bad.json: /height: error: height 100000 is larger than the maximum 16384\n"
      "scenes/bad.json: /extra: error: unknown key 'extra' (expected one of: fenyx, material, parameters, "
      "mesh, "
      "world, objects, camera, ambient, lights, width, height, background, post, time, output_encoding)\n");
}

TEST(SceneErrors, TooManyLightsAndLargeImagesAgainstLimits) {
  SceneLimits limits;
  limits.maxLights = 2;
  limits.maxImageDimension = 512;
  DiagnosticList diags;
  const std::string light = R"({"type": "point", "position": [0, 0, 1]})";
  EXPECT_FALSE(
      parseScene(withMembers(R"("lights": [)" + light + "," + light + "," + light + R"(], "height": 513)"),
                 "s.json", diags, limits));
  EXPECT_EQ(diags.format(),
            "s.json: /lights: error: too many lights: 3 (the limit is 2)\n"
            "s.json: /height: error: height 513 is larger than the maximum 512\n");
}

TEST(SceneErrors, MessagesStayOnOneLine) {
  // User text quoted in a message is escaped; the pointer is raw (formatDiagnostic escapes it).
  DiagnosticList diags;
  EXPECT_FALSE(parseScene(withMembers("\"bad\\nkey\\u0001\": 1"), "s.json", diags));
  ASSERT_EQ(diags.all().size(), 1u);
  EXPECT_EQ(diags.all()[0].pointer, "/bad\nkey\x01");
  EXPECT_EQ(diags.all()[0].message,
            "unknown key 'bad\\nkey\\u0001' (expected one of: fenyx, material, parameters, mesh, world, "
            "objects, camera, "
            "ambient, lights, width, height, background, post, time, output_encoding)");
  const std::string line = diags.format();
  EXPECT_EQ(line.find('\n'), line.size() - 1) << line;
  // Long text is cut.
  diags = {};
  EXPECT_FALSE(parseScene(withMembers("\"" + std::string(100, 'k') + "\": 1"), "s.json", diags));
  ASSERT_EQ(diags.all().size(), 1u);
  EXPECT_EQ(diags.all()[0].message.substr(0, 86), "unknown key '" + std::string(64, 'k') + "...' (exp");
}

TEST(SceneErrors, NestingIsLimited) {
  // The root object is level 1 and "comment" level 2; the 65th open bracket is refused.
  const std::string text = R"({"comment": )" + std::string(100, '[') + std::string(100, ']') + "}";
  std::string pointer = "/comment";
  for (int i = 0; i < 63; ++i) pointer += "/0";
  EXPECT_EQ(diagnose(text), "s.json: " + pointer + ": error: nesting is deeper than 64 levels\n");
  // 64 levels are fine (and, here, only the usual errors follow).
  const std::string ok = withMembers(R"("comment": )" + std::string(63, '[') + std::string(63, ']'));
  EXPECT_EQ(diagnose(ok), "");
}

TEST(SceneErrors, LargeObjectsStayFast) {
  // Thousands of members and errors in one object: linear work, not a search per member.
  std::string text = R"({"fenyx": 1, "material": "m.json", "camera": {"eye": [0, 0, 5], "orthographic": {}})";
  for (int i = 0; i < 50000; ++i) text += ", \"u" + std::to_string(i) + "\": 1";
  EXPECT_EQ(diagnose(text + ", \"u7\": 2}"), "s.json: /u7: error: duplicate key 'u7'\n");
  DiagnosticList diags;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(parseScene(text + "}", "s.json", diags));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
  ASSERT_EQ(diags.all().size(), 50000u);
  EXPECT_EQ(diags.all()[0].pointer, "/u0");
  EXPECT_EQ(diags.all()[49999].pointer, "/u49999");
}

TEST(SceneErrors, FileProblems) {
  TempDir dir;
  DiagnosticList diags;
  EXPECT_FALSE(loadScene(dir.file("none.json"), diags));
  EXPECT_FALSE(loadScene(dir.path().string(), diags));
  EXPECT_FALSE(loadScene(dir.write("empty.json", ""), diags));
  const std::string big = dir.write("big.json", "");
  std::filesystem::resize_file(big, kMaxSceneFileBytes + 1);
  EXPECT_FALSE(loadScene(big, diags));
  EXPECT_EQ(diags.format(), dir.file("none.json") + ": /: error: file not found\n" + dir.path().string() +
                                ": /: error: is a directory, not a file\n" + dir.file("empty.json") +
                                ": /: error: the document is empty\n" + dir.file("big.json") +
                                ": /: error: file is larger than 16 MiB\n");
}

TEST(SceneErrors, BrokenObjIsReportedAtMesh) {
  TempDir dir;
  dir.write("bad.obj", "v 0 0 0\nf 1 2 3\n");
  const std::string path = dir.write("s.json", withMembers(R"("mesh": "bad.obj")"));
  DiagnosticList diags;
  EXPECT_FALSE(loadScene(path, diags));
  EXPECT_EQ(diags.format(), path +
                                ": /mesh: error: cannot load mesh 'bad.obj': a face references a vertex, "
                                "normal or uv that does not exist\n");
}

TEST(SceneErrors, WrongTypesEverywhereNeverThrow) {
  // Every member replaced by each JSON type in turn: always diagnostics, never an exception or crash.
  const char* values[] = {"null", "true", "0", "-1", "1.5", "\"x\"", "[]", "[1, 2, 3]", "{}", "{\"a\": 1}"};
  const char* keys[] = {"fenyx",   "material", "parameters", "mesh",   "world",     "camera",
                        "ambient", "lights",   "width",      "height", "background"};
  for (const char* key : keys)
    for (const char* value : values) {
      const std::string text = withMembers("\"" + std::string(key) + "\": " + value);
      DiagnosticList diags;
      EXPECT_NO_THROW(parseScene(text, "s.json", diags)) << text;
    }
  const char* cameraKeys[] = {"eye", "target", "up", "orthographic", "perspective", "near", "far"};
  const char* lightKeys[] = {"type",      "position", "direction", "cos_inner",
                             "cos_outer", "diffuse",  "specular",  "attenuation"};
  for (const char* value : values) {
    for (const char* key : cameraKeys) {
      DiagnosticList diags;
      EXPECT_NO_THROW(parseScene(withMembers(R"("camera": {"eye": [0, 0, 5], "perspective": {}, ")" +
                                             std::string(key) + "\": " + value + "}"),
                                 "s.json", diags));
    }
    for (const char* key : lightKeys) {
      DiagnosticList diags;
      EXPECT_NO_THROW(
          parseScene(withMembers(R"("lights": [{"type": "spot", "position": [0, 0, 1], )"
                                 R"("direction": [0, 0, -1], "cos_inner": 0.9, "cos_outer": 0.5, ")" +
                                 std::string(key) + "\": " + value + "}]"),
                     "s.json", diags));
    }
  }
}

}  // namespace
}  // namespace fenyx
