# imitate_test_support: helpers shared by the tests of every layer (the default Problem built from
# core and collision alone, a problem with a known optimum, an arm with a prismatic joint). It depends on core and collision only,
# so that no test below experiments links experiments.
add_library(imitate_test_support STATIC default_problem.cpp slider_arm.cpp)
target_include_directories(imitate_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(imitate_test_support PUBLIC imitate::core imitate::collision)
imitate_warnings(imitate_test_support)

# imitate_alloc_counter: the counting allocator and the per-trial allocation measure. It replaces
# the global operator new (and, outside sanitizer builds, malloc) in every executable that links
# it, so only the allocation tests do.
add_library(imitate_alloc_counter STATIC alloc_counter.cpp trial_allocations.cpp)
target_link_libraries(imitate_alloc_counter PUBLIC imitate_test_support ${CMAKE_DL_LIBS})
if(IMITATE_SANITIZE)
  target_compile_definitions(imitate_alloc_counter PRIVATE IMITATE_SANITIZED=1)
endif()
imitate_warnings(imitate_alloc_counter)
