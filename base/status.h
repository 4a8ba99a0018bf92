// How an operation of fenyx ended, for every part of it (compile, check, render), and the process
// exit code each outcome is (formats-v1 section 4; 2, a bad command line, is the CLI's own).
#pragma once

namespace fenyx {

enum class Status { Ok = 0, InputError = 1, InternalError = 3 };

inline constexpr int exitCode(Status s) {
  return int(s);
}

}  // namespace fenyx
