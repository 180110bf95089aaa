# tests for imitate::core (one file per unit)
set_property(DIRECTORY PROPERTY LABELS core)  # ctest -L core runs this suite
imitate_add_test(core_random_test SOURCES random_test.cpp LIBS imitate::core)
imitate_add_test(core_arm_model_test SOURCES arm_model_test.cpp LIBS imitate::core)
imitate_add_test(core_demonstrations_test SOURCES demonstrations_test.cpp LIBS imitate::core)
imitate_add_test(core_synthetic_demonstrator_test SOURCES synthetic_demonstrator_test.cpp
  LIBS imitate::core)
imitate_add_test(core_gmm_test SOURCES gmm_test.cpp LIBS imitate::core)
imitate_add_test(core_gmr_test SOURCES gmr_test.cpp LIBS imitate::core)
imitate_add_test(core_velocity_model_test SOURCES velocity_model_test.cpp
  LIBS imitate::core nlohmann_json::nlohmann_json)
imitate_add_test(core_modulated_ds_test SOURCES modulated_ds_test.cpp LIBS imitate::core)
imitate_add_test(core_velocity_filter_test SOURCES velocity_filter_test.cpp LIBS imitate::core)
imitate_add_test(core_sshape_real_data_test SOURCES sshape_real_data_test.cpp LIBS imitate::core)
imitate_add_test(core_problem_test SOURCES problem_test.cpp LIBS imitate::core)
imitate_add_test(core_option_schema_test SOURCES option_schema_test.cpp LIBS imitate::core)
imitate_add_test(core_stable_hash_test SOURCES stable_hash_test.cpp LIBS imitate::core)
