// Nothing injected (docs/reliability.md): user strings reach generated code only as validated
// identifiers, numbers are printed exactly (round trip) and nothing depends on the locale.
#include <gtest/gtest.h>

#include <cfloat>
#include <clocale>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <locale>
#include <random>

#include "backend/printer.h"
#include "driver/compile.h"
#include "frontend/build_ir.h"
#include "frontend/graph_document.h"
#include "frontend/type_check.h"
#include "scene/scene.h"
#include "support.h"

namespace fenyx::reliability {
namespace {

std::string allOutputs(const CompiledMaterial& m) {
  auto bytes = [](const std::vector<uint32_t>& w) {
    return std::string(reinterpret_cast<const char*>(w.data()), w.size() * 4);
  };
  return m.source(Stage::Vertex, Language::Glsl) + "\n--\n" + m.source(Stage::Fragment, Language::Glsl) +
         "\n--\n" + m.source(Stage::Vertex, Language::Hlsl) + "\n--\n" +
         m.source(Stage::Fragment, Language::Hlsl) + "\n--\n" + m.layoutJson + "\n--\n" +
         bytes(m.spirv(Stage::Vertex, Language::Glsl)) + bytes(m.spirv(Stage::Fragment, Language::Glsl)) +
         bytes(m.spirv(Stage::Vertex, Language::Hlsl)) + bytes(m.spirv(Stage::Fragment, Language::Hlsl));
}

CompileResult compileText(const std::string& text, const std::string& path,
                          const CompileOptions& options = {}) {
  CompileResult r;
  std::optional<GraphDoc> g = parseGraph(text, path, r.diags);
  std::optional<GraphTyping> t;
  if (g) t = typeCheck(*g, r.diags);
  if (!t) {
    r.status = Status::InputError;
    return r;
  }
  Material m = makeMaterial(std::move(*g), std::move(*t));
  return compileMaterial(m, options);
}

// Numbers that are hard to print: fractions, extremes, subnormals, negative zero, integers past 2^24.
const char* kNumbersGraph = R"({
  "fenyx": 1, "name": "numbers",
  "description": "*/ #error injected \n } void main() { ",
  "comment": "\"); discard; //",
  "nodes": {
    "a": { "op": "parameter", "type": "float4", "default": [0.1, 1e-45, 3.4028234663852886e38, -0.0] },
    "b": { "op": "constant", "value": [1.0000001, 16777217, 0.3333333432674408, -2.5e-8] },
    "c": { "op": "constant", "value": [1234567.875, 1e-38, 6.02214076e23, 0.5] },
    "t": { "op": "parameter", "type": "texture2d", "default": "x*/\n#error injected\".png", "comment": "#error" },
    "uv": { "op": "texcoord" },
    "s": { "op": "sample", "inputs": { "texture": "t", "uv": "uv" } },
    "m": { "op": "multiply", "inputs": { "a": "b", "b": "c" } },
    "n": { "op": "add", "inputs": { "a": "m", "b": "a" } },
    "o": { "op": "add", "inputs": { "a": "n", "b": "s" } },
    "u": { "op": "unlit", "inputs": { "color": "o" } }
  },
  "output": "u"
})";

TEST(Injection, UserTextReachesNoSource) {
  CompileOptions options;
  options.optimize = false;
  CompileResult r = compileText(kNumbersGraph, "numbers.json", options);
  ASSERT_TRUE(r.output) << r.diags.format();
  for (const std::string* s :
       {&r.output->source(Stage::Vertex, Language::Glsl), &r.output->source(Stage::Fragment, Language::Glsl),
        &r.output->source(Stage::Vertex, Language::Hlsl),
        &r.output->source(Stage::Fragment, Language::Hlsl)}) {
    EXPECT_EQ(s->find("injected"), std::string::npos) << *s;
    EXPECT_EQ(s->find("discard"), std::string::npos) << *s;
    for (char c : *s) EXPECT_TRUE(c == '\n' || (c >= 0x20 && c < 0x7f)) << int(c);
  }
  // The texture's path is for the engine, in layout.json only, as an escaped JSON string.
  EXPECT_EQ(r.output->layoutJson.find("#error injected\""), std::string::npos) << r.output->layoutJson;
}

