# The hostile-client tests: a `vesseltune serve` child process on loopback per
# suite, raw sockets, memory read from /proc. Each suite is bounded in time.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(suite errors bombs connections origin kill disk heavy_work smuggling csv_injection corrupt memory)
  add_test(NAME hardening.${suite}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${suite}_test.py $<TARGET_FILE:vesseltune>)
  # 77: every test of the suite skipped (harness.main), e.g. no tmpfs mount for
  # the disk test or no nginx for the smuggling suite: ctest shows it skipped.
  set_tests_properties(hardening.${suite} PROPERTIES TIMEOUT 300 LABELS hardening SKIP_RETURN_CODE 77)
  # Under AddressSanitizer, resident memory says nothing about the server (freed
  # blocks wait in a 256 MB quarantine, every allocation has shadow memory): the
  # memory bounds are asserted by the release build's run of the same tests.
  if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
    set_tests_properties(hardening.${suite} PROPERTIES ENVIRONMENT VESSELTUNE_SANITIZED=1)
  endif()
endforeach()
# The connection tests measure latency: alone, not beside the rest of the suite.
set_tests_properties(hardening.connections PROPERTIES RUN_SERIAL TRUE)
