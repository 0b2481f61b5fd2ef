cmake_minimum_required(VERSION 3.25)
project(vesseltune VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wpedantic)

# The engine version stamped on every stored run: -DVESSELTUNE_VERSION=... when
# given (the image build, which has no .git), else git describe, taken at every
# build by the target vesseltune_version (cmake/version.cmake), so a commit
# changes it without re-running cmake.
set(VESSELTUNE_VERSION "" CACHE STRING "version stamped on stored runs (default: git describe at build time)")
set(VESSELTUNE_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/vesseltune_version.h)
set(VESSELTUNE_VERSION_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${VESSELTUNE_VERSION_HEADER}
    -DFALLBACK=${PROJECT_VERSION} -DFORCED=${VESSELTUNE_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${VESSELTUNE_VERSION_ARGS})  # the header exists before the first build
add_custom_target(vesseltune_version
  COMMAND ${CMAKE_COMMAND} ${VESSELTUNE_VERSION_ARGS}
  BYPRODUCTS ${VESSELTUNE_VERSION_HEADER}
  COMMENT "Stamping the version (git describe)"
  VERBATIM)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(NLopt REQUIRED)
find_package(pagmo 2.18 REQUIRED)
find_package(Threads REQUIRED)
# Open MPI for `tune --mpi` (docs/scale.md); a build without it refuses --mpi.
# scripts/sanitize turns it off: Open MPI's own allocations would fail the leak checks.
option(VESSELTUNE_WITH_MPI "build tune --mpi when Open MPI is found" ON)
set(VESSELTUNE_HAVE_MPI OFF)
if(VESSELTUNE_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, not the deprecated C++ bindings
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(VESSELTUNE_HAVE_MPI ON)
  else()
    message(STATUS "Open MPI not found: tune --mpi is left out (apt-get install libopenmpi-dev openmpi-bin)")
  endif()
endif()

# Empty (the default): link Debian's split libcpp-httplib.so. A folder holding
# cpp-httplib's single-header httplib.h: compile the library into our code
# instead (scripts/sanitize, so that the sanitizers instrument it too).
set(VESSELTUNE_HTTPLIB_HEADER_ONLY_DIR "" CACHE PATH "folder of a single-header httplib.h compiled in instead of libcpp-httplib.so")

include(CTest)

add_subdirectory(engine)
add_subdirectory(tuning)
add_subdirectory(db)
add_subdirectory(server)

if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

option(VESSELTUNE_BUILD_BENCH "Build the benchmarks in bench/" ON)
if(VESSELTUNE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

install(TARGETS vesseltune RUNTIME DESTINATION bin)
install(DIRECTORY web/ DESTINATION share/vesseltune/web
        PATTERN "node_modules" EXCLUDE PATTERN "scripts" EXCLUDE
        PATTERN "package.json" EXCLUDE PATTERN "package-lock.json" EXCLUDE)
