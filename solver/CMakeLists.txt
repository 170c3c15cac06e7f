# rdopt::solver - IK, the joint NLP, the genetic search, the black-box baseline,
# Pareto archive and hypervolume. Ceres and Ipopt stay inside the .cpp files.
find_package(Ceres REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Ipopt's flags from pkg-config (ipopt.pc carries -DHAVE_CSTDDEF).
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(rdopt_solver
  ik.cpp ik_ceres.cpp pareto.cpp result.cpp nsga2.cpp parallel.cpp search.cpp blackbox.cpp verify.cpp
  structure.cpp joint_nlp.cpp structure_front.cpp process_pool.cpp hybrid.cpp
  structure_job.cpp enumerate.cpp)
add_library(rdopt::solver ALIAS rdopt_solver)
target_link_libraries(rdopt_solver PUBLIC rdopt::problems Threads::Threads PRIVATE Ceres::ceres nlohmann_json::nlohmann_json PkgConfig::IPOPT)
set_target_properties(rdopt_solver PROPERTIES EXPORT_NAME solver)
