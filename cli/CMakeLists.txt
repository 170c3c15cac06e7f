# rdopt - the command line.
find_package(CLI11 REQUIRED)
add_library(rdopt_cli_lib STATIC common.cpp run_files.cpp eval_command.cpp urdf_command.cpp solve_command.cpp verify_command.cpp design_command.cpp
  enumerate_command.cpp mpi.cpp run_store.cpp svg.cpp pictures.cpp report.cpp show_command.cpp)
find_package(nlohmann_json 3 REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
target_link_libraries(rdopt_cli_lib PUBLIC rdopt::solver rdopt_mpi CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json PkgConfig::SQLITE3)
add_executable(rdopt main.cpp)
target_link_libraries(rdopt PRIVATE rdopt_cli_lib)
install(TARGETS rdopt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
