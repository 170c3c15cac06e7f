find_package(benchmark REQUIRED)

add_executable(ik_protocol ik_protocol.cpp)
target_link_libraries(ik_protocol PRIVATE rdopt::solver)

add_executable(kinematics_bench kinematics_bench.cpp)
target_link_libraries(kinematics_bench PRIVATE rdopt::solver benchmark::benchmark)
target_compile_definitions(kinematics_bench PRIVATE RDOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The Python module for the Optuna peer, built against Debian's Python
# (/usr/bin/python3 sees python3-optuna; the python3 first on PATH may not).
if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND)
  pybind11_add_module(rdopt_python MODULE python/rdopt_module.cpp)
  set_target_properties(rdopt_python PROPERTIES OUTPUT_NAME rdopt
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
  target_link_libraries(rdopt_python PRIVATE rdopt::solver)
else()
  message(STATUS "pybind11 not found: the Python module (Optuna peer) is not built")
endif()

add_executable(structure_front_bench structure_front_bench.cpp)
target_link_libraries(structure_front_bench PRIVATE rdopt::solver benchmark::benchmark)
target_compile_definitions(structure_front_bench PRIVATE RDOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
