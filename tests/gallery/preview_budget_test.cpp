// The thumbnails' budget of work (tools/gallery/node_preview.h): each thumbnail parses the whole
// graph again and renders its node's subgraph, so a long chain's thumbnails cost the square of its
// length (1,000 nodes took 487 s). Past kMaxPreviewWork the nodes get a note instead, and nothing
// more is parsed or rendered for them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "node_preview.h"

namespace fenyx::gallerytest {
namespace {

const std::filesystem::path kSeed = std::filesystem::path(FENYX_SOURCE_DIR) / "graphs" / "seed_phong.json";

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(GalleryPreviewBudget, ThumbnailsPastTheBudgetGetANoteInstead) {
  DiagnosticList diags;
  const std::optional<Material> seed = loadMaterial(kSeed.string(), diags);
  ASSERT_TRUE(seed) << diags.format();
  const std::string text = readText(kSeed);
  // Small thumbnails: every node has one.
  for (const auto& [id, preview] : gallery::previewNodes(*seed, text, 16, {}))
    EXPECT_FALSE(preview.png.empty()) << id << ": " << preview.note;
  // 16384 x 16384 thumbnails: the first node's graph fits (5 nodes times the pixels), its
  // subgraph's instructions times the pixels do not; no thumbnail is drawn, each node says why.
  for (const auto& [id, preview] : gallery::previewNodes(*seed, text, 16384, {})) {
    EXPECT_TRUE(preview.png.empty()) << id;
    EXPECT_NE(
        preview.note.find("over the gallery's budget of work (" + std::to_string(gallery::kMaxPreviewWork)),
        std::string::npos)
        << id << ": " << preview.note;
  }
}

}  // namespace
}  // namespace fenyx::gallerytest