TEST(Injection, IdentifiersAreValidated) {
  // Every place a name comes from: the material name, node ids, parameter ids. Each is refused.
  for (const char* bad : {"a b", "a;b", "1a", "a-b", "", "a\\nb", "a/*", "\\u00e9"}) {
    const std::string name =
        std::string("{\"fenyx\":1,\"name\":\"") + bad +
        "\",\"nodes\":{\"c\":{\"op\":\"constant\",\"value\":[1,1,1,1]}},\"output\":\"c\"}";
    DiagnosticList d1;
    EXPECT_FALSE(parseGraph(name, "g.json", d1)) << bad;
    const std::string node =
        std::string("{\"fenyx\":1,\"name\":\"g\",\"nodes\":{\"") + bad +
        "\":{\"op\":\"parameter\",\"type\":\"float4\"},\"u\":{\"op\":\"unlit\",\"inputs\":"
        "{\"color\":\"" +
        bad + "\"}}},\"output\":\"u\"}";
    DiagnosticList d2;
    EXPECT_FALSE(parseGraph(node, "g.json", d2)) << bad;
  }
  // A file stem that is no identifier is made one.
  DiagnosticList d;
  std::optional<GraphDoc> g =
      parseGraph("{\"fenyx\":1,\"nodes\":{\"c\":{\"op\":\"constant\",\"value\":[1,1,1,1]}},\"output\":\"c\"}",
                 "dir/9 a;b*/.json", d);
  ASSERT_TRUE(g) << d.format();
  EXPECT_TRUE(isIdentifier(g->name)) << g->name;
}

TEST(Injection, NumbersRoundTrip) {
  auto roundTrips = [](float f) {
    const std::string s = floatLiteral(f);
    EXPECT_NE(s.find_first_of(".e"), std::string::npos) << s;
    EXPECT_EQ(s.find(','), std::string::npos) << s;
    char* end = nullptr;
    const float back = std::strtof(s.c_str(), &end);
    EXPECT_EQ(*end, '\0') << s;
    EXPECT_EQ(std::memcmp(&back, &f, sizeof f), 0) << s << " reads back as " << back;
  };
  for (float f : {0.0f, -0.0f, 0.1f, 1.0f / 3.0f, FLT_MAX, -FLT_MAX, FLT_MIN, FLT_TRUE_MIN, 16777216.0f,
                  16777218.0f, 1e-7f, 1.0000001f, 6.02214076e23f, 123456789.0f})
    roundTrips(f);
  std::mt19937 random(12345);
  std::uniform_int_distribution<uint32_t> bits;
  for (int i = 0; i < 20000; ++i) {
    uint32_t b = bits(random);
    float f;
    std::memcpy(&f, &b, sizeof f);
    if (std::isfinite(f)) roundTrips(f);
  }
}

// A locale whose decimal point is a comma and which groups thousands, for C++ streams only.
struct CommaPunct : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

// A named C locale with a decimal comma: an installed one, else one made with localedef into a
// temporary folder found through LOCPATH. Empty when neither is possible.
std::string commaLocale(TempDir& dir) {
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "ru_RU.UTF-8", "nl_NL.UTF-8"}) {
    if (std::setlocale(LC_ALL, name)) {
      std::setlocale(LC_ALL, "C");
      return name;
    }
  }
  if (!fs::exists("/usr/share/i18n/locales/de_DE")) return {};
  for (const char* localedef : {"/usr/bin/localedef", "/usr/sbin/localedef"}) {
    if (!fs::exists(localedef)) continue;
    ChildResult r = run({localedef, "-i", "de_DE", "-f", "UTF-8", (dir / "de_DE.UTF-8").string()});
    if (!fs::exists(dir / "de_DE.UTF-8")) continue;
    ::setenv("LOCPATH", dir.path().c_str(), 1);
    if (std::setlocale(LC_ALL, "de_DE.UTF-8")) {
      std::setlocale(LC_ALL, "C");
      return "de_DE.UTF-8";
    }
  }
  return {};
}

struct Outputs {
  std::vector<std::string> compiled;
  std::string diagnostics;
  std::vector<double> sceneNumbers;
};

