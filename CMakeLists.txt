cmake_minimum_required(VERSION 3.22)
project(imitate VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Obstacle-aware imitation learning: GMM/GMR-modulated dynamical systems adapted by reinforcement learning")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build the imitate libraries as shared libraries" ON)
option(IMITATE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(IMITATE_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(IMITATE_WERROR "Treat warnings in project code as errors" ON)
option(IMITATE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(IMITATE_BUILD_PYTHON "Build the Python module (pybind11) and its pytest suite" ON)
option(IMITATE_BUILD_FUZZERS "Build the libFuzzer harnesses in fuzz/ (clang only)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ImitateTargets)

# The installed libraries find each other (and the CLI finds them) relative to itself.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(IMITATE_SANITIZE)
  # Under ASan, Eigen switches to its handmade aligned allocator, unlike the (uninstrumented)
  # pagmo and OMPL libraries whose inline Eigen members we construct and destroy: memory would
  # be freed by the other allocator. ASan's malloc is 16-byte aligned on x86_64 (checked), which
  # is all Eigen needs here, so keep the libraries' choice.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  # No alignment check: OMPL's informed samplers (in the uninstrumented libompl) bind a
  # reference to an empty Eigen matrix's data through an Eigen template that resolves to an
  # instrumented copy in our libraries; UBSan would abort inside OMPL's code.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=alignment -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(IMITATE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "IMITATE_BUILD_FUZZERS needs clang (libFuzzer), not "
      "${CMAKE_CXX_COMPILER_ID}: configure with -DCMAKE_CXX_COMPILER=clang++-14, or use the asan "
      "preset (Debian: apt-get install clang-14 libfuzzer-14-dev)")
  endif()
  # The libraries get libFuzzer's coverage instrumentation (imitate_add_library), the harnesses
  # link its runtime; the tests need neither.
  set(IMITATE_FUZZ_COVERAGE_FLAGS -fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(fcl CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(urdfdom CONFIG REQUIRED)
find_package(tinyxml2 CONFIG REQUIRED)
find_package(Threads REQUIRED)

# Source of truth for paths to the shared data used by tests (real data nobody here wrote).
set(IMITATE_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the repository")

add_subdirectory(core)
add_subdirectory(collision)
add_subdirectory(adapt)
add_subdirectory(baselines)
add_subdirectory(experiments)
if(IMITATE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# fuzz/: the parsers' entry points (the fuzzers' and the regression replay test's), the
# harnesses themselves with IMITATE_BUILD_FUZZERS.
if(IMITATE_BUILD_TESTS OR IMITATE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(IMITATE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(IMITATE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# ---- install / export ----------------------------------------------------------------------
install(EXPORT imitateTargets
  NAMESPACE imitate::
  FILE imitateTargets.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/imitate)
configure_package_config_file(cmake/imitateConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/imitateConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/imitate)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/imitateConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/imitateConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/imitateConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/imitate)
