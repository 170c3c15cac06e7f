# libFuzzer targets (configure with the `fuzz` preset: clang, RDOPT_BUILD_FUZZERS).
# Each links only what it reads through, compiled with coverage and ASan:
#   fuzz_problem  problems::parse_problem
#   fuzz_mesh     problems::parse_mesh (STL and OBJ)
#   fuzz_result   run_result_from_json and verify (what verify, show, export read)
#   fuzz_store    the job and reply records of a run's store, and run.sqlite's meta
# tests/fuzz/run.sh runs each for a bounded time from its corpus in corpus/.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "RDOPT_BUILD_FUZZERS needs clang (cmake --preset fuzz)")
endif()
find_package(nlohmann_json 3 REQUIRED)
find_package(fcl 0.7 REQUIRED)  # recompute's clearances (solver/inner/clearances.cpp)
pkg_check_modules(FUZZ_SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
set(RDOPT_FUZZ_FLAGS -fsanitize=fuzzer)

add_executable(fuzz_problem problem_fuzz.cpp)
target_link_libraries(fuzz_problem PRIVATE rdopt::problems)

add_executable(fuzz_mesh mesh_fuzz.cpp)
target_link_libraries(fuzz_mesh PRIVATE rdopt::problems)

add_executable(fuzz_result result_fuzz.cpp ${PROJECT_SOURCE_DIR}/solver/front/front_file.cpp
               ${PROJECT_SOURCE_DIR}/solver/front/verify.cpp ${PROJECT_SOURCE_DIR}/solver/inner/evaluate.cpp
               ${PROJECT_SOURCE_DIR}/solver/inner/torque_limits.cpp ${PROJECT_SOURCE_DIR}/solver/pareto/pareto.cpp
               ${PROJECT_SOURCE_DIR}/solver/inner/clearances.cpp ${PROJECT_SOURCE_DIR}/solver/inner/solid_distances.cpp)
target_link_libraries(fuzz_result PRIVATE rdopt::problems nlohmann_json::nlohmann_json fcl)
target_compile_definitions(fuzz_result PRIVATE RDOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(fuzz_store store_fuzz.cpp ${PROJECT_SOURCE_DIR}/solver/parallel/byte_codec.cpp
               ${PROJECT_SOURCE_DIR}/cli/run_store.cpp ${PROJECT_SOURCE_DIR}/cli/common.cpp
               ${PROJECT_SOURCE_DIR}/solver/front/front_file.cpp ${PROJECT_SOURCE_DIR}/solver/inner/evaluate.cpp
               ${PROJECT_SOURCE_DIR}/solver/inner/torque_limits.cpp ${PROJECT_SOURCE_DIR}/solver/pareto/pareto.cpp
               ${PROJECT_SOURCE_DIR}/solver/inner/clearances.cpp ${PROJECT_SOURCE_DIR}/solver/inner/solid_distances.cpp)
find_package(ZLIB REQUIRED)
target_link_libraries(fuzz_store PRIVATE rdopt::problems nlohmann_json::nlohmann_json PkgConfig::FUZZ_SQLITE3 ZLIB::ZLIB
                                         fcl)
target_include_directories(fuzz_store PRIVATE ${PROJECT_SOURCE_DIR})  # "cli/..."

foreach(t fuzz_problem fuzz_mesh fuzz_result fuzz_store)
  target_link_options(${t} PRIVATE ${RDOPT_FUZZ_FLAGS})
endforeach()
