# tests for imitate::baselines (one file per unit). They build problems of the default scene with
# imitate_test_support (core and collision only, no experiments) and check names and return
# codes against NLopt's and Ipopt's own headers.
find_package(NLopt CONFIG REQUIRED)
imitate_add_test(baselines_nlopt_method_test SOURCES nlopt_method_test.cpp
  LIBS imitate::baselines imitate_test_support NLopt::nlopt Threads::Threads)
imitate_add_test(baselines_ipopt_method_test SOURCES ipopt_method_test.cpp
  LIBS imitate::baselines imitate_test_support Threads::Threads)
imitate_add_test(baselines_ghost_programme_test SOURCES ghost_programme_test.cpp
  LIBS imitate::baselines imitate_test_support)
imitate_add_test(baselines_ompl_method_test SOURCES ompl_method_test.cpp
  LIBS imitate::baselines imitate_test_support)
imitate_add_test(baselines_method_allocation_test SOURCES method_allocation_test.cpp
  LIBS imitate::baselines imitate_test_support)
target_link_libraries(baselines_method_allocation_test PRIVATE imitate_alloc_counter)
