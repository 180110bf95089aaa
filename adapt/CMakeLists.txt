# imitate::adapt: the stochastic policy and the policy-improvement methods (eNAC first; PI^BB,
# PoWER and pagmo2's CMA-ES / xNES in parameter space).
find_package(Pagmo CONFIG REQUIRED)
imitate_add_library(adapt
  SOURCES
    src/stepwise_policy.cpp
    src/enac_critic.cpp
    src/nac.cpp
    src/parameter_exploration.cpp
    src/pibb.cpp
    src/power.cpp
    src/pagmo_methods.cpp
    src/pagmo_loader.cpp
    src/adapt_registry.cpp
  PUBLIC_DEPS imitate::core
  PRIVATE_DEPS ${CMAKE_DL_LIBS})
# CMA-ES and xNES run pagmo, whose loading costs every process ~50 ms: in a shared build they
# live in a module that the first solve opens from libimitate_adapt's directory
# (src/pagmo_engine.hpp), so processes that never run them do not load pagmo at all.
if(BUILD_SHARED_LIBS)
  add_library(imitate_adapt_pagmo MODULE src/pagmo_engine.cpp)
  set_target_properties(imitate_adapt_pagmo PROPERTIES PREFIX "lib" OUTPUT_NAME imitate_adapt_pagmo)
  target_link_libraries(imitate_adapt_pagmo PRIVATE imitate::adapt Pagmo::pagmo)
  imitate_warnings(imitate_adapt_pagmo)
  install(TARGETS imitate_adapt_pagmo LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
else()
  target_sources(imitate_adapt PRIVATE src/pagmo_engine.cpp)
  target_link_libraries(imitate_adapt PRIVATE Pagmo::pagmo)
  target_compile_definitions(imitate_adapt PRIVATE IMITATE_PAGMO_LINKED)
endif()
