// Turns a VkResult into an error string that names the failing call, so that every Vulkan call can
// be checked in one line: `if (!check(vkCreateX(...), "vkCreateX", error)) return false;`.
#pragma once

#include <vulkan/vulkan.h>

#include <string>

#include "vulkan/loader.h"

namespace fenyx::vk {

const char* resultName(VkResult result);

// True for VK_SUCCESS (and the non-error codes >= 0); otherwise sets *error to
// "CALL failed: VK_ERROR_..." and returns false.
bool check(VkResult result, const char* call, std::string* error);

}  // namespace fenyx::vk
