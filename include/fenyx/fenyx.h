// fenyx/fenyx.h: everything of fenyx's public C++ API that needs no Vulkan (the compiler library
// and the types of generated material code). The Vulkan runtime's headers are separate:
// "vulkan/renderer.h", "scene/meshes.h", "image/png.h" (target fenyx::runtime).
#pragma once

#include "fenyx/compiler.h"
#include "fenyx/embedded.h"
#include "fenyx/version.h"
