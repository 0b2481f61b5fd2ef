# The MPI work queue: its message format (always, sanitizer builds included)
# and `tune --mpi` under mpirun against the local result (when the binary has
# MPI; the script skips with a message when mpirun is absent).
add_executable(mpi_tests wire_test.cpp)
target_link_libraries(mpi_tests PRIVATE vesseltune::mpi GTest::gtest_main)
gtest_discover_tests(mpi_tests DISCOVERY_TIMEOUT 60)

if(VESSELTUNE_HAVE_MPI)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME mpi.tune
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_tune_test.py $<TARGET_FILE:vesseltune>)
  set_tests_properties(mpi.tune PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
