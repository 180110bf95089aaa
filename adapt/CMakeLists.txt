# imitate::adapt: the stochastic policy and the policy-improvement methods (eNAC first).
imitate_add_library(adapt
  SOURCES
    src/stepwise_policy.cpp
    src/enac_critic.cpp
    src/nac.cpp
  PUBLIC_DEPS imitate::core)
