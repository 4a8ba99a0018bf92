#include "device.h"

#include <cstring>

#include "vk_check.h"

namespace fenyx::vk {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* log = static_cast<MessageLog*>(user);
  std::string text = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error: " : "warning: ";
  if (data && data->pMessageIdName) text += std::string(data->pMessageIdName) + ": ";
  if (data && data->pMessage) text += data->pMessage;
  std::lock_guard<std::mutex> lock(log->mutex);
  log->messages.push_back(std::move(text));
  return VK_FALSE;  // never abort the call that triggered the message
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(MessageLog* log) {
  VkDebugUtilsMessengerCreateInfoEXT info{};
  info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = onDebugMessage;
  info.pUserData = log;
  return info;
}

bool hasLayer(const char* name) {
  uint32_t count = 0;
  if (vkEnumerateInstanceLayerProperties(&count, nullptr) != VK_SUCCESS) return false;
  std::vector<VkLayerProperties> layers(count);
  if (vkEnumerateInstanceLayerProperties(&count, layers.data()) < 0) return false;
  for (uint32_t i = 0; i < count; ++i)
    if (std::strcmp(layers[i].layerName, name) == 0) return true;
  return false;
}

bool hasInstanceExtension(const char* layer, const char* name) {
  uint32_t count = 0;
  if (vkEnumerateInstanceExtensionProperties(layer, &count, nullptr) != VK_SUCCESS) return false;
  std::vector<VkExtensionProperties> extensions(count);
  if (vkEnumerateInstanceExtensionProperties(layer, &count, extensions.data()) < 0) return false;
  for (uint32_t i = 0; i < count; ++i)
    if (std::strcmp(extensions[i].extensionName, name) == 0) return true;
  return false;
}

bool hasDeviceExtension(VkPhysicalDevice device, const char* name) {
  uint32_t count = 0;
  if (vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr) != VK_SUCCESS) return false;
  std::vector<VkExtensionProperties> extensions(count);
  if (vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data()) < 0) return false;
  for (uint32_t i = 0; i < count; ++i)
    if (std::strcmp(extensions[i].extensionName, name) == 0) return true;
  return false;
}

// The driver ID is only queryable on a 1.2 device or with VK_KHR_driver_properties.
bool isLlvmpipe(VkPhysicalDevice device, const VkPhysicalDeviceProperties& properties, uint32_t instanceApi) {
  bool canQuery = (properties.apiVersion >= VK_API_VERSION_1_2 && instanceApi >= VK_API_VERSION_1_2) ||
                  hasDeviceExtension(device, VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME);
  if (!canQuery) return false;
  VkPhysicalDeviceDriverProperties driver{};
  driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
  VkPhysicalDeviceProperties2 properties2{};
  properties2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
  properties2.pNext = &driver;
  vkGetPhysicalDeviceProperties2(device, &properties2);
  return driver.driverID == VK_DRIVER_ID_MESA_LLVMPIPE;
}

// lavapipe by driver ID; any CPU device as a fallback; never whatever GPU happens to be first.
bool pickPhysicalDevice(VkInstance instance, uint32_t instanceApi, VkPhysicalDevice* out,
                        std::string* error) {
  uint32_t count = 0;
  if (!check(vkEnumeratePhysicalDevices(instance, &count, nullptr), "vkEnumeratePhysicalDevices", error))
    return false;
  std::vector<VkPhysicalDevice> devices(count);
  if (!check(vkEnumeratePhysicalDevices(instance, &count, devices.data()), "vkEnumeratePhysicalDevices",
             error))
    return false;
  devices.resize(count);
  VkPhysicalDevice cpuFallback = VK_NULL_HANDLE;
  std::string seen;
  for (VkPhysicalDevice device : devices) {
    VkPhysicalDeviceProperties properties{};
    vkGetPhysicalDeviceProperties(device, &properties);
    seen += std::string(seen.empty() ? "" : ", ") + properties.deviceName;
    if (properties.apiVersion < VK_API_VERSION_1_1) continue;
    if (isLlvmpipe(device, properties, instanceApi)) {
      *out = device;
      return true;
    }
    if (properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU && cpuFallback == VK_NULL_HANDLE)
      cpuFallback = device;
  }
  if (cpuFallback != VK_NULL_HANDLE) {
    *out = cpuFallback;
    return true;
  }
  *error = "no lavapipe (llvmpipe) Vulkan 1.1 device found" +
           (seen.empty() ? std::string(" (no Vulkan devices at all)") : " among: " + seen) +
           "; install mesa-vulkan-drivers";
  return false;
}

bool formatSupports(VkPhysicalDevice device, VkFormat format, VkFormatFeatureFlags features) {
  VkFormatProperties properties{};
  vkGetPhysicalDeviceFormatProperties(device, format, &properties);
  return (properties.optimalTilingFeatures & features) == features;
}

}  // namespace

MessengerHandle::MessengerHandle(VkInstance instance, VkDebugUtilsMessengerEXT messenger)
    : instance_(instance), messenger_(messenger) {}

MessengerHandle::~MessengerHandle() {
  if (messenger_ == VK_NULL_HANDLE) return;
  auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
  if (destroy) destroy(instance_, messenger_, nullptr);
}

