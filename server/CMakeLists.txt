# The HTTP/JSON API and the `vesseltune` CLI, one library per layer (lowest
# first). JSON lives here only: the engine never sees it. Each layer links only
# the layers it may use (docs/architecture.md, "Allowed includes"), and the
# layering check below fails the build when a file includes a header of a
# layer it may not use.
add_subdirectory(codec)
add_subdirectory(study)
add_subdirectory(store)
add_subdirectory(jobs)
add_subdirectory(http)
add_subdirectory(http/routes)
add_subdirectory(mpi)
add_subdirectory(cli)

# Everything above, for the tests and benchmarks that reach into several layers.
add_library(vesseltune_server INTERFACE)
add_library(vesseltune::server ALIAS vesseltune_server)
target_link_libraries(vesseltune_server INTERFACE vesseltune::cli)

# Here (not in cli/) so that the binary stays at build/server/vesseltune.
add_executable(vesseltune cli/main.cpp)
target_link_libraries(vesseltune PRIVATE vesseltune::cli)

# The layering check: every #include in server/ (and engine/, tuning/, db/)
# against the allowed-edges table in docs/architecture.md. It runs whenever a
# source or the table changes, and the binary depends on it, so a forbidden
# include fails the build.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
file(GLOB_RECURSE VESSELTUNE_LAYERED_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/server/*.h ${CMAKE_SOURCE_DIR}/server/*.cpp ${CMAKE_SOURCE_DIR}/server/*.in
     ${CMAKE_SOURCE_DIR}/engine/*.h ${CMAKE_SOURCE_DIR}/engine/*.cpp
     ${CMAKE_SOURCE_DIR}/tuning/*.h ${CMAKE_SOURCE_DIR}/tuning/*.cpp
     ${CMAKE_SOURCE_DIR}/db/*.h ${CMAKE_SOURCE_DIR}/db/*.cpp)
set(VESSELTUNE_LAYERS_STAMP ${CMAKE_CURRENT_BINARY_DIR}/layers_checked.stamp)
add_custom_command(
  OUTPUT ${VESSELTUNE_LAYERS_STAMP}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_layers.py --root ${CMAKE_SOURCE_DIR}
  COMMAND ${CMAKE_COMMAND} -E touch ${VESSELTUNE_LAYERS_STAMP}
  DEPENDS ${CMAKE_SOURCE_DIR}/scripts/check_layers.py ${CMAKE_SOURCE_DIR}/docs/architecture.md
          ${VESSELTUNE_LAYERED_SOURCES}
  COMMENT "Checking the include layering against docs/architecture.md"
  VERBATIM)
add_custom_target(vesseltune_layers ALL DEPENDS ${VESSELTUNE_LAYERS_STAMP})
add_dependencies(vesseltune vesseltune_layers)
