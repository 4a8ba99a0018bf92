# fenyx_scene: scene documents (formats-v1 section 2), built-in, OBJ and glTF meshes, and PNG in and out.
# The PNG code lives in ../image but is built here: runtime/CMakeLists.txt adds no image/ folder.
# Consumers include "scene/scene.h", "image/png.h", "math/linalg.h" (the include root is runtime/).

# Debian's libstb ships no CMake package: the headers are <stb/...>, the implementations libstb.so.
find_path(FENYX_STB_INCLUDE_DIR stb/stb_image.h REQUIRED)
find_library(FENYX_STB_LIBRARY stb REQUIRED)

add_library(fenyx_scene STATIC
  camera.cpp
  file_io.cpp
  gltf.cpp
  gltf_accessors.cpp
  gltf_files.cpp
  json_read.cpp
  meshes.cpp
  obj.cpp
  tangents.cpp
  obj_text_check.cpp
  scene.cpp
  scene_camera.cpp
  scene_lights.cpp
  scene_world.cpp
  transform.cpp
  ../image/png.cpp
)
target_include_directories(fenyx_scene PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_include_directories(fenyx_scene PRIVATE ${FENYX_STB_INCLUDE_DIR})
target_link_libraries(fenyx_scene
  PUBLIC fenyx_base
  PRIVATE tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF ${FENYX_STB_LIBRARY}
)
