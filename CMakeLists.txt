cmake_minimum_required(VERSION 3.22)
project(rdopt VERSION 0.1.0 LANGUAGES CXX)

# rdopt: robot design optimisation with rotational and prismatic joint modules.
# Folders are targets, dependencies point one way:
#   model <- problems <- solver <- cli, python.
# `cmake --install` installs the libraries, their headers, the command line,
# the Python module and the package files for find_package(rdopt).

option(RDOPT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RDOPT_BUILD_BENCH "Build the benchmarks" ON)
option(RDOPT_BUILD_PYTHON "Build the Python module (needs pybind11)" ON)
option(RDOPT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (scripts/bootstrap.sh and CI)" OFF)
set(RDOPT_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined or thread (CMakePresets.json)")
option(RDOPT_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz/ (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)

# Warnings on for every target of this project (not for its consumers).
add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict positives inside std::string (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()
if(RDOPT_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()
if(RDOPT_BUILD_FUZZERS)
  # Coverage for libFuzzer in every library the fuzz targets read through.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RDOPT_SANITIZE)
  # Every finding stops the program (UBSan does not go on), with the frames to find it.
  add_compile_options(-fsanitize=${RDOPT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${RDOPT_SANITIZE})
endif()

# The include root of the build is the installed one: include/rdopt/<folder>
# links to each library folder, so sources, tests and consumers alike write
# #include "rdopt/model/kinematics.hpp" (generated headers: generated/rdopt/).
foreach(dir model problems solver)
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/include/rdopt)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${PROJECT_BINARY_DIR}/include/rdopt/${dir} SYMBOLIC)
endforeach()

# Installs a library folder's public headers (an explicit list: the headers
# marked "Internal to" stay out) under include/rdopt/<folder>/, subfolders kept.
function(rdopt_install_headers folder)
  foreach(header ${ARGN})
    get_filename_component(sub ${header} DIRECTORY)
    install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rdopt/${folder}/${sub})
  endforeach()
endfunction()

add_subdirectory(model)
add_subdirectory(problems)
add_subdirectory(solver)
add_subdirectory(cli)
if(RDOPT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(RDOPT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(RDOPT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RDOPT_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# The package: libraries, public headers (include/rdopt/{model,problems,solver}/,
# listed in each folder's CMakeLists.txt), rdoptConfig.cmake and its version file.
include(CMakePackageConfigHelpers)
install(TARGETS rdopt_model rdopt_problems rdopt_solver EXPORT rdoptTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
set(RDOPT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rdopt)
install(EXPORT rdoptTargets NAMESPACE rdopt:: DESTINATION ${RDOPT_CMAKE_DIR})
configure_package_config_file(cmake/rdoptConfig.cmake.in ${PROJECT_BINARY_DIR}/rdoptConfig.cmake
                              INSTALL_DESTINATION ${RDOPT_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rdoptConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rdoptConfig.cmake ${PROJECT_BINARY_DIR}/rdoptConfigVersion.cmake
        DESTINATION ${RDOPT_CMAKE_DIR})
