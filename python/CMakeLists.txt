# rdopt's Python module (pybind11), built against Debian's Python
# (/usr/bin/python3 sees python3-optuna; the python3 first on PATH may not)
# and installed into that interpreter's packages below the install prefix.
if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: the Python module is not built")
  return()
endif()
# NO_EXTRAS: no link-time optimisation (its serial-LTRANS note is a warning)
# and no stripping.
pybind11_add_module(rdopt_python MODULE NO_EXTRAS rdopt_module.cpp results.cpp functions.cpp solve.cpp)
set_target_properties(rdopt_python PROPERTIES OUTPUT_NAME rdopt LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(rdopt_python PRIVATE rdopt::solver)
target_include_directories(rdopt_python PRIVATE ${PROJECT_SOURCE_DIR})  # "python/..."

# lib/python3.X/dist-packages on Debian (where its python3 looks below
# /usr/local), lib/python3.X/site-packages elsewhere.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
          "import sysconfig; v = sysconfig.get_config_var('py_version_short'); print(f'lib/python{v}/' + ('dist-packages' if 'deb_system' in sysconfig.get_scheme_names() else 'site-packages'))"
  OUTPUT_VARIABLE RDOPT_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(RDOPT_PYTHON_INSTALL_DIR ${RDOPT_PYTHON_SITE} CACHE STRING "Where cmake --install puts the Python module (relative: below the prefix)")
install(TARGETS rdopt_python LIBRARY DESTINATION ${RDOPT_PYTHON_INSTALL_DIR})
