// `fenyx gallery` in a browser (issue 16 item 6). The CLI writes the gallery of every graph in
// graphs/ plus a graph with three errors; tests/web/driver.js opens each page from file:// in
// Debian's Chromium (headless, WebGL 2 on SwiftShader) and reports what the page shows and does.
// What the tests expect comes from elsewhere: the node ids from the graph documents, the owner of a
// line of generated code from the code's own comments ("// graph node #K (op...)", K the node's
// place in the document), the errors from `fenyx check`. A screenshot of every page is left in
// the build folder (tests/gallery/gallery/NAME.png) for review.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "test_common.h"

namespace fenyx::gallerytest {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Three errors on three nodes: a type mismatch, an unknown op, a reference to no node.
constexpr const char kBroken[] = R"({
  "fenyx": 1,
  "nodes": {
    "kd": { "op": "parameter", "type": "float4", "default": [0.8, 0.2, 0.1, 1] },
    "n": { "op": "world_normal" },
    "tint": { "op": "multiply", "inputs": { "a": "kd", "b": "n" } },
    "wobble": { "op": "no_such_op" },
    "surface": { "op": "phong", "inputs": { "diffuseColor": "tint", "specularPower": "missing" } }
  },
  "output": "surface"
}
)";

std::vector<std::string> exampleGraphs() {
  std::vector<std::string> graphs;
  for (const fs::path& p : testcommon::exampleFiles(FENYX_SOURCE_DIR, testcommon::Examples::Graphs))
    graphs.push_back(p.string());
  return graphs;
}

std::string stemOf(const std::string& path) {
  return fs::path(path).stem().string();
}

bool haveDot() {
  for (const char* dir : {"/usr/bin", "/usr/local/bin", "/bin"})
    if (fs::exists(fs::path(dir) / "dot")) return true;
  return false;
}

// Why the browser tests cannot run here, or "".
std::string missingTool() {
  const fs::path web = fs::path(FENYX_SOURCE_DIR) / "tests" / "web";
  if (!fs::exists("/usr/bin/chromium")) return "no Chromium (/usr/bin/chromium, Debian package chromium)";
  if (!fs::path(FENYX_NODE).is_absolute()) return "no Node.js (node, Debian package nodejs)";
  if (!fs::exists(web / "node_modules" / "puppeteer-core"))
    return "no puppeteer-core in tests/web/node_modules (npm ci in tests/web)";
  if (!haveDot()) return "no Graphviz dot (Debian package graphviz)";
  return "";
}

// The gallery of every example graph and of the broken one, written once and driven in one
// browser: every page's report, or why there is none. The tests share it (they run in one process:
// tests/gallery/CMakeLists.txt), so Chromium starts once, not once per page.
struct GalleryRun {
  std::string skipped;
  std::string failure;                  // the CLI or the driver failed
  std::map<std::string, json> reports;  // by page (the graph's stem)
};

const GalleryRun& galleryRun() {
  static const GalleryRun run = [] {
    GalleryRun r;
    r.skipped = missingTool();
    if (!r.skipped.empty()) return r;
    static testcommon::TempDir site;
    const std::string broken = (site / "broken.json").string();
    testcommon::writeFile(broken, kBroken);
    std::vector<std::string> graphs = exampleGraphs();
    graphs.push_back(broken);
    std::vector<std::string> cli{FENYX_CLI, "gallery"};
    cli.insert(cli.end(), graphs.begin(), graphs.end());
    cli.insert(cli.end(), {"-o", (site / "out").string()});
    const testcommon::ProcessResult made = testcommon::run(cli);
    if (made.exitCode != 0) {
      r.failure = "fenyx gallery exited with " + std::to_string(made.exitCode) + ": " + made.err;
      return r;
    }
    fs::create_directories(FENYX_GALLERY_SHOTS);
    std::vector<std::string> driver{FENYX_NODE,
                                    (fs::path(FENYX_SOURCE_DIR) / "tests" / "web" / "driver.js").string(),
                                    "gallery", FENYX_GALLERY_SHOTS};
    for (const std::string& g : graphs) driver.push_back((site / "out" / (stemOf(g) + ".html")).string());
    const testcommon::ProcessResult p = testcommon::run(driver);
    if (p.exitCode == 2) {
      r.skipped = "the driver found no browser: " + p.err;
    } else if (p.exitCode != 0) {
      r.failure = "the driver failed: " + p.out + p.err;
    } else {
      for (const std::string& g : graphs)
        r.reports[stemOf(g)] =
            json::parse(testcommon::readFile(fs::path(FENYX_GALLERY_SHOTS) / (stemOf(g) + ".json")));
    }
    return r;
  }();
  return run;
}

