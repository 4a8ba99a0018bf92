// A Vulkan layer for the failure tests: it makes the driver fail the way a real device can.
// FENYX_FAULT=alloc: vkAllocateMemory returns VK_ERROR_OUT_OF_DEVICE_MEMORY.
// FENYX_FAULT=device_lost: vkQueueSubmit, vkWaitForFences, vkQueueWaitIdle and vkDeviceWaitIdle
// return VK_ERROR_DEVICE_LOST.
// Enabled per process with VK_LAYER_PATH (the folder of its manifest) and
// VK_INSTANCE_LAYERS=VK_LAYER_FENYX_fault_injection; one instance and one device at a time.
#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#include <cstdlib>
#include <cstring>

namespace {

PFN_vkGetInstanceProcAddr nextInstanceProcAddr = nullptr;
PFN_vkGetDeviceProcAddr nextDeviceProcAddr = nullptr;
PFN_vkCreateDevice nextCreateDevice = nullptr;
PFN_vkAllocateMemory nextAllocateMemory = nullptr;
PFN_vkQueueSubmit nextQueueSubmit = nullptr;
PFN_vkWaitForFences nextWaitForFences = nullptr;
PFN_vkQueueWaitIdle nextQueueWaitIdle = nullptr;
PFN_vkDeviceWaitIdle nextDeviceWaitIdle = nullptr;

bool fault(const char* kind) {
  const char* f = std::getenv("FENYX_FAULT");
  return f && std::strcmp(f, kind) == 0;
}

VKAPI_ATTR VkResult VKAPI_CALL AllocateMemory(VkDevice device, const VkMemoryAllocateInfo* info,
                                              const VkAllocationCallbacks* allocator,
                                              VkDeviceMemory* memory) {
  if (fault("alloc")) return VK_ERROR_OUT_OF_DEVICE_MEMORY;
  return nextAllocateMemory(device, info, allocator, memory);
}

VKAPI_ATTR VkResult VKAPI_CALL QueueSubmit(VkQueue queue, uint32_t count, const VkSubmitInfo* submits,
                                           VkFence fence) {
  if (fault("device_lost")) return VK_ERROR_DEVICE_LOST;
  return nextQueueSubmit(queue, count, submits, fence);
}

VKAPI_ATTR VkResult VKAPI_CALL WaitForFences(VkDevice device, uint32_t count, const VkFence* fences,
                                             VkBool32 all, uint64_t timeout) {
  if (fault("device_lost")) return VK_ERROR_DEVICE_LOST;
  return nextWaitForFences(device, count, fences, all, timeout);
}

VKAPI_ATTR VkResult VKAPI_CALL QueueWaitIdle(VkQueue queue) {
  if (fault("device_lost")) return VK_ERROR_DEVICE_LOST;
  return nextQueueWaitIdle(queue);
}

VKAPI_ATTR VkResult VKAPI_CALL DeviceWaitIdle(VkDevice device) {
  if (fault("device_lost")) return VK_ERROR_DEVICE_LOST;
  return nextDeviceWaitIdle(device);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateInstance(const VkInstanceCreateInfo* info,
                                              const VkAllocationCallbacks* allocator, VkInstance* instance) {
  auto* link = static_cast<const VkLayerInstanceCreateInfo*>(info->pNext);
  while (link && !(link->sType == VK_STRUCTURE_TYPE_LOADER_INSTANCE_CREATE_INFO &&
                   link->function == VK_LAYER_LINK_INFO))
    link = static_cast<const VkLayerInstanceCreateInfo*>(link->pNext);
  if (!link) return VK_ERROR_INITIALIZATION_FAILED;
  nextInstanceProcAddr = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
  const_cast<VkLayerInstanceCreateInfo*>(link)->u.pLayerInfo = link->u.pLayerInfo->pNext;
  auto create =
      reinterpret_cast<PFN_vkCreateInstance>(nextInstanceProcAddr(VK_NULL_HANDLE, "vkCreateInstance"));
  const VkResult r = create(info, allocator, instance);
  if (r == VK_SUCCESS)
    nextCreateDevice =
        reinterpret_cast<PFN_vkCreateDevice>(nextInstanceProcAddr(*instance, "vkCreateDevice"));
  return r;
}

VKAPI_ATTR VkResult VKAPI_CALL CreateDevice(VkPhysicalDevice physical, const VkDeviceCreateInfo* info,
                                            const VkAllocationCallbacks* allocator, VkDevice* device) {
  auto* link = static_cast<const VkLayerDeviceCreateInfo*>(info->pNext);
  while (link && !(link->sType == VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO &&
                   link->function == VK_LAYER_LINK_INFO))
    link = static_cast<const VkLayerDeviceCreateInfo*>(link->pNext);
  if (!link) return VK_ERROR_INITIALIZATION_FAILED;
  PFN_vkGetInstanceProcAddr gipa = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
  nextDeviceProcAddr = link->u.pLayerInfo->pfnNextGetDeviceProcAddr;
  const_cast<VkLayerDeviceCreateInfo*>(link)->u.pLayerInfo = link->u.pLayerInfo->pNext;
  auto create = reinterpret_cast<PFN_vkCreateDevice>(gipa(VK_NULL_HANDLE, "vkCreateDevice"));
  if (!create) create = nextCreateDevice;
  const VkResult r = create(physical, info, allocator, device);
  if (r != VK_SUCCESS) return r;
  nextAllocateMemory =
      reinterpret_cast<PFN_vkAllocateMemory>(nextDeviceProcAddr(*device, "vkAllocateMemory"));
  nextQueueSubmit = reinterpret_cast<PFN_vkQueueSubmit>(nextDeviceProcAddr(*device, "vkQueueSubmit"));
  nextWaitForFences = reinterpret_cast<PFN_vkWaitForFences>(nextDeviceProcAddr(*device, "vkWaitForFences"));
  nextQueueWaitIdle = reinterpret_cast<PFN_vkQueueWaitIdle>(nextDeviceProcAddr(*device, "vkQueueWaitIdle"));
  nextDeviceWaitIdle =
      reinterpret_cast<PFN_vkDeviceWaitIdle>(nextDeviceProcAddr(*device, "vkDeviceWaitIdle"));
  return r;
}

PFN_vkVoidFunction intercepted(const char* name);

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetDeviceProcAddr(VkDevice device, const char* name) {
  if (PFN_vkVoidFunction f = intercepted(name)) return f;
  return nextDeviceProcAddr ? nextDeviceProcAddr(device, name) : nullptr;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetInstanceProcAddr(VkInstance instance, const char* name) {
  if (std::strcmp(name, "vkCreateInstance") == 0) return reinterpret_cast<PFN_vkVoidFunction>(CreateInstance);
  if (std::strcmp(name, "vkCreateDevice") == 0) return reinterpret_cast<PFN_vkVoidFunction>(CreateDevice);
  if (std::strcmp(name, "vkGetInstanceProcAddr") == 0)
    return reinterpret_cast<PFN_vkVoidFunction>(GetInstanceProcAddr);
  if (PFN_vkVoidFunction f = intercepted(name)) return f;
  return nextInstanceProcAddr ? nextInstanceProcAddr(instance, name) : nullptr;
}

PFN_vkVoidFunction intercepted(const char* name) {
  struct Entry {
    const char* name;
    PFN_vkVoidFunction fn;
  };
  static const Entry kEntries[] = {
      {"vkGetDeviceProcAddr", reinterpret_cast<PFN_vkVoidFunction>(GetDeviceProcAddr)},
      {"vkAllocateMemory", reinterpret_cast<PFN_vkVoidFunction>(AllocateMemory)},
      {"vkQueueSubmit", reinterpret_cast<PFN_vkVoidFunction>(QueueSubmit)},
      {"vkWaitForFences", reinterpret_cast<PFN_vkVoidFunction>(WaitForFences)},
      {"vkQueueWaitIdle", reinterpret_cast<PFN_vkVoidFunction>(QueueWaitIdle)},
      {"vkDeviceWaitIdle", reinterpret_cast<PFN_vkVoidFunction>(DeviceWaitIdle)},
  };
  for (const Entry& e : kEntries)
    if (std::strcmp(name, e.name) == 0) return e.fn;
  return nullptr;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) VKAPI_ATTR VkResult VKAPI_CALL
vkNegotiateLoaderLayerInterfaceVersion(VkNegotiateLayerInterface* v) {
  if (v->sType != LAYER_NEGOTIATE_INTERFACE_STRUCT) return VK_ERROR_INITIALIZATION_FAILED;
  if (v->loaderLayerInterfaceVersion > 2) v->loaderLayerInterfaceVersion = 2;
  v->pfnGetInstanceProcAddr = GetInstanceProcAddr;
  v->pfnGetDeviceProcAddr = GetDeviceProcAddr;
  v->pfnGetPhysicalDeviceProcAddr = nullptr;
  return VK_SUCCESS;
}
