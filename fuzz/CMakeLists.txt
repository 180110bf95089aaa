# The parsers' fuzzing entry points (a small library the regression replay test links too) and,
# with IMITATE_BUILD_FUZZERS (clang), one libFuzzer harness per parser: fuzz_<target>, seeded
# from corpus/<target>/. scripts/fuzz.sh runs them; crashes go to regressions/<target>/, which
# tests/fuzz/fuzz_regressions_test.cpp replays in the normal suite.
add_library(imitate_fuzz_entry STATIC entry_points.cpp)
target_include_directories(imitate_fuzz_entry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imitate_fuzz_entry
  PUBLIC imitate::core imitate::collision imitate::experiments imitate_evaluate_line)
imitate_warnings(imitate_fuzz_entry)
if(IMITATE_FUZZ_COVERAGE_FLAGS)
  target_compile_options(imitate_fuzz_entry PRIVATE ${IMITATE_FUZZ_COVERAGE_FLAGS})
endif()

if(IMITATE_BUILD_FUZZERS)
  set(IMITATE_FUZZ_TARGETS
    demonstrations_csv scene_yaml experiment_spec suite_family solution_library model_json
    problem_json
    evaluate_line)
  foreach(t IN LISTS IMITATE_FUZZ_TARGETS)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE imitate_fuzz_entry)
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    imitate_warnings(fuzz_${t})
  endforeach()
  list(TRANSFORM IMITATE_FUZZ_TARGETS PREPEND fuzz_)
  add_custom_target(fuzzers)
  add_dependencies(fuzzers ${IMITATE_FUZZ_TARGETS})
endif()