// The report of one graph's page, or a skip or failure.
#define FENYX_GALLERY_REPORT(report, graph)                 \
  const GalleryRun& run = galleryRun();                     \
  if (!run.skipped.empty()) GTEST_SKIP() << run.skipped;    \
  ASSERT_TRUE(run.failure.empty()) << run.failure;          \
  ASSERT_TRUE(run.reports.count(stemOf(graph))) << (graph); \
  const json& report = run.reports.at(stemOf(graph));       \
  ASSERT_TRUE(report["pageErrors"].empty()) << report["pageErrors"].dump();

// In document order: a node's place is what the generated code's comments number.
nlohmann::ordered_json graphDocument(const std::string& path) {
  return nlohmann::ordered_json::parse(testcommon::readFile(path));
}

// Every node of the graph is in the picture with a thumbnail (a post-process graph: none, each
// saying why), and the screenshot was written.
void everyNodeHasAThumbnail(const std::string& graph, const json& report) {
  const std::string page = stemOf(graph);
  const nlohmann::ordered_json doc = graphDocument(graph);
  const bool postProcess = doc.value("kind", "") == "post_process";
  std::vector<std::string> want, got;
  for (const auto& [id, node] : doc["nodes"].items()) want.push_back(id);
  for (const json& n : report["nodes"]) {
    got.push_back(n["id"]);
    if (postProcess) {
      EXPECT_FALSE(n["thumbnail"].get<bool>()) << n["id"];
      EXPECT_NE(n["note"].get<std::string>(), "") << n["id"];
    } else {
      EXPECT_TRUE(n["thumbnail"].get<bool>()) << n["id"] << ": " << n["note"];
    }
    EXPECT_TRUE(n["errors"].empty()) << n["id"];
  }
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, want);
  EXPECT_TRUE(fs::exists(fs::path(FENYX_GALLERY_SHOTS) / (page + ".png")));
}

// Hovering node K highlights lines, and each one holding code is under the comment that names
// "graph node #K"; every node the code comments on highlights something.
void hoveringANodeHighlightsItsLines(const std::string& graph, const json& report) {
  const nlohmann::ordered_json doc = graphDocument(graph);
  std::map<std::string, int> place;
  for (const auto& [id, node] : doc["nodes"].items()) place[id] = int(place.size());
  const json& sources = report["sources"];
  const std::regex comment(R"(^\s*// graph node #(\d+) \()");
  const std::regex declaration(R"(^\s*\w+ (t\d+_\w+) = )"), accumulation(R"(^\s*(t\d+_\w+) \+= )");
  // Per source and line, the node the nearest comment above (or on) it names, or -1; a line that
  // adds to a light_sum's temporary (`t1_light_sum += ...`) is the node that declared it.
  std::vector<std::vector<int>> owner;
  std::set<int> commented;
  for (const json& source : sources) {
    std::vector<int> o;
    std::map<std::string, int> declaredBy;
    int current = -1;
    for (const json& line : source) {
      const std::string text = line;
      std::smatch m;
      if (std::regex_search(text, m, comment)) current = std::stoi(m[1]);
      if (!text.empty() && text.find_first_not_of(" {}") == std::string::npos) current = -1;
      int lineOwner = current;
      if (std::regex_search(text, m, declaration)) declaredBy[m[1]] = current;
      if (std::regex_search(text, m, accumulation) && declaredBy.count(m[1])) lineOwner = declaredBy[m[1]];
      o.push_back(lineOwner);
      if (current >= 0) commented.insert(current);
    }
    owner.push_back(o);
  }
  if (sources.empty()) {
    EXPECT_EQ(doc.value("kind", ""), "post_process") << "a material page without code";
  }
  for (const auto& [id, k] : place) {
    SCOPED_TRACE("node " + id + " (#" + std::to_string(k) + ")");
    ASSERT_TRUE(report["hovered"].contains(id));
    const json& hovered = report["hovered"][id];
    EXPECT_TRUE(hovered["nodeMarked"].get<bool>());
    const json& lines = hovered["lines"];
    if (commented.count(k)) {
      EXPECT_FALSE(lines.empty());
    }
    for (const json& at : lines) {
      const int s = at[0], i = at[1];
      const std::string text = sources[size_t(s)][size_t(i)];
      if (text.find_first_not_of(" {}") == std::string::npos) continue;  // a brace of its block
      EXPECT_EQ(owner[size_t(s)][size_t(i)], k) << "line " << i << " of source " << s << ": " << text;
    }
  }
}

