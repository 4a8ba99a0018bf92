// libcurl, loaded when a run first needs it (`--cache http://...`) rather than linked: linked, its
// shared library and the 35 it pulls in (TLS, Kerberos, LDAP, IDN...) are mapped and relocated at
// every start of `fenyx`, about 10 ms of CPU and 6.7 MB of resident memory a run (bench/README.md,
// "Peak memory"), for a feature most runs do not use. <curl/curl.h> still gives the types and
// constants; the functions come from here.
#pragma once

#include <curl/curl.h>

#include <string>

namespace fenyx::cli {

struct CurlLibrary {
  CURLcode (*globalInit)(long flags) = nullptr;
  void (*globalCleanup)() = nullptr;
  CURL* (*easyInit)() = nullptr;
  void (*easyCleanup)(CURL*) = nullptr;
  CURLcode (*easySetopt)(CURL*, CURLoption, ...) = nullptr;
  CURLcode (*easyPerform)(CURL*) = nullptr;
  CURLcode (*easyGetinfo)(CURL*, CURLINFO, ...) = nullptr;
  const char* (*easyStrerror)(CURLcode) = nullptr;
};

// The process's libcurl, loaded and initialized (curl_global_init) on the first call, which must
// come before any thread uses it; nullptr when it cannot be loaded, with why in `error` (the
// library is absent, or lacks a function fenyx calls).
const CurlLibrary* loadCurl(std::string& error);

}  // namespace fenyx::cli
