// An in-process memo of compiled stages: the SPIR-V compileToSpirv returned for a (source, stage,
// language, optimize), so that a stage compiled again in the same process costs a lookup instead
// of glslang, spirv-opt and spirv-val. The vertex stage every material of a batch shares, a variant
// whose fragment stage is the same as another's, and an editor recompiling an unchanged material
// after a parameter edit all hit it (issue 17 target 1, bench/README.md).
//
// The key is the whole source, not a hash of it, with every other input of compileToSpirv: the
// pipeline (glslang, SPIRV-Tools, the pass list) is fixed for the life of a process. Only successes
// are kept: a failure is rare and reported anyway, and running out of memory is not a property of
// the stage. Bounded: the least recently used entries go when the memo holds more than its budget
// of bytes, and a stage larger than an eighth of it is never kept (a large graph's stages would
// only push out the small ones and add to the peak memory, issue 17 target 5). Thread-safe; each
// process (StagePool's helper included) has its own.
#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "base/language.h"
#include "base/stage.h"

namespace fenyx {

class StageMemo {
 public:
  explicit StageMemo(size_t budgetBytes) : budget_(budgetBytes) {}

  // The words of an earlier success, which becomes the most recently used entry.
  std::optional<std::vector<uint32_t>> find(const std::string& source, Stage stage, Language language,
                                            bool optimize);
  // Keeps the words of a success. Never throws: a memo without room for it only misses later.
  void store(const std::string& source, Stage stage, Language language, bool optimize,
             const std::vector<uint32_t>& words) noexcept;
  void clear();
  // Drops the entries of one stage (benchmarks: new fragment stages beside the shared vertex ones).
  void forget(Stage stage);

  size_t entries() const;
  size_t bytes() const;  // sources, keys and words held

  // The one compileToSpirv consults: 8 MiB, a few hundred materials' stages.
  static StageMemo& process();
  static constexpr size_t kProcessBudgetBytes = size_t(8) << 20;

 private:
  struct Entry {
    std::string key;
    std::vector<uint32_t> words;
    size_t bytes() const { return key.size() + words.size() * sizeof(uint32_t); }
  };
  static std::string keyOf(const std::string& source, Stage stage, Language language, bool optimize);

  const size_t budget_;
  mutable std::mutex mutex_;
  std::list<Entry> recent_;                                                 // most recently used first
  std::unordered_map<std::string_view, std::list<Entry>::iterator> index_;  // views of recent_'s keys
  size_t bytes_ = 0;
};

}  // namespace fenyx
