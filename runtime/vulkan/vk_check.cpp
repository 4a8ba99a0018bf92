#include "vk_check.h"

#include <string_view>

namespace fenyx::vk {

const char* resultName(VkResult result) {
  switch (result) {
#define FENYX_VK_RESULT(name) \
  case name:                  \
    return #name;
    FENYX_VK_RESULT(VK_SUCCESS)
    FENYX_VK_RESULT(VK_NOT_READY)
    FENYX_VK_RESULT(VK_TIMEOUT)
    FENYX_VK_RESULT(VK_EVENT_SET)
    FENYX_VK_RESULT(VK_EVENT_RESET)
    FENYX_VK_RESULT(VK_INCOMPLETE)
    FENYX_VK_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
    FENYX_VK_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    FENYX_VK_RESULT(VK_ERROR_INITIALIZATION_FAILED)
    FENYX_VK_RESULT(VK_ERROR_DEVICE_LOST)
    FENYX_VK_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
    FENYX_VK_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
    FENYX_VK_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
    FENYX_VK_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
    FENYX_VK_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
    FENYX_VK_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
    FENYX_VK_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
    FENYX_VK_RESULT(VK_ERROR_FRAGMENTED_POOL)
    FENYX_VK_RESULT(VK_ERROR_UNKNOWN)
    FENYX_VK_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
    FENYX_VK_RESULT(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    FENYX_VK_RESULT(VK_ERROR_FRAGMENTATION)
    FENYX_VK_RESULT(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    FENYX_VK_RESULT(VK_PIPELINE_COMPILE_REQUIRED)
    FENYX_VK_RESULT(VK_ERROR_VALIDATION_FAILED_EXT)
    FENYX_VK_RESULT(VK_ERROR_INVALID_SHADER_NV)
#undef FENYX_VK_RESULT
    default:
      break;
  }
  return "VkResult(unknown)";
}

bool check(VkResult result, const char* call, std::string* error) {
  if (result >= 0) return true;
  if (error) {
    *error = std::string(call) + " failed: " + resultName(result);
    if (std::string_view(resultName(result)) == "VkResult(unknown)")
      *error += " " + std::to_string(static_cast<int>(result));
  }
  return false;
}

}  // namespace fenyx::vk
