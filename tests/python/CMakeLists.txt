# The Python module's pytest suite: one ctest test per test file, run against the build tree's
# package (PYTHONPATH), with the CLI, the sources and the shared data named in the environment.
file(GLOB _imitate_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${_imitate_py_tests})
  get_filename_component(stem ${test_file} NAME_WE)
  add_test(NAME python_${stem}
    COMMAND ${IMITATE_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${stem} PROPERTIES
    LABELS python
    TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;IMITATE_CLI=$<TARGET_FILE:imitate>;IMITATE_SHARED_DIR=${IMITATE_SHARED_DIR};IMITATE_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()
