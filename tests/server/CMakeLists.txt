# The server's tests, one folder per layer of server/ (codec, study, store, jobs,
# http, cli), and the layering check on the real tree and on a planted
# forbidden include.
add_subdirectory(codec)
add_subdirectory(study)
add_subdirectory(store)
add_subdirectory(http)
add_subdirectory(cli)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME architecture.layering
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.py ${CMAKE_SOURCE_DIR})
