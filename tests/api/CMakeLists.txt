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

add_test(NAME api.docs_curl
         COMMAND ${Python3_EXECUTABLE} ${API_DIR}/docs_curl_test.py $<TARGET_FILE:vesseltune> ${CMAKE_SOURCE_DIR}/docs/api.md)
set_tests_properties(api.docs_curl PROPERTIES TIMEOUT 600)

add_test(NAME api.python_client
         COMMAND ${Python3_EXECUTABLE} ${API_DIR}/python_client_test.py $<TARGET_FILE:vesseltune> ${CMAKE_SOURCE_DIR})
set_tests_properties(api.python_client PROPERTIES TIMEOUT 600)

add_test(NAME api.metrics_promtool
         COMMAND ${Python3_EXECUTABLE} ${API_DIR}/metrics_promtool_test.py $<TARGET_FILE:vesseltune>)
set_tests_properties(api.metrics_promtool PROPERTIES TIMEOUT 300)

add_test(NAME api.contract_snapshot COMMAND ${Python3_EXECUTABLE} ${API_DIR}/contract_snapshot_test.py ${CMAKE_SOURCE_DIR})

add_test(NAME api.dashboard_types COMMAND ${NODE_EXECUTABLE} ${API_DIR}/dashboard_types_test.mjs ${CMAKE_SOURCE_DIR})
set_tests_properties(api.dashboard_types PROPERTIES TIMEOUT 300)

# Every answer the C++ API tests receive (server_tests, run again with recording on).
add_test(NAME api.server_tests_validated
         COMMAND ${NODE_EXECUTABLE} ${API_DIR}/server_tests_validated.mjs $<TARGET_FILE:server_tests> ${OPENAPI})
set_tests_properties(api.server_tests_validated PROPERTIES TIMEOUT 600)
