find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# imitate_add_test(<name> SOURCES <file>... LIBS <target>...)
# One GoogleTest executable per unit, registered with ctest test by test.
function(imitate_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(${name} PRIVATE
    IMITATE_SHARED_DIR="${IMITATE_SHARED_DIR}"
    IMITATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    IMITATE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(IMITATE_SANITIZE)
    target_compile_definitions(${name} PRIVATE IMITATE_SANITIZED=1)
  endif()
  imitate_warnings(${name})
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(collision)
add_subdirectory(adapt)
add_subdirectory(baselines)
add_subdirectory(experiments)
if(IMITATE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(fuzz)
