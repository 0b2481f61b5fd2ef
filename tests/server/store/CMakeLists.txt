# Engine and study results <-> database rows, on a real SQLite file.
add_executable(store_tests study_storage_test.cpp run_json_text_test.cpp run_text_test.cpp)
target_link_libraries(store_tests PRIVATE vesseltune::store GTest::gtest_main)
target_compile_definitions(store_tests PRIVATE VT_DB_FIXTURES_DIR="${CMAKE_SOURCE_DIR}/tests/db/fixtures")
gtest_discover_tests(store_tests DISCOVERY_TIMEOUT 60)

# The version stamp: generated at build time, follows commits without cmake.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME store.version_stamp
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/version_stamp_test.py ${CMAKE_COMMAND}
                 ${CMAKE_SOURCE_DIR}/cmake/version.cmake ${VESSELTUNE_VERSION_HEADER} $<TARGET_FILE:vesseltune>)
set_tests_properties(store.version_stamp PROPERTIES TIMEOUT 120)
