#include "http_cache_store.h"

#include <cstdio>
#include <memory>

#include "base/diagnostics.h"
#include "curl_library.h"

namespace fenyx::cli {
namespace {

// An entry is one stage's SPIR-V: a response larger than this is not one (spirv/cache.h).
constexpr curl_off_t kMaxEntryBytes = curl_off_t(kMaxCacheEntryBytes);

struct Body {
  std::string bytes;
  bool tooLarge = false;
  // The store's "off": once one request has turned the cache off, the others still receiving stop,
  // so that requests in flight (one per -j thread) hold no more than they already have.
  const std::atomic<bool>* off = nullptr;
};

size_t receive(char* data, size_t size, size_t count, void* user) {
  auto* body = static_cast<Body*>(user);
  const size_t n = size * count;
  if (body->off && body->off->load()) return 0;  // aborts the transfer
  if (curl_off_t(body->bytes.size() + n) > kMaxEntryBytes) {
    body->tooLarge = true;
    return 0;  // aborts the transfer
  }
  body->bytes.append(data, n);
  return n;
}

struct Upload {
  const std::string& bytes;
  size_t sent = 0;
};

size_t send(char* buffer, size_t size, size_t count, void* user) {
  auto* upload = static_cast<Upload*>(user);
  const size_t n = std::min(size * count, upload->bytes.size() - upload->sent);
  std::copy_n(upload->bytes.data() + upload->sent, n, buffer);
  upload->sent += n;
  return n;
}

using Handle = std::unique_ptr<CURL, void (*)(CURL*)>;

Handle handleFor(const CurlLibrary& curl, const std::string& url, long timeoutMs) {
  Handle h(curl.easyInit(), curl.easyCleanup);
  if (!h) return h;
  curl.easySetopt(h.get(), CURLOPT_URL, url.c_str());
  curl.easySetopt(h.get(), CURLOPT_TIMEOUT_MS, timeoutMs);
  curl.easySetopt(h.get(), CURLOPT_CONNECTTIMEOUT_MS, timeoutMs);
  curl.easySetopt(h.get(), CURLOPT_NOSIGNAL, 1L);  // threads: no SIGALRM for timeouts
  curl.easySetopt(h.get(), CURLOPT_PROTOCOLS_STR, "http,https");
  curl.easySetopt(h.get(), CURLOPT_FOLLOWLOCATION, 0L);
  return h;
}

}  // namespace

bool isCacheUrl(const std::string& arg) {
  return arg.starts_with("http://") || arg.starts_with("https://");
}

HttpCacheStore::HttpCacheStore(std::string baseUrl, long timeoutMs)
    : url_(std::move(baseUrl)), base_(url_), timeoutMs_(timeoutMs) {
  while (!base_.empty() && base_.back() == '/') base_.pop_back();
  // Before any thread asks (the CLI builds the store before compiling). Without libcurl the store
  // is off: one warning, as for a server that is down.
  std::string why;
  curl_ = loadCurl(why);
  if (!curl_) fail("libcurl cannot be loaded (" + why + ")");
}

std::string HttpCacheStore::urlOf(const std::string& key) const {
  return base_ + "/ac/" + key;
}

void HttpCacheStore::fail(const std::string& what) {
  if (off_.exchange(true)) return;
  std::lock_guard<std::mutex> lock(warnMutex_);
  std::fprintf(stderr, "fenyx: warning: remote cache %s: %s; compiling without it\n",
               escapeDiagnosticText(url_).c_str(), escapeDiagnosticText(what).c_str());
}

std::optional<std::string> HttpCacheStore::get(const std::string& key) {
  if (off_) return std::nullopt;
  const CurlLibrary& curl = *curl_;
  Handle h = handleFor(curl, urlOf(key), timeoutMs_);
  if (!h) return std::nullopt;
  Body body;
  body.off = &off_;
  curl.easySetopt(h.get(), CURLOPT_WRITEFUNCTION, &receive);
  curl.easySetopt(h.get(), CURLOPT_WRITEDATA, &body);
  curl.easySetopt(h.get(), CURLOPT_MAXFILESIZE_LARGE, kMaxEntryBytes);
  const CURLcode rc = curl.easyPerform(h.get());
  long status = 0;
  curl.easyGetinfo(h.get(), CURLINFO_RESPONSE_CODE, &status);
  if (rc == CURLE_OK && status == 200) return std::move(body.bytes);
  if (rc == CURLE_OK && status == 404) return std::nullopt;  // a miss
  if (off_) return std::nullopt;                             // another request turned the cache off meanwhile
  if (body.tooLarge || rc == CURLE_FILESIZE_EXCEEDED) {
    // Not an entry, and no cache sends one: a server streaming without end, or not a cache.
    fail("GET answered with more than " + std::to_string(kMaxEntryBytes >> 20) +
         " MiB, more than a stage's SPIR-V can be");
    return std::nullopt;
  }
  fail(rc != CURLE_OK ? std::string("GET failed: ") + curl.easyStrerror(rc)
                      : "GET answered HTTP " + std::to_string(status));
  return std::nullopt;
}

bool HttpCacheStore::put(const std::string& key, const std::string& bytes) {
  if (off_) return false;
  const CurlLibrary& curl = *curl_;
  Handle h = handleFor(curl, urlOf(key), timeoutMs_);
  if (!h) return false;
  Upload upload{bytes};
  Body ignored;
  curl.easySetopt(h.get(), CURLOPT_UPLOAD, 1L);
  curl.easySetopt(h.get(), CURLOPT_READFUNCTION, &send);
  curl.easySetopt(h.get(), CURLOPT_READDATA, &upload);
  curl.easySetopt(h.get(), CURLOPT_INFILESIZE_LARGE, curl_off_t(bytes.size()));
  curl.easySetopt(h.get(), CURLOPT_WRITEFUNCTION, &receive);
  curl.easySetopt(h.get(), CURLOPT_WRITEDATA, &ignored);
  const CURLcode rc = curl.easyPerform(h.get());
  long status = 0;
  curl.easyGetinfo(h.get(), CURLINFO_RESPONSE_CODE, &status);
  if (rc == CURLE_OK && status >= 200 && status < 300) return true;
  fail(rc != CURLE_OK ? std::string("PUT failed: ") + curl.easyStrerror(rc)
                      : "PUT answered HTTP " + std::to_string(status));
  return false;
}

}  // namespace fenyx::cli
