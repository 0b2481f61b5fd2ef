# Engine and study results <-> database rows, on a real SQLite file.
add_executable(store_tests study_storage_test.cpp)
target_link_libraries(store_tests PRIVATE vesseltune::store GTest::gtest_main)
gtest_discover_tests(store_tests DISCOVERY_TIMEOUT 60)