Outputs everything() {
  Outputs o;
  for (const fs::path& g : exampleGraphs()) {
    CompileResult r = compileFile(g.string(), {});
    o.compiled.push_back(r.output ? allOutputs(*r.output) : r.diags.format());
  }
  CompileResult numbers = compileText(kNumbersGraph, "numbers.json");
  o.compiled.push_back(numbers.output ? allOutputs(*numbers.output) : numbers.diags.format());
  DiagnosticList d;
  parseGraph(
      "{\"fenyx\":1,\"nodes\":{\"k\":{\"op\":\"constant\",\"value\":[1.5e39, 2500000.5]},"
      "\"a\":{\"op\":\"add\",\"inputs\":{\"a\":\"2.5\",\"b\":\"1e3\"}}},\"output\":\"k\"}",
      "n.json", d);
  o.diagnostics = d.format();
  DiagnosticList sd;
  std::optional<Scene> s = parseScene(
      "{\"fenyx\":1,\"material\":\"m.json\",\"camera\":{\"eye\":[0.5,1.25,5.75],\"orthographic\":"
      "{\"half_height\":1.5}},\"lights\":[{\"type\":\"spot\",\"position\":[0,0,2.5],\"direction\":[0,0,-1],"
      "\"cos_inner\":0.95,\"cos_outer\":0.9}],\"ambient\":[0.125,0.25,0.5],\"width\":3,\"height\":2}",
      "s.json", sd);
  if (s)
    o.sceneNumbers = {s->camera.eye[0],     s->camera.eye[1],        s->camera.eye[2],
                      s->camera.halfHeight, s->lights[0].cosInner,   s->lights[0].cosOuter,
                      s->ambient[0],        s->lights[0].position[2]};
  else
    o.diagnostics += sd.format();
  return o;
}

void expectSame(const Outputs& a, const Outputs& b, const std::string& what) {
  ASSERT_EQ(a.compiled.size(), b.compiled.size());
  for (size_t i = 0; i < a.compiled.size(); ++i)
    EXPECT_TRUE(a.compiled[i] == b.compiled[i]) << what << ", output " << i;
  EXPECT_EQ(a.diagnostics, b.diagnostics) << what;
  EXPECT_EQ(a.sceneNumbers, b.sceneNumbers) << what;
}

TEST(Injection, NoLocaleDependence) {
  const Outputs classic = everything();
  ASSERT_FALSE(classic.sceneNumbers.empty()) << classic.diagnostics;
  // As written in the document (docs/reliability.md section 7), whatever the locale.
  EXPECT_NE(classic.diagnostics.find("number 1.5e39 is out of range"), std::string::npos)
      << classic.diagnostics;
  EXPECT_NE(classic.diagnostics.find("the string '2.5' (write numbers without quotes)"), std::string::npos)
      << classic.diagnostics;
  // The C++ global locale (what new streams imbue) with a decimal comma and digit grouping.
  std::locale::global(std::locale(std::locale::classic(), new CommaPunct));
  expectSame(classic, everything(), "C++ comma locale");
  std::locale::global(std::locale::classic());
  // A real named locale: sets the C library's LC_NUMERIC too (printf, strtod).
  TempDir dir;
  const std::string name = commaLocale(dir);
  if (name.empty()) GTEST_SKIP() << "no locale with a decimal comma is installed or can be made";
  std::locale::global(std::locale(name));
  ASSERT_STREQ(std::localeconv()->decimal_point, ",");
  const Outputs comma = everything();
  std::locale::global(std::locale::classic());
  std::setlocale(LC_ALL, "C");
  expectSame(classic, comma, name);
  // And the CLI run in that locale.
  TempDir a, b;
  const std::string graph = (kSourceDir / "graphs" / "procedural.json").string();
  ChildOptions o;
  o.env = {{"LC_ALL", name}, {"LANG", name}};
  if (const char* locpath = std::getenv("LOCPATH")) o.env.push_back({"LOCPATH", std::string(locpath)});
  ASSERT_EQ(run({kFenyx, "compile", graph, "-o", a.path().string()}).exitCode, 0);
  ASSERT_EQ(run({kFenyx, "compile", graph, "-o", b.path().string()}, o).exitCode, 0);
  EXPECT_TRUE(readDir(a.path()) == readDir(b.path()));
}

}  // namespace
}  // namespace fenyx::reliability
