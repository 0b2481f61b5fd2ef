# The hostile-client tests: a `vesseltune serve` child process on loopback per
# suite, raw sockets, memory read from /proc. Each suite is bounded in time.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(suite errors bombs connections origin kill disk heavy_work)
  add_test(NAME hardening.${suite}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${suite}_test.py $<TARGET_FILE:vesseltune>)
  set_tests_properties(hardening.${suite} PROPERTIES TIMEOUT 300)
endforeach()
# The connection tests measure latency: alone, not beside the rest of the suite.
set_tests_properties(hardening.connections PROPERTIES RUN_SERIAL TRUE)
