// The libFuzzer entry point of one target, chosen with FENYX_FUZZ_TARGET (fuzz/CMakeLists.txt).
// A bug that the target detects itself (it returns a description) aborts, so libFuzzer keeps the
// input as a crash.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bug = fenyx::fuzz::FENYX_FUZZ_TARGET(data, size);
  if (!bug.empty()) {
    std::fprintf(stderr, "fenyx fuzz finding: %s\n", bug.c_str());
    std::abort();
  }
  return 0;
}
