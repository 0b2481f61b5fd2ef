# The HTTP API over a real loopback socket: an in-process server on port 0 for
# most tests, the `vesseltune serve` binary as a child process for the crash
# and signal tests, and the docs' Python example run against a test server.
add_executable(server_tests
  api_test.cpp
  bad_requests_test.cpp
  concurrent_writes_test.cpp
  series_storage_test.cpp
  crash_test.cpp
  framing_test.cpp
  scenario_preview_test.cpp
  scenarios_test.cpp
  sse_test.cpp
  test_server.cpp test_server.h
  tunings_test.cpp)
target_link_libraries(server_tests PRIVATE vesseltune::routes GTest::gtest_main)
target_compile_definitions(server_tests PRIVATE VESSELTUNE_EXE="$<TARGET_FILE:vesseltune>")
add_dependencies(server_tests vesseltune)
gtest_discover_tests(server_tests DISCOVERY_TIMEOUT 60)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME server.api_example_script
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_api_example.py $<TARGET_FILE:vesseltune>
                 ${CMAKE_SOURCE_DIR}/docs/api_example.py)
set_tests_properties(server.api_example_script PROPERTIES TIMEOUT 300)
