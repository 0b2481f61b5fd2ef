# JSON <-> engine and tuning types.
add_executable(codec_tests error_json_test.cpp scenario_codec_test.cpp tuning_json_test.cpp)
target_link_libraries(codec_tests PRIVATE vesseltune::codec GTest::gtest_main)
gtest_discover_tests(codec_tests DISCOVERY_TIMEOUT 60)
