# imitate_add_library(<name> SOURCES ... [FUZZ_SOURCES ...] [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates the library target imitate_<name>, its alias imitate::<name>, installs it with its
# headers under include/imitate/<name>/, and applies the project's warning flags. FUZZ_SOURCES
# (a subset of SOURCES: the parsers the fuzzers drive) get libFuzzer's coverage instrumentation
# when IMITATE_BUILD_FUZZERS is on; the rest of the library does not, since its comparison
# tracing would slow every rollout of the sanitizer tests several times over.
function(imitate_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(IMITATE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

function(imitate_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;FUZZ_SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target imitate_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(imitate::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${name}
    OUTPUT_NAME imitate_${name}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  imitate_warnings(${target})
  if(IMITATE_FUZZ_COVERAGE_FLAGS AND ARG_FUZZ_SOURCES)
    set_source_files_properties(${ARG_FUZZ_SOURCES} PROPERTIES
      COMPILE_OPTIONS "${IMITATE_FUZZ_COVERAGE_FLAGS}")
  endif()
  install(TARGETS ${target} EXPORT imitateTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
