# The JSON Schemas (schemas/) against every example graph and scene, and against malformed
# documents (invalid/), which `fenyx check` must reject too. Needs python3-jsonschema.
add_test(NAME schema_validation
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_schemas.py --root ${PROJECT_SOURCE_DIR} --fenyx $<TARGET_FILE:fenyx>)

# The node reference (docs/nodes.md): generated from stdlib/nodes.json and up to date, every public
# op with a formula and an example, every example accepted by `fenyx check` and every example_value
# drawn on every path: the CPU reference, GLSL and HLSL on lavapipe, OpenGL 4.1 and 3.3 on
# llvmpipe and WebGL 2 in Chromium (`fenyx export-web` and tests/web/driver.js; a path whose tools
# are absent is left out, saying so). Standard library Python only.
add_test(NAME node_reference
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_node_reference.py --root ${PROJECT_SOURCE_DIR} --fenyx $<TARGET_FILE:fenyx>)
