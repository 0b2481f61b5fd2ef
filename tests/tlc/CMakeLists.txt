# The tlc controller's suite: each block of the paper's Fig. 3 alone, then the
# closed loop on the paper's cases and the ablation table (docs/model.md).
file(GLOB TLC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(tlc_tests ${TLC_TEST_SOURCES})
target_link_libraries(tlc_tests PRIVATE vesseltune::engine GTest::gtest_main)
gtest_discover_tests(tlc_tests DISCOVERY_TIMEOUT 60)
