cmake_minimum_required(VERSION 3.22)
project(rdopt VERSION 0.1.0 LANGUAGES CXX)

# rdopt: robot design optimisation with rotational and prismatic joint modules.
# Folders are targets, dependencies point one way: model <- problems <- solver <- cli.

option(RDOPT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RDOPT_BUILD_BENCH "Build the benchmarks" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict positives inside std::string (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()

add_subdirectory(model)
add_subdirectory(problems)
add_subdirectory(solver)
add_subdirectory(cli)

if(RDOPT_BUILD_BENCH)
  add_subdirectory(bench)  # before tests: they use its Python module
endif()
if(RDOPT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
