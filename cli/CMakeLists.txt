# rdopt - the command line.
find_package(CLI11 REQUIRED)
add_library(rdopt_cli_lib STATIC common.cpp run_files.cpp run_inputs.cpp eval_command.cpp urdf_command.cpp solve_command.cpp verify_command.cpp design_command.cpp
  enumerate_command.cpp compact_command.cpp mpi.cpp run_store.cpp svg.cpp pictures.cpp report.cpp report_data.cpp show_command.cpp
  report/assets.cpp ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp)
# The commit --version names: rewritten by every build (only when it changes).
add_custom_target(rdopt_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp VERBATIM)
add_dependencies(rdopt_cli_lib rdopt_build_commit)
target_include_directories(rdopt_cli_lib PUBLIC ${PROJECT_SOURCE_DIR})  # "cli/..."
# report.html inlines three.js from Debian's libjs-three and the explorer's own
# script and style (cli/report/assets.cpp: .incbin, so a change rebuilds it).
find_file(RDOPT_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH REQUIRED)
find_file(RDOPT_ORBIT_CONTROLS_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls
          NO_DEFAULT_PATH REQUIRED)
set(report_assets ${RDOPT_THREE_JS} ${RDOPT_ORBIT_CONTROLS_JS} ${CMAKE_CURRENT_SOURCE_DIR}/report/app.js
    ${CMAKE_CURRENT_SOURCE_DIR}/report/app.css)
set_source_files_properties(report/assets.cpp PROPERTIES OBJECT_DEPENDS "${report_assets}"
  COMPILE_DEFINITIONS "RDOPT_THREE_JS=\"${RDOPT_THREE_JS}\";RDOPT_ORBIT_CONTROLS_JS=\"${RDOPT_ORBIT_CONTROLS_JS}\";RDOPT_APP_JS=\"${CMAKE_CURRENT_SOURCE_DIR}/report/app.js\";RDOPT_APP_CSS=\"${CMAKE_CURRENT_SOURCE_DIR}/report/app.css\"")
find_package(nlohmann_json 3 REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
find_package(ZLIB REQUIRED)
target_link_libraries(rdopt_cli_lib PUBLIC rdopt::solver rdopt_mpi CLI11::CLI11
                                    PRIVATE nlohmann_json::nlohmann_json PkgConfig::SQLITE3 ZLIB::ZLIB)
add_executable(rdopt main.cpp)
target_link_libraries(rdopt PRIVATE rdopt_cli_lib)
install(TARGETS rdopt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