bool createVulkanDevice(bool wantValidation, MessageLog* log, VulkanDevice* out, std::string* error) {
  if (!loadVulkan(error)) return false;
  uint32_t loaderApi = VK_API_VERSION_1_0;
  if (!check(vkEnumerateInstanceVersion(&loaderApi), "vkEnumerateInstanceVersion", error)) return false;
  if (loaderApi < VK_API_VERSION_1_1) {
    *error = "the Vulkan loader supports only Vulkan 1.0; fenyx needs 1.1 or later";
    return false;
  }
  // 1.2 lets the driver ID be queried without an extension; 1.1 is all the renderer itself uses.
  uint32_t instanceApi = loaderApi >= VK_API_VERSION_1_2 ? VK_API_VERSION_1_2 : VK_API_VERSION_1_1;

  bool validation = wantValidation && hasLayer(kValidationLayer) &&
                    (hasInstanceExtension(nullptr, VK_EXT_DEBUG_UTILS_EXTENSION_NAME) ||
                     hasInstanceExtension(kValidationLayer, VK_EXT_DEBUG_UTILS_EXTENSION_NAME));
  std::vector<const char*> layers, extensions;
  if (validation) {
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }

  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = "fenyx";
  app.pEngineName = "fenyx";
  app.apiVersion = instanceApi;
  // Chained into instance creation as well, so that vkCreateInstance/vkDestroyInstance are covered.
  VkDebugUtilsMessengerCreateInfoEXT debugInfo = messengerInfo(log);
  VkInstanceCreateInfo instanceInfo{};
  instanceInfo.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  instanceInfo.pNext = validation ? &debugInfo : nullptr;
  instanceInfo.pApplicationInfo = &app;
  instanceInfo.enabledLayerCount = static_cast<uint32_t>(layers.size());
  instanceInfo.ppEnabledLayerNames = layers.data();
  instanceInfo.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  instanceInfo.ppEnabledExtensionNames = extensions.data();
  VkInstance instance = VK_NULL_HANDLE;
  VkResult result = vkCreateInstance(&instanceInfo, nullptr, &instance);
  if (!check(result, "vkCreateInstance", error)) {
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER)
      *error +=
          " (no usable Vulkan driver: is mesa-vulkan-drivers installed, or does VK_ICD_FILENAMES point "
          "nowhere?)";
    return false;
  }
  out->instance = InstanceHandle(instance);
  out->validation = validation;

  if (validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) {
      *error = "vkGetInstanceProcAddr(vkCreateDebugUtilsMessengerEXT) returned null";
      return false;
    }
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    if (!check(create(instance, &debugInfo, nullptr, &messenger), "vkCreateDebugUtilsMessengerEXT", error))
      return false;
    out->messenger = MessengerHandle(instance, messenger);
  }

  if (!pickPhysicalDevice(instance, instanceApi, &out->physical, error)) return false;
  vkGetPhysicalDeviceProperties(out->physical, &out->properties);
  vkGetPhysicalDeviceMemoryProperties(out->physical, &out->memory);

  uint32_t familyCount = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(out->physical, &familyCount, nullptr);
  std::vector<VkQueueFamilyProperties> families(familyCount);
  vkGetPhysicalDeviceQueueFamilyProperties(out->physical, &familyCount, families.data());
  // The first graphics family that also runs compute (one exists wherever a graphics family does,
  // by the Vulkan spec), else the first graphics family: then only post-processes are refused.
  bool found = false;
  for (uint32_t i = 0; i < familyCount; ++i) {
    if (!(families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) || families[i].queueCount == 0) continue;
    const bool compute = (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) != 0;
    if (!found || (compute && !out->computeQueue)) {
      out->queueFamily = i;
      out->computeQueue = compute;
    }
    found = true;
    if (compute) break;
  }
  if (!found) {
    *error = std::string("Vulkan device '") + out->properties.deviceName + "' has no graphics queue";
    return false;
  }

  const VkFormatFeatureFlags colorFeatures =
      VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT |
      VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
      VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
  // R8G8B8A8_SRGB: srgb textures and sRGB-encoded outputs (both required of every device).
  if (!formatSupports(out->physical, VK_FORMAT_R8G8B8A8_UNORM, colorFeatures) ||
      !formatSupports(out->physical, VK_FORMAT_R8G8B8A8_SRGB, colorFeatures) ||
      !formatSupports(out->physical, VK_FORMAT_D32_SFLOAT, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT)) {
    *error = std::string("Vulkan device '") + out->properties.deviceName +
             "' lacks R8G8B8A8_UNORM or _SRGB colour/sampling or D32_SFLOAT depth support";
    return false;
  }
  // Every Vulkan device supports this (a required format feature), so a draw checks it rather than
  // device creation refusing the device.
  out->storageColor =
      formatSupports(out->physical, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT);

  float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{};
  queueInfo.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  queueInfo.queueFamilyIndex = out->queueFamily;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  // Only what fenyx's shaders can need: geometry stages (face_normal, barycentric); no anisotropy,
  // no wide lines.
  VkPhysicalDeviceFeatures supported{};
  vkGetPhysicalDeviceFeatures(out->physical, &supported);
  VkPhysicalDeviceFeatures features{};
  features.geometryShader = supported.geometryShader;
  out->geometryShader = supported.geometryShader == VK_TRUE;
  features.tessellationShader = supported.tessellationShader;
  out->tessellationShader = supported.tessellationShader == VK_TRUE;
  VkDeviceCreateInfo deviceInfo{};
  deviceInfo.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  deviceInfo.pEnabledFeatures = &features;
  VkDevice device = VK_NULL_HANDLE;
  if (!check(vkCreateDevice(out->physical, &deviceInfo, nullptr, &device), "vkCreateDevice", error))
    return false;
  out->device = DeviceOwner(device);
  vkGetDeviceQueue(device, out->queueFamily, 0, &out->queue);
  return true;
}

}  // namespace fenyx::vk
