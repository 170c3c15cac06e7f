# rdopt - the command line.
find_package(CLI11 REQUIRED)
add_library(rdopt_cli_lib STATIC common.cpp run_files.cpp eval_command.cpp urdf_command.cpp solve_command.cpp verify_command.cpp design_command.cpp)
target_link_libraries(rdopt_cli_lib PUBLIC rdopt::solver CLI11::CLI11)
add_executable(rdopt main.cpp)
target_link_libraries(rdopt PRIVATE rdopt_cli_lib)
