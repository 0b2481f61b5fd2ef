# NLopt and pagmo2 auto-tuner on top of the engine.
# pagmo statically (Debian's libpagmo-dev ships libpagmo.a): the shared library
# runs every static initialiser of its benchmark problems at load time (the
# CEC 2013/2014 data tables, ~10 MB copied: half of a CLI start-up's CPU),
# while a static link takes only the objects the tuner uses. Its private
# dependency TBB then becomes ours. VESSELTUNE_PAGMO_SHARED=ON keeps the
# shared library.
option(VESSELTUNE_PAGMO_SHARED "link pagmo's shared library instead of libpagmo.a" OFF)
find_library(VESSELTUNE_PAGMO_ARCHIVE NAMES libpagmo.a)
find_library(VESSELTUNE_TBB_LIBRARY NAMES tbb)
add_library(vesseltune_pagmo INTERFACE)
if(VESSELTUNE_PAGMO_SHARED OR NOT VESSELTUNE_PAGMO_ARCHIVE OR NOT VESSELTUNE_TBB_LIBRARY)
  target_link_libraries(vesseltune_pagmo INTERFACE Pagmo::pagmo)
else()
  target_include_directories(vesseltune_pagmo INTERFACE $<TARGET_PROPERTY:Pagmo::pagmo,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(vesseltune_pagmo INTERFACE ${VESSELTUNE_PAGMO_ARCHIVE}
                        Threads::Threads Boost::boost Boost::serialization Eigen3::Eigen ${VESSELTUNE_TBB_LIBRARY})
endif()

file(GLOB_RECURSE TUNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(TUNING_SOURCES)
  add_library(vesseltune_tuning STATIC ${TUNING_SOURCES})
else()
  add_library(vesseltune_tuning INTERFACE)
endif()
add_library(vesseltune::tuning ALIAS vesseltune_tuning)
if(TUNING_SOURCES)
  target_include_directories(vesseltune_tuning PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(vesseltune_tuning PUBLIC vesseltune::engine NLopt::nlopt vesseltune_pagmo Threads::Threads)
endif()
