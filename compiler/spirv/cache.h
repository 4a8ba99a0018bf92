// The SPIR-V of a run's stages, each compiled once: an in-run memo over an optional content-
// addressed cache on disk (`fenyx compile --cache DIR`) over a StagePool.
//
// A cache entry is keyed by the SHA-256 of everything that determines a stage's SPIR-V: the
// generated source (which already spells out the material, its lights and layout), the stage, the
// language, whether it is optimized, fenyx's version, glslang's and SPIRV-Tools' versions and
// kSpirvPipelineRevision. An entry is DIR/<2 hex digits>/<64 hex digits>: a header with the key
// and the payload's size and checksum, then the module. Entries are written to a temporary file
// in the same directory and renamed into place, so concurrent runs sharing DIR only ever see whole
// entries; one that fails any check (a torn, truncated or edited file) is ignored, compiled again
// and replaced. Nothing is ever deleted: remove DIR to empty the cache. The same entries may live
// in another store (CacheStore): `--cache http://...` keeps them on a server, as a build farm shares
// them, and checks each one it reads just as a file's.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "spirv/spirv.h"

namespace fenyx {

// SHA-256 of data, as 64 lowercase hex digits.
std::string sha256Hex(std::string_view data);

// The most an entry may hold, in a folder or on a server: one stage's SPIR-V, which at the IR
// budget (budgets::kMaxIrInstructions) and without spirv-opt is some 40 MB. Anything larger is not
// an entry; a server that answers with more is taken for a broken one (cli/http_cache_store.h).
inline constexpr uint64_t kMaxCacheEntryBytes = uint64_t(64) << 20;

// Where a cache's entries live: a folder (SpirvCache(dir)), or a store the caller provides (the
// CLI's HTTP store for `--cache http://...`, cli/http_cache_store.h). Entries are opaque bytes to a
// store; SpirvCache writes and checks them. Both calls may come from any thread at once.
class CacheStore {
 public:
  virtual ~CacheStore() = default;
  // The bytes stored under key; nothing when there are none, or the store cannot say.
  virtual std::optional<std::string> get(const std::string& key) = 0;
  // Stores (or replaces) key's bytes; false when they were not stored.
  virtual bool put(const std::string& key, const std::string& bytes) = 0;
};

class SpirvCache {
 public:
  // Creates dir when missing; ok() is false (with a one-line reason) when it cannot be used.
  explicit SpirvCache(std::string dir);
  // Entries in another store.
  explicit SpirvCache(std::unique_ptr<CacheStore> store);
  ~SpirvCache();
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  static std::string keyOf(const StageJob& job);
  // The module stored under key; nothing when there is no such entry or it is corrupt.
  std::optional<std::vector<uint32_t>> load(const std::string& key);
  // Stores (or replaces) the entry; false when it cannot be written (the run goes on without it).
  bool store(const std::string& key, const std::vector<uint32_t>& words);

  struct Stats {
    size_t hits = 0, misses = 0, corrupt = 0, stored = 0, storeFailures = 0;
  };
  Stats stats() const;

 private:
  std::unique_ptr<CacheStore> store_;
  std::string error_;
  std::atomic<size_t> hits_{0}, misses_{0}, corrupt_{0}, stored_{0}, storeFailures_{0};
};

// Every distinct stage of a run compiles once, whichever materials ask for it and in whatever
// order: later requests wait for the first one's result (and a failure is shared the same way).
class StageCompiler {
 public:
  StageCompiler(StagePool& pool, SpirvCache* cache) : pool_(pool), cache_(cache) {}
  // Calls done(result) once, on this thread (a memo or cache hit) or on a pool thread.
  void get(StageJob job, std::function<void(const SpirvResult&)> done);
  size_t requested() const { return requested_; }  // calls of get()
  size_t compiled() const { return compiled_; }    // distinct stages neither memo nor cache had

 private:
  struct Entry {
    bool ready = false;
    SpirvResult result;
    std::vector<std::function<void(const SpirvResult&)>> waiters;
  };
  void complete(const std::string& memoKey, SpirvResult result);

  StagePool& pool_;
  SpirvCache* cache_;
  std::mutex mutex_;
  std::map<std::string, Entry> memo_;
  std::atomic<size_t> requested_{0}, compiled_{0};
};

}  // namespace fenyx
