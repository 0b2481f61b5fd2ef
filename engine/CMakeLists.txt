# The simulation engine: plant, references, disturbances, controllers,
# observers, integrator, metrics. Depends on Eigen only: no JSON, I/O or SQL.
# Sources are globbed so that each controller's files are added by creating them.
file(GLOB_RECURSE ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vesseltune_engine STATIC ${ENGINE_SOURCES})
add_library(vesseltune::engine ALIAS vesseltune_engine)
target_include_directories(vesseltune_engine PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vesseltune_engine PUBLIC Eigen3::Eigen)
target_compile_definitions(vesseltune_engine PUBLIC EIGEN_MPL2_ONLY)
# The step loop's sqrt, fabs and friends inline without a branch to set errno
# (nothing in the engine reads errno; the results are the same IEEE values).
target_compile_options(vesseltune_engine PRIVATE -fno-math-errno)
