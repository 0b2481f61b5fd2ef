find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME deploy.compose_and_dockerfile
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docker_files_test.py ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE:vesseltune>)
add_test(NAME deploy.remote_tune_and_nightly
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/remote_tune_test.py $<TARGET_FILE:vesseltune>)
set_tests_properties(deploy.remote_tune_and_nightly PROPERTIES TIMEOUT 600)

# The dashboard test carries the label the image build and browser-less machines leave out.
add_test(NAME deploy.browser_label COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${CMAKE_BINARY_DIR} -N -L browser)
set_tests_properties(deploy.browser_label PROPERTIES PASS_REGULAR_EXPRESSION "web\\.dashboard")

add_test(NAME deploy.nginx_config COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/nginx_config_test.sh ${CMAKE_SOURCE_DIR})

# The image and the compose stack for real (scripts/container-test), wherever podman is
# installed (scripts/setup installs it): ./scripts/test runs it. It runs alone (it
# builds images on both cores) and is skipped (exit 77) when not run as root.
# `ctest -LE container` leaves it out; -DVESSELTUNE_CONTAINER_TEST=OFF unregisters it.
option(VESSELTUNE_CONTAINER_TEST "Register scripts/container-test with ctest (needs podman)" ON)
find_program(PODMAN_EXECUTABLE podman)
if(PODMAN_EXECUTABLE AND VESSELTUNE_CONTAINER_TEST)
  add_test(NAME deploy.container COMMAND ${CMAKE_SOURCE_DIR}/scripts/container-test)
  set_tests_properties(deploy.container PROPERTIES LABELS container TIMEOUT 2700 RUN_SERIAL TRUE
                       SKIP_RETURN_CODE 77)
endif()

add_test(NAME deploy.health_url
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/health_url_test.py $<TARGET_FILE:vesseltune>)
add_test(NAME deploy.db_backup_cli
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/db_cli_test.py $<TARGET_FILE:vesseltune>)
