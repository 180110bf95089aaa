# imitate_test_support: helpers shared by the tests of every layer (a counting allocator, the
# default Problem built from core and collision alone, a problem with a known optimum). It
# depends on core and collision only, so that no test below experiments links experiments.
add_library(imitate_test_support STATIC alloc_counter.cpp default_problem.cpp
  trial_allocations.cpp)
target_include_directories(imitate_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(imitate_test_support PUBLIC imitate::core imitate::collision ${CMAKE_DL_LIBS})
if(IMITATE_SANITIZE)
  target_compile_definitions(imitate_test_support PRIVATE IMITATE_SANITIZED=1)
endif()
imitate_warnings(imitate_test_support)
