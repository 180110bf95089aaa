# tests for imitate::baselines (one file per unit). They build problems of the default scene with
# imitate::experiments (resolveProblem), which the library itself never links, and check names
# and return codes against NLopt's and Ipopt's own headers.
find_package(NLopt CONFIG REQUIRED)
imitate_add_test(baselines_nlopt_method_test SOURCES nlopt_method_test.cpp
  LIBS imitate::baselines imitate::experiments NLopt::nlopt Threads::Threads)
imitate_add_test(baselines_ipopt_method_test SOURCES ipopt_method_test.cpp
  LIBS imitate::baselines imitate::experiments Threads::Threads)
imitate_add_test(baselines_ghost_programme_test SOURCES ghost_programme_test.cpp
  LIBS imitate::baselines imitate::experiments)
imitate_add_test(baselines_ompl_method_test SOURCES ompl_method_test.cpp
  LIBS imitate::baselines imitate::experiments)
# ompl+nac lives in experiments/src/hybrid_methods.cpp; as long as imitate_experiments does not
# list it, the test compiles it itself.
imitate_add_test(baselines_ompl_hybrid_test SOURCES ompl_hybrid_test.cpp
  LIBS imitate::baselines imitate::experiments)
target_sources(baselines_ompl_hybrid_test PRIVATE
  "$<$<NOT:$<IN_LIST:src/hybrid_methods.cpp,$<TARGET_PROPERTY:imitate_experiments,SOURCES>>>:${PROJECT_SOURCE_DIR}/experiments/src/hybrid_methods.cpp>")
