# scene_tests: PNG I/O, meshes, OBJ loading, scene documents and cameras (runtime/scene, runtime/image).
add_executable(scene_tests
  camera_test.cpp
  gltf_corpus_test.cpp
  gltf_errors_test.cpp
  gltf_selection_test.cpp
  gltf_test.cpp
  meshes_test.cpp
  obj_test.cpp
  png_test.cpp
  scene_errors_test.cpp
  scene_objects_test.cpp
  scene_test.cpp
  tangents_test.cpp
)
# stb directly as well: the PNG tests write grey images that writePng never produces.
target_include_directories(scene_tests PRIVATE ${FENYX_STB_INCLUDE_DIR})
# nlohmann_json for gltf_writer.h, which writes the glTF files of the glTF tests.
target_link_libraries(scene_tests PRIVATE fenyx_scene ${FENYX_STB_LIBRARY} nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(scene_tests)
