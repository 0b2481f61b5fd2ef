# JSON <-> engine and tuning types, and the CSV export of a record.
add_library(vesseltune_codec STATIC
  compare_json.cpp compare_json.h
  csv_export.cpp csv_export.h
  ensemble_json.cpp ensemble_json.h
  error_json.cpp error_json.h
  json_io.cpp json_io.h
  run_request.cpp run_request.h
  scenario_catalog.cpp scenario_catalog.h
  scenario_codec.cpp scenario_codec.h
  scenario_fields.cpp scenario_fields.h
  scenario_schema.cpp scenario_schema.h
  step_budget.cpp step_budget.h
  tuning_json.cpp tuning_json.h
  tuning_request.cpp tuning_request.h)
add_library(vesseltune::codec ALIAS vesseltune_codec)
target_link_libraries(vesseltune_codec PUBLIC vesseltune::engine vesseltune::tuning nlohmann_json::nlohmann_json)
