# The work queue of `vesseltune tune --mpi`: its message format always (tested
# everywhere, sanitizer builds included), the MPI ranks only when Open MPI was
# found (VESSELTUNE_HAVE_MPI); without it --mpi is refused with a clear error.
add_library(vesseltune_mpi STATIC wire.cpp wire.h mpi_job.h)
add_library(vesseltune::mpi ALIAS vesseltune_mpi)
target_link_libraries(vesseltune_mpi PUBLIC vesseltune::tuning PRIVATE vesseltune::codec)
if(VESSELTUNE_HAVE_MPI)
  target_sources(vesseltune_mpi PRIVATE mpi_job.cpp)
  target_link_libraries(vesseltune_mpi PRIVATE MPI::MPI_CXX)
else()
  target_sources(vesseltune_mpi PRIVATE mpi_job_none.cpp)
endif()
