# The dashboard in real headless Chromium (Debian's /usr/bin/chromium) driven by
# playwright-core from web/node_modules; screenshots and figures.json land in
# build/tests/web/. Fails, never skips, when node, chromium or the vendored
# uPlot is missing (scripts/setup provides all three).
find_program(NODE_EXECUTABLE NAMES node nodejs)
if(NOT NODE_EXECUTABLE)
  set(NODE_EXECUTABLE node)
endif()
add_test(NAME web.dashboard
         COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/dashboard.test.mjs
                 $<TARGET_FILE:vesseltune> ${CMAKE_SOURCE_DIR}/web ${CMAKE_CURRENT_BINARY_DIR})
# Label browser: `ctest -LE browser` leaves it out where no browser is installed.
set_tests_properties(web.dashboard PROPERTIES TIMEOUT 900 LABELS browser)

# The Scenarios page (editor from the schema, preview, save, use in run), on its own server.
add_test(NAME web.scenarios
         COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scenarios.test.mjs
                 $<TARGET_FILE:vesseltune> ${CMAKE_SOURCE_DIR}/web ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(web.scenarios PROPERTIES TIMEOUT 900 LABELS browser)

# The tuning job view's ensemble box plots and Pareto scatter, on their own server.
add_test(NAME web.tuning_job_view
         COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tuning_job_view.test.mjs
                 $<TARGET_FILE:vesseltune> ${CMAKE_SOURCE_DIR}/web ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(web.tuning_job_view PROPERTIES TIMEOUT 900 LABELS browser)

# The dashboard's CSV export on its own (no browser): formula injection is neutralised.
add_test(NAME web.csv_export COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/csv.test.mjs ${CMAKE_SOURCE_DIR}/web)
