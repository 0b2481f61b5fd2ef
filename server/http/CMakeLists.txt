# The HTTP transport: the server and its route wrapper, errors, request
# helpers, server-sent events, static files, metrics, the access log.
add_library(vesseltune_http STATIC
  access_log.cpp access_log.h
  admission.cpp admission.h
  connections.cpp connections.h
  context.h
  errors.cpp errors.h
  framing.cpp framing.h
  header_block.cpp header_block.h
  memory_budget.cpp memory_budget.h
  http_lib.h
  metrics.cpp metrics.h
  openapi_embed.h
  request.cpp request.h
  route.h
  server.cpp server.h
  sse.cpp sse.h
  static_files.cpp static_files.h)
add_library(vesseltune::http ALIAS vesseltune_http)
target_link_libraries(vesseltune_http PUBLIC vesseltune::jobs vesseltune::codec vesseltune::db Threads::Threads)

# cpp-httplib: Debian ships the split build (declarations in httplib.h, the code
# in libcpp-httplib.so compiled with OpenSSL, zlib and brotli support), so the
# header must be compiled with the same CPPHTTPLIB_* defines as the library:
# pkg-config gives both, keeping the class layouts identical on both sides.
find_package(PkgConfig REQUIRED)
if(VESSELTUNE_HTTPLIB_HEADER_ONLY_DIR)
  # The sanitizer builds: the single-header httplib.h of Debian's source package
  # (same version and patches as the .so), so that the library's code is
  # compiled here with our -fsanitize flags and ThreadSanitizer sees its
  # memory accesses and atomics too; linked with the .so's own dependencies.
  if(NOT EXISTS ${VESSELTUNE_HTTPLIB_HEADER_ONLY_DIR}/httplib.h)
    message(FATAL_ERROR "VESSELTUNE_HTTPLIB_HEADER_ONLY_DIR: no httplib.h in '${VESSELTUNE_HTTPLIB_HEADER_ONLY_DIR}'")
  endif()
  # The CPPHTTPLIB_* defines come from the same cpp-httplib.pc as the .so
  # build's (its Cflags other than -I), so the two builds cannot drift apart.
  pkg_check_modules(HTTPLIB_PC REQUIRED cpp-httplib)
  set(httplib_defines ${HTTPLIB_PC_CFLAGS_OTHER})
  list(FILTER httplib_defines INCLUDE REGEX "^-DCPPHTTPLIB_")
  if(NOT httplib_defines)
    message(FATAL_ERROR "cpp-httplib.pc: no -DCPPHTTPLIB_* in its Cflags ('${HTTPLIB_PC_CFLAGS_OTHER}')")
  endif()
  pkg_check_modules(HTTPLIB_DEPS REQUIRED IMPORTED_TARGET openssl zlib libbrotlidec libbrotlienc)
  target_include_directories(vesseltune_http BEFORE PUBLIC ${VESSELTUNE_HTTPLIB_HEADER_ONLY_DIR})
  target_compile_options(vesseltune_http PUBLIC ${httplib_defines})
  target_link_libraries(vesseltune_http PUBLIC PkgConfig::HTTPLIB_DEPS)
else()
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  target_link_libraries(vesseltune_http PUBLIC PkgConfig::HTTPLIB)
endif()

# docs/openapi.yaml compiled in, served at /api/openapi.yaml (CMake re-runs the
# generation whenever the file changes).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/docs/openapi.yaml)
file(READ ${CMAKE_SOURCE_DIR}/docs/openapi.yaml VESSELTUNE_OPENAPI_YAML)
# The API version is info.version, the only line indented by exactly two spaces
# that starts with "version:" (paths and components nest deeper).
file(STRINGS ${CMAKE_SOURCE_DIR}/docs/openapi.yaml VESSELTUNE_API_VERSION_LINE REGEX "^  version: " LIMIT_COUNT 1)
string(REGEX REPLACE "^  version: \"?([^\"]+)\"?$" "\\1" VESSELTUNE_API_VERSION "${VESSELTUNE_API_VERSION_LINE}")
if(NOT VESSELTUNE_API_VERSION MATCHES "^[0-9]+\\.[0-9]+\\.[0-9]+$")
  message(FATAL_ERROR "docs/openapi.yaml: info.version must be MAJOR.MINOR.PATCH, got '${VESSELTUNE_API_VERSION}'")
endif()
configure_file(openapi_embed.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/openapi_embed.cpp @ONLY)
target_sources(vesseltune_http PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/openapi_embed.cpp)
