file(GLOB TUNING_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(tuning_tests ${TUNING_TEST_SOURCES})
target_link_libraries(tuning_tests PRIVATE vesseltune::tuning vesseltune::server GTest::gtest_main)
gtest_discover_tests(tuning_tests DISCOVERY_TIMEOUT 60)

# `vesseltune tune` end to end: tests/server/cli, beside server/cli/tune.cpp.
