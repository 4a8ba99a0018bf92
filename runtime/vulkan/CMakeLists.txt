# placeholder: filled in by the owner of runtime/vulkan
