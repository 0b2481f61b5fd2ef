# libFuzzer targets (clang only; scripts/sanitize builds them in the ASan+UBSan
# build with -DVESSELTUNE_FUZZ=ON and runs each from its seed corpus in
# corpus/<entry>). One source, one executable per entry point of outside bytes.
option(VESSELTUNE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(NOT VESSELTUNE_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VESSELTUNE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
add_custom_target(vesseltune_fuzz)
foreach(entry http run compare tuning patch scenario stored_scenario query cursor)
  add_executable(fuzz_${entry} fuzz_api.cpp)
  target_compile_definitions(fuzz_${entry} PRIVATE FUZZ_ENTRY="${entry}")
  target_link_libraries(fuzz_${entry} PRIVATE vesseltune::server)
  target_link_options(fuzz_${entry} PRIVATE -fsanitize=fuzzer)
  add_dependencies(vesseltune_fuzz fuzz_${entry})
endforeach()
# The stored-series decoder: a compressed channel read from a file (db only).
add_executable(fuzz_series fuzz_series.cpp)
target_link_libraries(fuzz_series PRIVATE vesseltune::db)
target_link_options(fuzz_series PRIVATE -fsanitize=fuzzer)
add_dependencies(vesseltune_fuzz fuzz_series)
# Request framing: arbitrary bytes, then a victim request on the same stream.
add_executable(fuzz_framing fuzz_framing.cpp)
target_link_libraries(fuzz_framing PRIVATE vesseltune::server)
target_link_options(fuzz_framing PRIVATE -fsanitize=fuzzer)
add_dependencies(vesseltune_fuzz fuzz_framing)
