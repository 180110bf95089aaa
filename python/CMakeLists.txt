# The Python module `imitate`: a pybind11 extension (imitate._imitate) over the C++ libraries,
# plus a small pure-Python layer (python/imitate/__init__.py). It is importable from the build
# tree (PYTHONPATH=<build>/python) and installed by `cmake --install` under
# IMITATE_PYTHON_INSTALL_DIR (relative to the prefix), with an RPATH back to the prefix's
# libraries.

# The interpreter: the one given (-DPython3_EXECUTABLE=...), else the first of `python3` on PATH
# and Debian's /usr/bin/python3 that can import numpy (a pyenv shim on PATH often cannot).
if(NOT Python3_EXECUTABLE)
  find_program(_imitate_path_python python3)
  foreach(candidate ${_imitate_path_python} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy"
        RESULT_VARIABLE _imitate_numpy_rc OUTPUT_QUIET ERROR_QUIET)
      if(_imitate_numpy_rc EQUAL 0)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "The Python the module is built for")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND OR NOT Python3_EXECUTABLE)
  message(FATAL_ERROR
    "IMITATE_BUILD_PYTHON is ON but pybind11 or a Python 3 with numpy and its headers was not "
    "found (Debian: pybind11-dev python3-dev python3-numpy; scripts/install-deps.sh installs "
    "them). Configure with -DIMITATE_BUILD_PYTHON=OFF to build without the Python module.")
endif()
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy"
  RESULT_VARIABLE _imitate_numpy_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT _imitate_numpy_rc EQUAL 0)
  message(FATAL_ERROR "${Python3_EXECUTABLE} cannot import numpy (Debian: python3-numpy)")
endif()
message(STATUS "imitate Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")

# lib/, not CMAKE_INSTALL_LIBDIR: with prefix /usr that is lib/x86_64-linux-gnu, which Debian's
# python3 does not search; /usr/lib/python3/dist-packages it does.
set(IMITATE_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
  "Where `cmake --install` puts the imitate package, relative to the prefix")

pybind11_add_module(imitate_python MODULE NO_EXTRAS
  src/module.cpp
  src/convert.cpp
  src/bind_core.cpp
  src/bind_scene.cpp
  src/bind_problem.cpp
  src/bind_experiments.cpp)
set_target_properties(imitate_python PROPERTIES
  OUTPUT_NAME _imitate
  LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/python/imitate")
target_link_libraries(imitate_python PRIVATE imitate::experiments Threads::Threads)
target_compile_definitions(imitate_python PRIVATE IMITATE_VERSION="${PROJECT_VERSION}")
imitate_warnings(imitate_python)
if(TARGET imitate_adapt_pagmo)  # the CMA-ES/xNES engine, opened at run time (adapt/CMakeLists.txt)
  add_dependencies(imitate_python imitate_adapt_pagmo)
endif()

# The pure-Python part sits beside the extension in the build tree.
set(_imitate_py_files __init__.py)
foreach(f ${_imitate_py_files})
  configure_file(imitate/${f} "${PROJECT_BINARY_DIR}/python/imitate/${f}" COPYONLY)
endforeach()

file(RELATIVE_PATH _imitate_py_to_lib "/prefix/${IMITATE_PYTHON_INSTALL_DIR}/imitate"
     "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(imitate_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_imitate_py_to_lib}")
install(TARGETS imitate_python LIBRARY DESTINATION "${IMITATE_PYTHON_INSTALL_DIR}/imitate")
install(FILES imitate/__init__.py DESTINATION "${IMITATE_PYTHON_INSTALL_DIR}/imitate")

set(IMITATE_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" PARENT_SCOPE)
