imitate_add_library(core
  SOURCES
    src/error.cpp
    src/option_schema.cpp
    src/stable_hash.cpp
    src/random.cpp
    src/arm_model.cpp
    src/hoap3.cpp
    src/reaching_task.cpp
    src/demonstrations.cpp
    src/synthetic_demonstrator.cpp
    src/gmm.cpp
    src/gmr.cpp
    src/velocity_model.cpp
    src/contact_model.cpp
    src/modulated_ds.cpp
    src/trajectory_io.cpp
    src/default_model.cpp
    src/reward.cpp
    src/problem.cpp
    src/problem_option_table.cpp
    src/method.cpp
  FUZZ_SOURCES
    src/demonstrations.cpp
    src/velocity_model.cpp
    src/option_schema.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
