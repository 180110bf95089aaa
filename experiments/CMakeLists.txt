if(NOT TARGET imitate::collision)
  message(STATUS "imitate::collision not there yet: experiments skipped")
  return()
endif()
# imitate::experiments: problem setup from flags and files, later the method registry, the
# experiment harness and the report. The `imitate` CLI is built on it.
imitate_add_library(experiments
  SOURCES
    src/problem_setup.cpp
    src/method_registry.cpp
    src/problem_description.cpp
  PUBLIC_DEPS imitate::core imitate::collision imitate::adapt imitate::baselines
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

add_executable(imitate
  cli/main.cpp
  cli/cli_common.cpp
  cli/cmd_pipeline.cpp
  cli/cmd_rollout.cpp
  cli/cmd_adapt.cpp
  cli/cmd_problem.cpp)
target_link_libraries(imitate PRIVATE imitate::experiments CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
imitate_warnings(imitate)
install(TARGETS imitate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES specs/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/imitate OPTIONAL)
