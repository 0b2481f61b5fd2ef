# The `vesseltune` sub-commands (one file each) and what only they use; main.cpp
# is the binary (server/CMakeLists.txt).
add_library(vesseltune_cli STATIC
  args.cpp args.h
  catalog.cpp
  command_table.cpp
  commands.h
  common.cpp common.h
  compare.cpp
  failure.cpp failure.h
  nightly.cpp
  nightly_schedule.cpp nightly_schedule.h
  remote_tuning.cpp remote_tuning.h
  reproduce.cpp
  db.cpp
  runs.cpp
  scenarios.cpp
  serve.cpp
  server_url.cpp server_url.h
  transport_error.cpp transport_error.h
  scenario_sample.cpp
  simulate.cpp
  tune_spec_flags.cpp tune_spec_flags.h
  tune.cpp
  tune_progress.cpp tune_progress.h
  tunings.cpp
  version.cpp)
add_library(vesseltune::cli ALIAS vesseltune_cli)
target_link_libraries(vesseltune_cli PUBLIC vesseltune::mpi vesseltune::routes vesseltune::http vesseltune::jobs vesseltune::store
                      vesseltune::study vesseltune::codec)
