# tests for imitate::adapt (one file per unit); scene problems come from imitate_test_support
imitate_add_test(adapt_enac_critic_test SOURCES enac_critic_test.cpp LIBS imitate::adapt)
imitate_add_test(adapt_stepwise_policy_test SOURCES stepwise_policy_test.cpp LIBS imitate::adapt)
imitate_add_test(adapt_nac_test SOURCES nac_test.cpp LIBS imitate::adapt imitate_test_support)
imitate_add_test(adapt_parameter_exploration_test SOURCES parameter_exploration_test.cpp
  LIBS imitate::adapt imitate_test_support)
imitate_add_test(adapt_pibb_test SOURCES pibb_test.cpp LIBS imitate::adapt imitate_test_support)
imitate_add_test(adapt_power_test SOURCES power_test.cpp LIBS imitate::adapt imitate_test_support)
imitate_add_test(adapt_pagmo_methods_test SOURCES pagmo_methods_test.cpp
  LIBS imitate::adapt imitate_test_support Threads::Threads)
imitate_add_test(adapt_method_allocation_test SOURCES method_allocation_test.cpp
  LIBS imitate::adapt imitate_test_support)
target_link_libraries(adapt_method_allocation_test PRIVATE imitate_alloc_counter)
