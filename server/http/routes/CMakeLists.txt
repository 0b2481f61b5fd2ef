# The API's resources: one file per resource, and the route table.
add_library(vesseltune_routes STATIC
  catalog.cpp
  compare.cpp
  downloads.cpp downloads.h
  routes.h
  runs.cpp
  scenario_preview.cpp
  scenarios.cpp
  service.cpp
  table.cpp
  tunings.cpp)
add_library(vesseltune::routes ALIAS vesseltune_routes)
target_link_libraries(vesseltune_routes PUBLIC vesseltune::http
                      PRIVATE vesseltune::jobs vesseltune::store vesseltune::study vesseltune::codec)
