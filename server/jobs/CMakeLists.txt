# Background jobs: the worker pool, each job's event log, the tuning-job lifecycle.
add_library(vesseltune_jobs STATIC
  event_log.cpp event_log.h
  job_error.h
  job_pool.cpp job_pool.h
  tuning_job.cpp tuning_job.h)
add_library(vesseltune::jobs ALIAS vesseltune_jobs)
target_link_libraries(vesseltune_jobs PUBLIC vesseltune::db vesseltune::tuning Threads::Threads
                      PRIVATE vesseltune::store vesseltune::codec)
