#pragma once
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>
inline void fxTrace(const char* what) {
  static const bool on = std::getenv("FENYX_TRACE") != nullptr;
  if (!on) return;
  struct timespec ts; clock_gettime(CLOCK_MONOTONIC, &ts);
  std::fprintf(stderr, "%ld.%06ld [%d] %s\n", long(ts.tv_sec), ts.tv_nsec / 1000, getpid(), what);
}
