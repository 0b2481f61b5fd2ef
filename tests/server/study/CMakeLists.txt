# The comparison study: compare, reproduce, the paper's variants and the stress ablation.
add_executable(study_tests
  comparison_test.cpp
  paper_variants_test.cpp
  reproduction_test.cpp
  stress_ablation_test.cpp)
target_link_libraries(study_tests PRIVATE vesseltune::study GTest::gtest_main)
gtest_discover_tests(study_tests DISCOVERY_TIMEOUT 60)
