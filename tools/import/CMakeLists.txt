# fenyx_import: `fenyx import`, glTF 2.0 materials and scenes as fenyx graphs and scenes
# (gltf_import.h). Reads the model through fenyx_scene's glTF reader (its policy and limits).
add_library(fenyx_import STATIC gltf_import.cpp json_text.cpp material_graph.cpp scene_doc.cpp)
target_include_directories(fenyx_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${FENYX_STB_INCLUDE_DIR})
target_link_libraries(fenyx_import
  PUBLIC fenyx_scene nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF
  PRIVATE ${FENYX_STB_LIBRARY})
