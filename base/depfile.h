// Makefile-syntax depfiles, what Ninja and CMake read (`DEPFILE`): the one writer of their text for
// `fenyx compile --depfile` and `fenyx-embed --depfile`, so both escape paths the same way.
#pragma once

#include <string>
#include <vector>

namespace fenyx {

// `target: dep1 dep2 ...`, one dependency per continued line, each path escaped (a space, `#` and
// `\` get a backslash, `$` is doubled). The paths are written as given: pass absolute ones.
std::string depfileText(const std::string& target, const std::vector<std::string>& deps);

}  // namespace fenyx
