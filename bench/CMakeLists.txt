# Benchmarks (Google Benchmark): figures are measured here, never in unit tests.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  if(name STREQUAL "backup_bench")
    target_link_libraries(${name} PRIVATE vesseltune::db)  # a one-shot figure of db/ alone, its own main
  else()
    target_link_libraries(${name} PRIVATE vesseltune::server benchmark::benchmark)
  endif()
endforeach()

# The MPI work queue's figures (docs/scale.md): its own main, run under mpirun.
if(VESSELTUNE_HAVE_MPI)
  add_executable(mpi_figure mpi_figure.cpp)
  target_link_libraries(mpi_figure PRIVATE vesseltune::server MPI::MPI_CXX)
endif()
