#include "curl_library.h"

#include <dlfcn.h>

#include <cstdlib>

namespace fenyx::cli {
namespace {

// libcurl's ABI has kept this soname since 7.16.0 (2006); Debian's libcurl4 package provides it.
constexpr const char* kSoname = "libcurl.so.4";

template <typename Function>
bool bind(void* library, const char* name, Function& f, std::string& error) {
  f = reinterpret_cast<Function>(::dlsym(library, name));
  if (!f) error = std::string(kSoname) + " has no " + name;
  return f != nullptr;
}

const CurlLibrary* load(std::string& error) {
  // Never closed: the functions are used until the process exits.
  void* library = ::dlopen(kSoname, RTLD_NOW | RTLD_LOCAL);
  if (!library) {
    const char* why = ::dlerror();
    error = why ? why : std::string("cannot load ") + kSoname;
    return nullptr;
  }
  static CurlLibrary curl;
  const bool complete = bind(library, "curl_global_init", curl.globalInit, error) &&
                        bind(library, "curl_global_cleanup", curl.globalCleanup, error) &&
                        bind(library, "curl_easy_init", curl.easyInit, error) &&
                        bind(library, "curl_easy_cleanup", curl.easyCleanup, error) &&
                        bind(library, "curl_easy_setopt", curl.easySetopt, error) &&
                        bind(library, "curl_easy_perform", curl.easyPerform, error) &&
                        bind(library, "curl_easy_getinfo", curl.easyGetinfo, error) &&
                        bind(library, "curl_easy_strerror", curl.easyStrerror, error);
  if (!complete) return nullptr;
  if (const CURLcode rc = curl.globalInit(CURL_GLOBAL_DEFAULT); rc != CURLE_OK) {
    error = std::string("curl_global_init failed: ") + curl.easyStrerror(rc);
    return nullptr;
  }
  std::atexit([] { curl.globalCleanup(); });
  return &curl;
}

}  // namespace

const CurlLibrary* loadCurl(std::string& error) {
  static std::string why;
  static const CurlLibrary* const curl = load(why);  // once per process
  error = why;
  return curl;
}

}  // namespace fenyx::cli
