#include <cstdio>

#include "commands.h"

namespace fenyx::cli {
int runRender(const RenderArgs&) {
  std::fprintf(stderr, "fenyx: render is not built yet\n");
  return kExitInternal;
}
}  // namespace fenyx::cli
