# rdopt::problems - target sets and their loader.
add_library(rdopt_problems problem.cpp text_file.cpp)
add_library(rdopt::problems ALIAS rdopt_problems)
target_link_libraries(rdopt_problems PUBLIC rdopt::model PRIVATE yaml-cpp)
set_target_properties(rdopt_problems PROPERTIES EXPORT_NAME problems)
