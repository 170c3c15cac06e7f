find_package(benchmark REQUIRED)

add_executable(ik_protocol ik_protocol.cpp)
target_link_libraries(ik_protocol PRIVATE rdopt::solver)

add_executable(kinematics_bench kinematics_bench.cpp)
target_link_libraries(kinematics_bench PRIVATE rdopt::solver benchmark::benchmark)
target_compile_definitions(kinematics_bench PRIVATE RDOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(structure_solve_bench structure_solve_bench.cpp)
target_link_libraries(structure_solve_bench PRIVATE rdopt::solver benchmark::benchmark)
target_compile_definitions(structure_solve_bench PRIVATE RDOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(mpi_pool_bench mpi_pool_bench.cpp)
target_link_libraries(mpi_pool_bench PRIVATE rdopt_mpi)

add_executable(screen_probe screen_probe.cpp)
target_link_libraries(screen_probe PRIVATE rdopt::solver)
