#include "support.h"

#include <unistd.h>

#include <algorithm>
#include <regex>

namespace fenyx::reliability {

std::vector<fs::path> exampleGraphs() {
  return testcommon::exampleFiles(kSourceDir, testcommon::Examples::Graphs);
}

std::vector<std::string> writeGraphCopies(const fs::path& dir, int copies) {
  std::vector<std::string> paths;
  // The node definitions the examples import ("imports": ["lib/..."]), beside the copies.
  if (fs::exists(kSourceDir / "graphs" / "lib"))
    fs::copy(kSourceDir / "graphs" / "lib", dir / "lib", fs::copy_options::recursive);
  for (int k = 0; k < copies; ++k)
    for (const fs::path& g : exampleGraphs()) {
      std::string text = readFile(g);
      const std::string stem = g.stem().string() + "_" + std::to_string(k);
      text = std::regex_replace(text, std::regex("\"name\"\\s*:\\s*\"[A-Za-z0-9_]*\""),
                                "\"name\": \"" + stem + "\"");
      const fs::path out = dir / (stem + ".json");
      writeFile(out, text);
      paths.push_back(out.string());
    }
  return paths;
}

bool builtWithSanitizer() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
  return true;
#else
  return false;
#endif
#else
  return false;
#endif
}

bool runningAsRoot() {
  return ::geteuid() == 0;
}

}  // namespace fenyx::reliability
