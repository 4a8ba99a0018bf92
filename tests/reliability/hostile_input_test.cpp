// Round 2, hostile but honest input (docs/reliability.md section 7): values that were silently
// read as something else (OBJ indices wrapping at 2^32, "nan" read as 0, data after a NUL byte),
// a polygon triangulated in quadratic time, messages that quoted raw bytes or printed a number
// other than the one written, and scenes whose extreme but accepted values lost float precision.
#include <gtest/gtest.h>

#include <algorithm>

#include "base/diagnostics.h"
#include "frontend/graph_document.h"
#include "image/png.h"
#include "scene/meshes.h"
#include "scene/scene.h"
#include "support.h"

namespace fenyx::reliability {
namespace {

// loadObj on `text`; returns the error ("" when it loaded).
std::string objError(const std::string& text, Mesh* out = nullptr) {
  TempDir dir;
  writeFile(dir / "m.obj", text);
  Mesh mesh;
  std::string error;
  if (loadObj((dir / "m.obj").string(), mesh, error)) {
    if (out) *out = std::move(mesh);
    return {};
  }
  // The file name is the temporary folder's; keep only what follows it.
  const std::string prefix = (dir / "m.obj").string();
  return error.rfind(prefix, 0) == 0 ? "m.obj" + error.substr(prefix.size()) : error;
}

const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

TEST(HostileInput, ObjIndexBeyondIntIsAnErrorNotAWrap) {
  EXPECT_EQ(objError(std::string(kTriangle) + "f 4294967297 4294967298 4294967299\n"),
            "m.obj:4: value 1 of the line has an index out of range (at most 2147483647 in magnitude)");
  EXPECT_EQ(objError(std::string(kTriangle) + "f 1/1 2/2 3/18446744073709551617\n"),
            "m.obj:4: value 3 of the line has an index out of range (at most 2147483647 in magnitude)");
  EXPECT_EQ(objError(std::string(kTriangle) + "f -4294967295 2 3\n"),
            "m.obj:4: value 1 of the line has an index out of range (at most 2147483647 in magnitude)");
  EXPECT_EQ(objError(std::string(kTriangle) + "f 1 2 x3\n"),
            "m.obj:4: value 3 of the line has an index that is not an integer");
  EXPECT_EQ(objError(std::string(kTriangle) + "f 1 2 3/1/1/1\n"),
            "m.obj:4: value 3 of the line has more than three indices");
  EXPECT_EQ(objError(std::string(kTriangle) + "f 1 2 3\n"), "") << "the ordinary face still loads";
}

TEST(HostileInput, ObjNonFiniteNumbersAreErrors) {
  EXPECT_EQ(objError("v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
            "m.obj:1: value 1 of the line is not a finite decimal number (nan, inf or no number at all)");
  EXPECT_EQ(objError("v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n"),
            "m.obj:2: value 1 of the line is not a finite decimal number (nan, inf or no number at all)");
  EXPECT_EQ(objError(std::string(kTriangle) + "vn 0 -infinity 1\nf 1//1 2//1 3//1\n"),
            "m.obj:4: value 2 of the line is not a finite decimal number (nan, inf or no number at all)");
  EXPECT_EQ(objError(std::string(kTriangle) + "vt 0.5 abc\nf 1/1 2/1 3/1\n"),
            "m.obj:4: value 2 of the line is not a finite decimal number (nan, inf or no number at all)");
  EXPECT_EQ(objError("v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
            "m.obj:1: value 1 of the line is out of range (the largest is about 3.4e38)");
  // What tinyobjloader reads and fenyx accepted before still loads: signs, exponents, comments.
  EXPECT_EQ(objError("v +1.5e-3 -0 .5 # a comment\nv 1. 0 0\nv 0 1 0\n# f 1 nan\nf 1 2 3\n"), "");
}

// A 100,000-corner polygon took 26 s in tinyobjloader's ear clipping. Faces are now triangulated
// by fenyx in linear time, and a face has at most 255 corners (tinyobjloader counts them in a byte).
TEST(HostileInput, HugePolygonIsRefusedAtOnce) {
  std::string text;
  const int n = 100000;
  for (int i = 0; i < n; ++i) text += "v " + std::to_string(i % 97) + " " + std::to_string(i % 89) + " 0\n";
  text += "f";
  for (int i = 1; i <= n; ++i) text += " " + std::to_string(i);
  text += "\n";
  EXPECT_EQ(objError(text), "m.obj:100001: a face has 100000 corners, more than the limit of 255");
}

// Triangles, quads and convex polygons give the triangles they gave before: a triangle as it is, a
// quad split along its shorter diagonal, a larger polygon as a fan from its first corner.
TEST(HostileInput, PolygonsAreTriangulatedAsBefore) {
  auto positions = [](const Mesh& m) {
    std::vector<std::array<float, 2>> out;
    for (const Vertex& v : m.vertices) out.push_back({v.position[0], v.position[1]});
    return out;
  };
  Mesh quad;
  // Diagonal 1-3 ((0,0) to (3,1)) is longer than 2-4: split as [1,2,4], [2,3,4].
  ASSERT_EQ(objError("v 0 0 0\nv 1 0 0\nv 3 1 0\nv 0 1 0\nf 1 2 3 4\n", &quad), "");
  EXPECT_EQ(positions(quad),
            (std::vector<std::array<float, 2>>{{0, 0}, {1, 0}, {0, 1}, {1, 0}, {3, 1}, {0, 1}}));
  Mesh quad2;
  ASSERT_EQ(objError("v 0 0 0\nv 3 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", &quad2), "");
  EXPECT_EQ(positions(quad2),
            (std::vector<std::array<float, 2>>{{0, 0}, {3, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}}));
  // A regular 255-gon: 253 triangles, a fan from the first corner, all facing +z.
  std::string text;
  for (int i = 0; i < 255; ++i) {
    const double a = 2 * 3.141592653589793 * i / 255;
    text += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
  }
  text += "f";
  for (int i = 1; i <= 255; ++i) text += " " + std::to_string(i);
  Mesh fan;
  ASSERT_EQ(objError(text + "\n", &fan), "");
  ASSERT_EQ(fan.vertices.size(), 3u * 253u);
  for (size_t t = 0; t < 253; ++t) {
    EXPECT_FLOAT_EQ(fan.vertices[3 * t].position[0], 1.0f) << t;
    EXPECT_NEAR(fan.vertices[3 * t].normal[2], 1.0f, 1e-6) << t;
  }
}

TEST(HostileInput, DataAfterANulByteIsRefused) {
  const std::string graph = readFile(kSourceDir / "graphs" / "seed_phong.json");
  DiagnosticList g;
  EXPECT_FALSE(parseGraph(graph + std::string("\0{\"garbage\": 1}", 15), "g.json", g));
  EXPECT_TRUE(hasError(g, "", "a NUL byte")) << g.format();
  EXPECT_EQ(g.errorCount(), 1u) << g.format();
  const std::string scene =
      R"({"fenyx": 1, "material": "m.json", "camera": {"eye": [0, 0, 4], "perspective": {}}})";
  DiagnosticList s;
  EXPECT_TRUE(parseScene(scene, "s.json", s)) << s.format();
  EXPECT_FALSE(parseScene(scene + std::string("\0trailing", 9), "s.json", s));
  EXPECT_TRUE(
      hasError(s, "", "invalid JSON at line 1, column " + std::to_string(scene.size() + 1) + ": a NUL byte"))
      << s.format();
  // Through the CLI: exit 1, one line.
  TempDir dir;
  writeFile(dir / "g.json", graph + std::string("\0", 1) + "trailing");
  const ChildResult r = run({kFenyx, "check", (dir / "g.json").string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("a NUL byte"), std::string::npos) << r.err;
}

// True when `s` is well-formed UTF-8 (what a terminal or a log viewer can show).
bool validUtf8(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    for (size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return false;
    i += n;
  }
  return true;
}

TEST(HostileInput, BytesThatAreNotUtf8AreEscapedInDiagnostics) {
  EXPECT_EQ(formatDiagnostic(
                {Severity::Error, "a\xff.json", "/x", "bad \xfe\xff and \xc3\xa9 and \xed\xa0\x80", {}}),
            "a\\xff.json: /x: error: bad \\xfe\\xff and \xc3\xa9 and \\xed\\xa0\\x80");
  EXPECT_EQ(escapeDiagnosticText("\xe2\x82"), "\\xe2\\x82") << "a truncated sequence";
  EXPECT_EQ(escapeDiagnosticText("\xc0\xaf"), "\\xc0\\xaf") << "an overlong '/'";
  // A UTF-16 file (with its byte order mark) and a Latin-1 file, as a graph and as a scene.
  TempDir dir;
  const std::string utf16("\xff\xfe{\0\"\0f\0\"\0", 10);
  writeFile(dir / "utf16.json", utf16);
  writeFile(dir / "latin1.json", "{\"fenyx\": 1, \"nodes\": {\"caf\xe9\": 1}}");
  for (const char* name : {"utf16.json", "latin1.json"}) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{kFenyx, "check", (dir / name).string()},
          std::vector<std::string>{kFenyx, "render", (dir / name).string(), "--via", "cpu", "-o",
                                   (dir / "x.png").string()}}) {
      const ChildResult r = run(args);
      EXPECT_EQ(r.exitCode, 1) << r.err;
      EXPECT_TRUE(validUtf8(r.err)) << r.err;
      EXPECT_FALSE(r.err.empty());
      if (std::string(name) == "utf16.json") {
        EXPECT_NE(r.err.find("the file is UTF-16"), std::string::npos) << r.err;
      }
    }
  }
}

TEST(HostileInput, TruncatedPngSaysWhy) {
  TempDir dir;
  Image img;
  img.width = img.height = 64;
  for (uint32_t i = 0; i < 64 * 64; ++i)
    img.rgba.insert(img.rgba.end(), {uint8_t(i * 7), uint8_t(i * 13), uint8_t(i >> 4), 255});
  std::string error;
  ASSERT_TRUE(writePng((dir / "full.png").string(), img, error)) << error;
  const std::string bytes = readFile(dir / "full.png");
  for (size_t keep : {bytes.size() / 2, bytes.size() - 12, size_t(40)}) {
    writeFile(dir / "cut.png", bytes.substr(0, keep));
    Image out;
    EXPECT_FALSE(readPng((dir / "cut.png").string(), out, error));
    EXPECT_EQ(error.find("()"), std::string::npos) << keep << ": " << error;
    EXPECT_NE(error.find("truncated"), std::string::npos) << keep << ": " << error;
  }
}

TEST(HostileInput, OutOfRangeNumberIsPrintedAsWritten) {
  DiagnosticList d;
  EXPECT_FALSE(parseGraph(R"({"fenyx": 1, "nodes": {"c": {"op": "constant", "value": 3.402824e38},
      "s": {"op": "surface", "diffuse": "c"}}, "output": "s"})",
                          "g.json", d));
  EXPECT_TRUE(hasError(d, "/nodes/c/value", "number 3.402824e38 is out of range for float")) << d.format();
  DiagnosticList big;
  EXPECT_FALSE(parseGraph(
      R"({"fenyx": 1, "nodes": {"c": {"op": "constant", "value": 1E+39}}, "output": "c"})", "g.json", big));
  EXPECT_TRUE(hasError(big, "/nodes/c/value", "number 1E+39 is out of range")) << big.format();
}

