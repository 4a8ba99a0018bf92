#include "vulkan/loader.h"

#include <dlfcn.h>

#include <cstdlib>

namespace fenyx::vk {

#define FENYX_VK_DEFINE(name) PFN_##name name = nullptr;
FENYX_VK_COMMANDS(FENYX_VK_DEFINE)
#undef FENYX_VK_DEFINE

namespace {

std::string openLoader() {
  const char* override = std::getenv(kLoaderVariable);
  const std::string library = override && *override ? override : "libvulkan.so.1";
  // Never closed: the driver it loads keeps its own state until exit, and the pointers must stay valid.
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    return "the Vulkan loader " + library + " could not be opened (" + (why ? why : "unknown reason") +
           "): install libvulkan1 and a driver (mesa-vulkan-drivers) to render on the GPU path";
  }
  std::string missing;
#define FENYX_VK_RESOLVE(name)                               \
  name = reinterpret_cast<PFN_##name>(dlsym(handle, #name)); \
  if (!name && missing.empty()) missing = #name;
  FENYX_VK_COMMANDS(FENYX_VK_RESOLVE)
#undef FENYX_VK_RESOLVE
  if (!missing.empty())
    return "the Vulkan loader " + library + " does not export " + missing + " (fenyx needs Vulkan 1.1)";
  return {};
}

}  // namespace

bool loadVulkan(std::string* error) {
  static const std::string failure = openLoader();  // once per process, thread-safe
  if (failure.empty()) return true;
  *error = failure;
  return false;
}

}  // namespace fenyx::vk
