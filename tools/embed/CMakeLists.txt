# fenyx-embed: NAME.layout.json + SPIR-V -> NAME.h / NAME.cpp (see main.cpp). Installed next to fenyx
# and exported as fenyx::embed for fenyx_add_materials(... EMBED).
add_executable(fenyx-embed main.cpp instance_code.cpp material_code.cpp variant_code.cpp)
target_compile_definitions(fenyx-embed PRIVATE FENYX_VERSION="${PROJECT_VERSION}")
target_link_libraries(fenyx-embed PRIVATE fenyx_layout nlohmann_json::nlohmann_json)
