# The HTTP/JSON API and the `vesseltune` CLI. JSON lives here only: the engine
# never sees it. Sources are globbed so sub-commands are added by creating files.
file(GLOB SERVER_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SERVER_LIB_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(vesseltune_server STATIC ${SERVER_LIB_SOURCES})
add_library(vesseltune::server ALIAS vesseltune_server)
target_include_directories(vesseltune_server PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vesseltune_server PUBLIC vesseltune::engine vesseltune::tuning vesseltune::db
                      nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(vesseltune_server PUBLIC VESSELTUNE_VERSION="${VESSELTUNE_GIT_DESCRIBE}")

add_executable(vesseltune main.cpp)
target_link_libraries(vesseltune PRIVATE vesseltune::server)

# cpp-httplib: Debian ships the split build (declarations in httplib.h, the code
# in libcpp-httplib.so compiled with OpenSSL, zlib and brotli support), so the
# header must be compiled with the same CPPHTTPLIB_* defines as the library:
# pkg-config gives both, keeping the class layouts identical on both sides.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(vesseltune_server PUBLIC PkgConfig::HTTPLIB)

# docs/openapi.yaml compiled in, served at /api/openapi.yaml (CMake re-runs the
# generation whenever the file changes).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/docs/openapi.yaml)
file(READ ${CMAKE_SOURCE_DIR}/docs/openapi.yaml VESSELTUNE_OPENAPI_YAML)
configure_file(openapi_embed.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/openapi_embed.cpp @ONLY)
target_sources(vesseltune_server PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/openapi_embed.cpp)
