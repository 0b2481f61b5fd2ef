# The comparison study (issue 4): baselines, the bandwidth rule, compare and
# reproduce. Links the server library for the study runner and the paper's tables.
file(GLOB STUDY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(study_tests ${STUDY_TEST_SOURCES})
target_link_libraries(study_tests PRIVATE vesseltune::server GTest::gtest_main)
gtest_discover_tests(study_tests DISCOVERY_TIMEOUT 60)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME study.compare_and_reproduce_cli
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study_cli_test.py $<TARGET_FILE:vesseltune>)
