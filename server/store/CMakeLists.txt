# Engine, tuning and study results <-> database rows.
add_library(vesseltune_store STATIC
  run_storage.cpp run_storage.h
  study_storage.cpp study_storage.h
  tuning_job_json.cpp tuning_job_json.h
  tuning_store.cpp tuning_store.h)
add_library(vesseltune::store ALIAS vesseltune_store)
target_link_libraries(vesseltune_store PUBLIC vesseltune::study vesseltune::codec vesseltune::db)
target_compile_definitions(vesseltune_store PRIVATE VESSELTUNE_VERSION="${VESSELTUNE_GIT_DESCRIBE}")
