find_package(benchmark CONFIG REQUIRED)

# imitate_add_benchmark(<name> SOURCES <file>... LIBS <target>...)
function(imitate_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  imitate_warnings(${name})
endfunction()

imitate_add_benchmark(bench_core SOURCES bench_core.cpp LIBS imitate::core)

imitate_add_benchmark(bench_collision SOURCES bench_collision.cpp LIBS imitate::collision)

imitate_add_benchmark(bench_baselines SOURCES bench_baselines.cpp LIBS imitate::baselines)

imitate_add_benchmark(bench_modulation SOURCES bench_modulation.cpp LIBS imitate::collision)
