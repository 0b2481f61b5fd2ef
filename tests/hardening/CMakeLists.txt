# The hostile-client tests: a `vesseltune serve` child process on loopback per
# suite, raw sockets, memory read from /proc. Each suite is bounded in time.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(suite errors bombs connections origin kill disk heavy_work smuggling csv_injection corrupt)
  add_test(NAME hardening.${suite}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${suite}_test.py $<TARGET_FILE:vesseltune>)
  set_tests_properties(hardening.${suite} PROPERTIES TIMEOUT 300 LABELS hardening)
  # Under AddressSanitizer, resident memory says nothing about the server (freed
  # blocks wait in a 256 MB quarantine, every allocation has shadow memory): the
  # memory bounds are asserted by the release build's run of the same tests.
  if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
    set_tests_properties(hardening.${suite} PROPERTIES ENVIRONMENT VESSELTUNE_SANITIZED=1)
  endif()
endforeach()
# Without permission to mount a tmpfs the full-disk test exits 77: shown as skipped.
set_tests_properties(hardening.disk PROPERTIES SKIP_RETURN_CODE 77)
# The connection tests measure latency: alone, not beside the rest of the suite.
set_tests_properties(hardening.connections PROPERTIES RUN_SERIAL TRUE)
# The smuggling suite runs the proxy's nginx.conf in a real nginx: skipped
# (exit 77) where nginx is not installed.
set_tests_properties(hardening.smuggling PROPERTIES SKIP_RETURN_CODE 77)
