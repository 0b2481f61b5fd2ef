# Engine, tuning and study results <-> database rows.
add_library(vesseltune_store STATIC
  comparison_answer.cpp comparison_answer.h
  run_storage.cpp run_storage.h
  spooled_record.cpp spooled_record.h
  scenario_storage.cpp scenario_storage.h
  study_storage.cpp study_storage.h
  tuning_job_json.cpp tuning_job_json.h
  tuning_store.cpp tuning_store.h
  version.cpp)
add_library(vesseltune::store ALIAS vesseltune_store)
target_link_libraries(vesseltune_store PUBLIC vesseltune::study vesseltune::codec vesseltune::db)
# version.cpp alone reads the generated header, so a new version recompiles one file.
target_include_directories(vesseltune_store PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_dependencies(vesseltune_store vesseltune_version)
