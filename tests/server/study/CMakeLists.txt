# The comparison study: baselines, the bandwidth rule, compare and reproduce.
add_executable(study_tests
  bandwidth_rule_test.cpp
  baselines_test.cpp
  comparison_test.cpp
  paper_variants_test.cpp
  reproduction_test.cpp
  stress_ablation_test.cpp)
target_link_libraries(study_tests PRIVATE vesseltune::study GTest::gtest_main)
gtest_discover_tests(study_tests DISCOVERY_TIMEOUT 60)
