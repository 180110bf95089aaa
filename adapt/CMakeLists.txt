# imitate::adapt: the stochastic policy and the policy-improvement methods (eNAC first; PI^BB,
# PoWER and pagmo2's CMA-ES / xNES in parameter space).
find_package(Pagmo CONFIG REQUIRED)
imitate_add_library(adapt
  SOURCES
    src/stepwise_policy.cpp
    src/enac_critic.cpp
    src/nac.cpp
    src/parameter_exploration.cpp
    src/pibb.cpp
    src/power.cpp
    src/pagmo_methods.cpp
    src/adapt_registry.cpp
  PUBLIC_DEPS imitate::core
  PRIVATE_DEPS Pagmo::pagmo)
