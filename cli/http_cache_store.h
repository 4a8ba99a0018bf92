// `fenyx compile --cache http://HOST[:PORT]/PREFIX`: the compile cache's entries on an HTTP server
// that speaks the plain GET/PUT protocol of Bazel's HTTP remote cache (bazel-remote, or any
// WebDAV-capable server such as nginx with `dav_methods PUT`): an entry is GET and PUT at
// PREFIX/ac/KEY, KEY the local cache's SHA-256 key (compiler/spirv/cache.h), its bytes the local
// cache's entry, checked the same way when read. A server that is down, slow or answers with an
// error costs one warning and the rest of the run compiles without it: never a failure.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

#include "spirv/cache.h"

namespace fenyx::cli {

struct CurlLibrary;

// Whether a --cache argument names a server rather than a folder.
bool isCacheUrl(const std::string& arg);

class HttpCacheStore : public CacheStore {
 public:
  // timeoutMs bounds each request (connection included); FENYX_REMOTE_CACHE_TIMEOUT_MS overrides
  // the CLI's default of 5000.
  HttpCacheStore(std::string baseUrl, long timeoutMs);

  std::optional<std::string> get(const std::string& key) override;
  bool put(const std::string& key, const std::string& bytes) override;

 private:
  // After the first failure the store is off for the run (one warning; no more waits on it).
  void fail(const std::string& what);
  std::string urlOf(const std::string& key) const;

  std::string url_;   // as the user gave it, for the warning
  std::string base_;  // url_ less its trailing slashes, for the entries' URLs
  long timeoutMs_;
  std::atomic<bool> off_{false};
  const CurlLibrary* curl_ = nullptr;  // set unless off_
  std::mutex warnMutex_;
};

}  // namespace fenyx::cli
