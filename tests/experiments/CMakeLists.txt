# tests for imitate::experiments and the imitate CLI (one file per unit)
imitate_add_test(experiments_cli_test SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(experiments_cli_test imitate)
imitate_add_test(experiments_problem_io_test SOURCES problem_io_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(experiments_problem_io_test imitate)
imitate_add_test(experiments_report_test SOURCES report_test.cpp LIBS imitate::experiments)
imitate_add_test(experiments_experiment_spec_test SOURCES experiment_spec_test.cpp LIBS imitate::experiments)
imitate_add_test(experiments_runner_test SOURCES runner_test.cpp LIBS imitate::experiments nlohmann_json::nlohmann_json)
add_dependencies(experiments_runner_test imitate)
imitate_add_test(experiments_problem_setup_test SOURCES problem_setup_test.cpp LIBS imitate::experiments)
imitate_add_test(experiments_protocol_records_test SOURCES protocol_records_test.cpp
  LIBS imitate::experiments nlohmann_json::nlohmann_json)
imitate_add_test(experiments_results_reader_test SOURCES results_reader_test.cpp LIBS imitate::experiments)
imitate_add_test(experiments_plot_style_test SOURCES plot_style_test.cpp LIBS imitate::experiments)
imitate_add_test(experiments_paper_reference_test SOURCES paper_reference_test.cpp LIBS imitate::experiments)
imitate_add_test(experiments_problem_options_test SOURCES problem_options_test.cpp
  LIBS imitate::experiments nlohmann_json::nlohmann_json)
add_dependencies(experiments_problem_options_test imitate)
imitate_add_test(experiments_method_options_test SOURCES method_options_test.cpp LIBS imitate::experiments)
imitate_add_test(experiments_hybrid_methods_test SOURCES hybrid_methods_test.cpp LIBS imitate::experiments)
imitate_add_test(experiments_panda_protocol_test SOURCES panda_protocol_test.cpp
  LIBS imitate::experiments nlohmann_json::nlohmann_json)
imitate_add_test(experiments_modulation_methods_test SOURCES modulation_methods_test.cpp
  LIBS imitate::experiments)
imitate_add_test(experiments_suite_test SOURCES suite_test.cpp LIBS imitate::experiments yaml-cpp)
imitate_add_test(experiments_suite_protocol_test SOURCES suite_protocol_test.cpp
  LIBS imitate::experiments nlohmann_json::nlohmann_json)
add_dependencies(experiments_suite_protocol_test imitate)
imitate_add_test(experiments_suite_report_test SOURCES suite_report_test.cpp
  LIBS imitate::experiments nlohmann_json::nlohmann_json)
imitate_add_test(experiments_solution_library_test SOURCES solution_library_test.cpp
  LIBS imitate::experiments)
imitate_add_test(experiments_warm_start_test SOURCES warm_start_test.cpp
  LIBS imitate::experiments imitate_test_support)
imitate_add_test(experiments_transfer_test SOURCES transfer_test.cpp
  LIBS imitate::experiments nlohmann_json::nlohmann_json)
