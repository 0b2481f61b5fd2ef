# The argument parser and its help, the nightly schedule, the server URL (unit level).
add_executable(cli_tests args_test.cpp nightly_schedule_test.cpp server_url_test.cpp)
target_link_libraries(cli_tests PRIVATE vesseltune::cli GTest::gtest_main)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)

# The `vesseltune` binary as a user runs it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli.simulate_and_catalog
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py $<TARGET_FILE:vesseltune>)
add_test(NAME cli.runs_storage
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/runs_test.py $<TARGET_FILE:vesseltune>)
add_test(NAME study.compare_and_reproduce_cli
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study_cli_test.py $<TARGET_FILE:vesseltune>)
add_test(NAME cli.tune_db_stores_best_runs
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tune_db_test.py $<TARGET_FILE:vesseltune>)
add_test(NAME cli.conventions
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/conventions_test.py $<TARGET_FILE:vesseltune>)
# The tune end-to-end tests (result shape, exit statuses, kill and resume); its
# ctest name is older than this folder's tune tests.
add_test(NAME tuning.cli_tune
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tune_end_to_end_test.py $<TARGET_FILE:vesseltune>)
add_test(NAME cli.tune_progress_and_tunings
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tune_cli_test.py $<TARGET_FILE:vesseltune>)
set_tests_properties(cli.tune_progress_and_tunings PROPERTIES TIMEOUT 600)
add_test(NAME scenarios.docs_examples
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scenarios_test.py $<TARGET_FILE:vesseltune>
                 ${CMAKE_SOURCE_DIR}/docs/scenarios.md)
set_tests_properties(scenarios.docs_examples PROPERTIES TIMEOUT 300)
add_test(NAME cli.tune_ensembles_pareto_and_objective_flags
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tune_json_test.py $<TARGET_FILE:vesseltune>)
set_tests_properties(cli.tune_ensembles_pareto_and_objective_flags PROPERTIES TIMEOUT 900)
