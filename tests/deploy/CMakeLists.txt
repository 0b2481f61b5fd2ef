add_executable(deploy_tests nightly_schedule_test.cpp)
target_link_libraries(deploy_tests PRIVATE vesseltune::server GTest::gtest_main)
gtest_discover_tests(deploy_tests DISCOVERY_TIMEOUT 60)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME deploy.compose_and_dockerfile
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docker_files_test.py ${CMAKE_SOURCE_DIR})
add_test(NAME deploy.remote_tune_and_nightly
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/remote_tune_test.py $<TARGET_FILE:vesseltune>)
set_tests_properties(deploy.remote_tune_and_nightly PROPERTIES TIMEOUT 600)
