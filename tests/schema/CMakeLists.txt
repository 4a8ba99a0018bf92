# The JSON Schemas (schemas/) against every example graph and scene, and against malformed
# documents (invalid/), which `fenyx check` must reject too. Needs python3-jsonschema.
add_test(NAME schema_validation
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_schemas.py --root ${PROJECT_SOURCE_DIR} --fenyx $<TARGET_FILE:fenyx>)
