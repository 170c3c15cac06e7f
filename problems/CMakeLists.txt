# rdopt::problems - target sets, module catalogs and their loaders.
# The default catalog is data: problems/modules/paper.yaml, embedded as a string.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/modules/paper.yaml RDOPT_PAPER_CATALOG_YAML)
configure_file(paper_catalog.cpp.in ${PROJECT_BINARY_DIR}/generated/problems/paper_catalog.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/modules/paper.yaml)
add_library(rdopt_problems problem.cpp catalog_file.cpp mesh_file.cpp targets_csv.cpp workcell_file.cpp yaml_reader.cpp
  text_file.cpp
  ${PROJECT_BINARY_DIR}/generated/problems/paper_catalog.cpp)
add_library(rdopt::problems ALIAS rdopt_problems)
find_package(ZLIB REQUIRED)  # gzipped result files (read_result_file)
target_link_libraries(rdopt_problems PUBLIC rdopt::model PRIVATE yaml-cpp ZLIB::ZLIB)
set_target_properties(rdopt_problems PROPERTIES EXPORT_NAME problems)
rdopt_install_headers(problems catalog_file.hpp mesh_file.hpp problem.hpp problem_error.hpp targets_csv.hpp text_file.hpp)