// The extremes that rendered 255/255 apart on the CPU and GPU paths, and the edges of the ranges.
TEST(HostileInput, ScenesBeyondFloatPrecisionAreRefused) {
  auto scene = [](const std::string& camera, const std::string& world) {
    return R"({"fenyx": 1, "material": "m.json", "camera": )" + camera +
           (world.empty() ? "" : ", \"world\": " + world) + "}";
  };
  const std::string persp = R"({"eye": [0, 0, 4], "perspective": {"fov_y_deg": 45}})";
  struct Case {
    std::string text, pointer, message;
  };
  const std::vector<Case> refused = {
      {scene(persp, R"({"scale": [1e9, 1e9, 1e9]})"), "/world/scale/0", "scale must be from 1e-6 to 1e6"},
      {scene(persp, R"({"matrix": [1e9,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]})"), "/world/matrix",
       "scales model axis x by 1e+09"},
      {scene(persp, R"({"translate": [0, 2e6, 0]})"), "/world/translate/1", "at most 1e6"},
      {scene(R"({"eye": [0, 0, 4], "orthographic": {"half_height": 1e-30}})", ""),
       "/camera/orthographic/half_height", "half_height must be from 1e-6 to 1e6"},
      {scene(R"({"eye": [0, 0, 4], "perspective": {}, "near": 1e-9, "far": 1e9})", ""), "/camera/near",
       "near must be at least 1e-6"},
      {scene(R"({"eye": [0, 0, 4], "perspective": {}, "near": 0.001, "far": 1e5})", ""), "/camera/far",
       "far must be at most 1e6 times near"},
      {scene(R"({"eye": [0, 0, 4], "perspective": {"fov_y_deg": 1e-9}})", ""),
       "/camera/perspective/fov_y_deg", "fov_y_deg must be from 0.01 to 179 degrees"},
      {scene(R"({"eye": [0, 0, 4], "perspective": {"fov_y_deg": 179.5}})", ""),
       "/camera/perspective/fov_y_deg", "from 0.01 to 179"},
  };
  for (const Case& c : refused) {
    DiagnosticList d;
    EXPECT_FALSE(parseScene(c.text, "s.json", d)) << c.text;
    EXPECT_TRUE(hasError(d, c.pointer, c.message)) << c.text << "\n" << d.format();
  }
  for (const std::string& ok :
       {scene(persp, R"({"scale": [1e-6, 1, 1e6], "translate": [1e6, 0, -1e6]})"),
        scene(R"({"eye": [0, 0, 4], "orthographic": {"half_height": 1e-6}})", ""),
        scene(R"({"eye": [0, 0, 4], "perspective": {"fov_y_deg": 179}, "near": 1e-6, "far": 1})", ""),
        scene(R"({"eye": [0, 0, 4], "perspective": {"fov_y_deg": 0.01}, "near": 0.01, "far": 1e4})", "")}) {
    DiagnosticList d;
    EXPECT_TRUE(parseScene(ok, "s.json", d)) << ok << "\n" << d.format();
  }
}

// The ranges (and the path policy) leave every example scene as it was.
TEST(HostileInput, ExampleScenesStillLoad) {
  size_t count = 0;
  for (const fs::path& scene : testcommon::exampleFiles(kSourceDir, testcommon::Examples::Scenes)) {
    DiagnosticList d;
    EXPECT_TRUE(loadScene(scene.string(), d)) << scene << "\n" << d.format();
    ++count;
  }
  EXPECT_GE(count, 11u);
}

}  // namespace
}  // namespace fenyx::reliability
