if(NOT TARGET imitate::collision)
  message(STATUS "imitate::collision not there yet: experiments skipped")
  return()
endif()
# imitate::experiments: problem setup from flags and files, later the method registry, the
# experiment harness and the report. The `imitate` CLI is built on it.
imitate_add_library(experiments
  SOURCES
    src/problem_setup.cpp
    src/problem_options.cpp
    src/method_registry.cpp
    src/hybrid_methods.cpp
    src/modulation_methods.cpp
    src/problem_description.cpp
    src/experiment_spec.cpp
    src/suite.cpp
    src/solution_library.cpp
    src/warm_start.cpp
    src/transfer.cpp
    src/record.cpp
    src/results_reader.cpp
    src/runner.cpp
    src/runner_mpi.cpp
    src/report.cpp
    src/report/results.cpp
    src/report/stats.cpp
    src/report/format.cpp
    src/report/tables.cpp
    src/report/gnuplot.cpp
    src/report/plot_style.cpp
    src/report/scene_draw.cpp
    src/report/fig_profile.cpp
    src/report/fig_paths.cpp
    src/report/fig_trials.cpp
    src/report/paper_reference.cpp
    src/report/paper_section.cpp
    src/report/suite_report.cpp
  FUZZ_SOURCES
    src/experiment_spec.cpp
    src/suite.cpp
    src/problem_description.cpp
    src/problem_options.cpp
    src/problem_setup.cpp
  PUBLIC_DEPS imitate::core imitate::collision imitate::adapt imitate::baselines
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)

# The paper's reference numbers (specs/paper_reference.yaml) are built in, so the report works
# from any directory and after install; editing the file reconfigures.
file(READ specs/paper_reference.yaml IMITATE_PAPER_REFERENCE_YAML)
if(IMITATE_PAPER_REFERENCE_YAML MATCHES "\\)imitate_yaml")
  message(FATAL_ERROR "specs/paper_reference.yaml must not contain ')imitate_yaml'")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS specs/paper_reference.yaml)
configure_file(src/report/paper_reference_data.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_reference_data.hpp @ONLY)
target_include_directories(imitate_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The git revision the records name, found at every build (cmake/git_revision.cmake): a
# revision found at configure time went stale with every later commit built in the same tree.
add_custom_target(imitate_git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.hpp
  VERBATIM)
add_dependencies(imitate_experiments imitate_git_revision)

# The `imitate evaluate` line parser, shared with its fuzzer (fuzz/).
add_library(imitate_evaluate_line STATIC cli/evaluate_line.cpp)
target_include_directories(imitate_evaluate_line PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(imitate_evaluate_line PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
imitate_warnings(imitate_evaluate_line)
if(IMITATE_FUZZ_COVERAGE_FLAGS)
  target_compile_options(imitate_evaluate_line PRIVATE ${IMITATE_FUZZ_COVERAGE_FLAGS})
endif()

add_executable(imitate
  cli/main.cpp
  cli/cli_common.cpp
  cli/cmd_pipeline.cpp
  cli/cmd_rollout.cpp
  cli/cmd_adapt.cpp
  cli/cmd_problem.cpp
  cli/cmd_experiment.cpp)
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(imitate_experiments PRIVATE MPI::MPI_CXX)
  target_compile_definitions(imitate_experiments PRIVATE IMITATE_WITH_MPI)
endif()
target_link_libraries(imitate PRIVATE imitate::experiments imitate_evaluate_line CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
imitate_warnings(imitate)
if(TARGET imitate_adapt_pagmo)  # the CMA-ES/xNES engine, opened at run time (adapt/CMakeLists.txt)
  add_dependencies(imitate imitate_adapt_pagmo)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(imitate PRIVATE MPI::MPI_CXX)
  target_compile_definitions(imitate PRIVATE IMITATE_WITH_MPI)
endif()
install(TARGETS imitate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES specs/paper.yaml specs/panda.yaml specs/paper_reference.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/imitate/specs)
# The benchmark suite and its families (standard.yaml finds them in families/ beside it).
install(FILES suites/standard.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/imitate/suites)
install(DIRECTORY suites/families DESTINATION ${CMAKE_INSTALL_DATADIR}/imitate/suites
  FILES_MATCHING PATTERN "*.yaml")
