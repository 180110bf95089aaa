# imitate::baselines: NLopt and Ipopt (later OMPL) behind the shared Method interface, on the same
# Problem, reward and budget as NAC. The solver libraries stay private: no public header includes
# them.
find_package(NLopt CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# OMPL 1.5 has no imported target: wrap its variables (headers as SYSTEM) in an INTERFACE target.
# Its config file links Boost serialization/filesystem/system (installed separately).
find_package(ompl CONFIG REQUIRED)
if(NOT TARGET imitate_ompl_deps)
  add_library(imitate_ompl_deps INTERFACE)
  target_include_directories(imitate_ompl_deps SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(imitate_ompl_deps INTERFACE ${OMPL_LIBRARIES})
endif()

imitate_add_library(baselines
  SOURCES
    src/nlopt_method.cpp
    src/ghost_programme.cpp
    src/ipopt_method.cpp
    src/baseline_registry.cpp
    src/ompl_method.cpp
    src/ompl_planners.cpp
  PUBLIC_DEPS imitate::core imitate::collision
  PRIVATE_DEPS NLopt::nlopt PkgConfig::IPOPT Threads::Threads
    $<BUILD_INTERFACE:imitate_ompl_deps>)
