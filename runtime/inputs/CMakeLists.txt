# fenyx_inputs: what a scene gives a material, for every renderer alike: its parameters' values and
# decoded textures (material_inputs.h) and the uniform values of the fixed and material blocks
# (scene_uniforms.h). Consumers include "inputs/NAME.h" (the include root is runtime/).
add_library(fenyx_inputs STATIC
  material_inputs.cpp
  scene_uniforms.cpp
)
target_include_directories(fenyx_inputs PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(fenyx_inputs PUBLIC fenyx_compiler fenyx_scene fenyx_layout)
