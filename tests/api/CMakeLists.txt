# The API contract (docs/openapi.yaml) and what is held to it: the lint, the
# server's answers, the dashboard's typed model, the Python client, the curl
# lines of docs/api.md, /metrics under promtool and the published snapshot.
# The npm tools are pinned by tests/api/package-lock.json (scripts/setup runs npm ci).
find_program(NODE_EXECUTABLE NAMES node nodejs)
if(NOT NODE_EXECUTABLE)
  set(NODE_EXECUTABLE node)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(API_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(OPENAPI ${CMAKE_SOURCE_DIR}/docs/openapi.yaml)

add_test(NAME api.openapi_lint COMMAND ${NODE_EXECUTABLE} ${API_DIR}/lint.mjs ${OPENAPI})

add_test(NAME api.responses_validated
         COMMAND ${NODE_EXECUTABLE} ${API_DIR}/responses.test.mjs $<TARGET_FILE:vesseltune> ${OPENAPI})
set_tests_properties(api.responses_validated PROPERTIES TIMEOUT 600)
