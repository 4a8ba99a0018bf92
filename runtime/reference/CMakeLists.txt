# fenyx_reference: the CPU reference renderer, starting with a software rasterizer that follows Vulkan's
# rasterization rules (raster.h). Consumers include "reference/raster.h" (the include root is runtime/,
# which also provides "math/linalg.h" and "image/image.h").
add_library(fenyx_reference STATIC
  raster.cpp
)
target_include_directories(fenyx_reference PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
