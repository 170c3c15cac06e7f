# rdopt - the command line.
find_package(CLI11 REQUIRED)
add_library(rdopt_cli_lib STATIC common.cpp load_front.cpp eval_command.cpp urdf_command.cpp solve_command.cpp
  verify_command.cpp design_command.cpp enumerate_command.cpp compact_command.cpp mpi.cpp run_store.cpp
  show_command.cpp ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp)
# The commit --version names: rewritten by every build (only when it changes).
add_custom_target(rdopt_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp VERBATIM)
add_dependencies(rdopt_cli_lib rdopt_build_commit)
target_include_directories(rdopt_cli_lib PUBLIC ${PROJECT_SOURCE_DIR})  # "cli/..."
find_package(nlohmann_json 3 REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
find_package(ZLIB REQUIRED)
target_link_libraries(rdopt_cli_lib PUBLIC rdopt::solver rdopt_mpi CLI11::CLI11
                                    PRIVATE nlohmann_json::nlohmann_json PkgConfig::SQLITE3 ZLIB::ZLIB)
add_executable(rdopt main.cpp)
target_link_libraries(rdopt PRIVATE rdopt_cli_lib)
install(TARGETS rdopt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