// Moving the first slider to the end of its range (a page without sliders: setting the first colour
// picker to the complement of its colour) redraws the live canvas with other pixels; moving it back
// gives the first picture again.
void aSliderChangesTheLiveRender(const json& report) {
  if (report["slider"].is_null()) {  // no numeric parameter, or no live view (its reason)
    EXPECT_EQ(report["sliders"], 0);
    EXPECT_EQ(report["colours"], 0);
    return;
  }
  EXPECT_TRUE(report["liveError"].is_null()) << report["liveError"];
  const json& s = report["slider"];
  EXPECT_EQ(s["draws"], 2) << s.dump();
  EXPECT_GT(s["changed"].get<int>(), 100) << s.dump();
  EXPECT_EQ(s["restored"], 0) << s.dump();
}

// Every example graph's page: every node has a thumbnail; hovering a node highlights its lines;
// moving a slider changes the live render.
class GalleryPage : public ::testing::TestWithParam<std::string> {};

TEST_P(GalleryPage, ThumbnailsHoverAndSliders) {
  FENYX_GALLERY_REPORT(report, GetParam());
  {
    SCOPED_TRACE("every node has a thumbnail");
    everyNodeHasAThumbnail(GetParam(), report);
  }
  {
    SCOPED_TRACE("hovering a node highlights its lines");
    hoveringANodeHighlightsItsLines(GetParam(), report);
  }
  {
    SCOPED_TRACE("a slider changes the live render");
    aSliderChangesTheLiveRender(report);
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, GalleryPage, ::testing::ValuesIn(exampleGraphs()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return stemOf(info.param);
                         });

// Every error `fenyx check` reports is shown on the node its pointer names, and only there.
TEST(GalleryErrors, EachErrorIsShownOnItsNode) {
  testcommon::TempDir dir;
  const std::string broken = (dir / "broken.json").string();
  testcommon::writeFile(broken, kBroken);  // the graph the gallery run was given
  FENYX_GALLERY_REPORT(report, broken);
  const testcommon::ProcessResult check = testcommon::run({FENYX_CLI, "check", broken});
  ASSERT_EQ(check.exitCode, 1);
  const std::regex line(R"(^.*: /nodes/([A-Za-z_0-9]+)[^:]*: error: (.*)$)");
  std::map<std::string, std::vector<std::string>> want;
  for (const std::string& l : testcommon::lines(check.err)) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(l, m, line)) << l;
    want[m[1]].push_back(m[2]);
  }
  ASSERT_EQ(want.size(), 3u) << check.err;
  std::map<std::string, std::vector<std::string>> got;
  for (const json& n : report["nodes"]) {
    for (const json& e : n["errors"]) got[n["id"]].push_back(e);
    EXPECT_FALSE(n["thumbnail"].get<bool>()) << n["id"];
  }
  EXPECT_EQ(got, want);
  EXPECT_EQ(report["nodes"].size(), 5u);
  EXPECT_TRUE(fs::exists(fs::path(FENYX_GALLERY_SHOTS) / "broken.png"));
}

// Without dot on PATH the command says what is missing, exits 1 and writes nothing; without -o it
// is a usage error.
TEST(GalleryCli, WithoutDotItSaysSoAndWritesNothing) {
  testcommon::TempDir dir;
  testcommon::ProcessOptions noDot;
  noDot.env.push_back({"PATH", dir.path().string()});
  const std::string graph = (fs::path(FENYX_SOURCE_DIR) / "graphs" / "toon.json").string();
  const testcommon::ProcessResult r =
      testcommon::run({FENYX_CLI, "gallery", graph, "-o", (dir / "out").string()}, noDot);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("dot is not on PATH (Debian package graphviz)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  const testcommon::ProcessResult usage = testcommon::run({FENYX_CLI, "gallery", graph});
  EXPECT_EQ(usage.exitCode, 2) << usage.err;
}

// An instance has no graph of its own: its page says so in one error (not its loader's about the
// graph fields an instance lacks), and the gallery is still written (exit 0), as for a broken graph.
TEST(GalleryCli, AnInstanceIsOneErrorOnItsPage) {
  testcommon::TempDir dir;
  fs::copy_file(fs::path(FENYX_SOURCE_DIR) / "graphs" / "seed_phong.json", dir / "seed_phong.json");
  const std::string instance = (dir / "shiny.json").string();
  testcommon::writeFile(instance, R"({"fenyx": 1, "kind": "material_instance", "base": "seed_phong.json",
    "parameters": {"specularPower": 64}})");
  const testcommon::ProcessResult r =
      testcommon::run({FENYX_CLI, "gallery", instance, "-o", (dir / "out").string()});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err,
            instance +
                ": /kind: error: a material instance has no graph of its own to draw: give the gallery "
                "its base (the instance's values are not shown)\n");
  EXPECT_TRUE(fs::exists(dir / "out" / "shiny.html"));
}

}  // namespace
}  // namespace fenyx::gallerytest
