# imitate::baselines: NLopt and Ipopt (later OMPL) behind the shared Method interface, on the same
# Problem, reward and budget as NAC. The solver libraries stay private: no public header includes
# them.
find_package(NLopt CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

imitate_add_library(baselines
  SOURCES
    src/nlopt_method.cpp
    src/ghost_programme.cpp
    src/ipopt_method.cpp
    src/baseline_registry.cpp
  PUBLIC_DEPS imitate::core imitate::collision
  PRIVATE_DEPS NLopt::nlopt PkgConfig::IPOPT Threads::Threads)

# The measurement driver (not installed, not a test; build it by name). It builds problems with
# imitate::experiments like the CLI does; the library itself never links experiments.
add_executable(baseline_driver EXCLUDE_FROM_ALL tools/baseline_driver.cpp)
target_link_libraries(baseline_driver PRIVATE imitate_baselines imitate_experiments)
imitate_warnings(baseline_driver)
