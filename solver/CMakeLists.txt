# rdopt::solver - the pipeline from one structure to a whole front, one
# folder per stage, each using only the stages listed before it:
#   support/    a clock, seeded random numbers, a thread pool
#   pareto/     dominance, hypervolume, the Pareto archive
#   types/      the vocabulary: a design's result, a front, a search's records
#   structure/  the structure space of a catalog and its canonical forms
#   inner/      the solve of one structure: per-pose IK, the joint NLP, its front; the FK evaluation
#   parallel/   thread, process and MPI pools, the jobs workers run, the store interface
#   search/     the searches over structures: hybrid, black box, enumeration
#   front/      what a search hands over: front files, their verification, representatives
#   run/        a run folder: its files, its problem's copy, its report with plots and pictures
# Ceres, Ipopt and FCL stay inside the .cpp files.
find_package(Ceres REQUIRED)
find_package(Threads REQUIRED)
# FCL's CMake target (its fcl.pc carries -std=c++11).
find_package(fcl 0.7 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Ipopt's flags from pkg-config (ipopt.pc carries -DHAVE_CSTDDEF).
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(rdopt_solver
  support/thread_pool.cpp
  pareto/pareto.cpp
  types/search_result.cpp
  structure/structure_space.cpp
  inner/evaluate.cpp inner/ik.cpp inner/ik_ceres.cpp inner/joint_nlp.cpp inner/joint_sparse.cpp inner/joint_tnlp.cpp
  inner/projected_lm.cpp inner/sparse_variables.cpp inner/structure_steps.cpp inner/structure_sweeps.cpp
  inner/clearances.cpp inner/solid_distances.cpp inner/joint_constraints.cpp inner/pose_constraints.cpp inner/torque_limits.cpp inner/warm_start.cpp
  parallel/byte_codec.cpp parallel/job_runner.cpp parallel/jobs.cpp parallel/process_pool.cpp parallel/worker_slots.cpp
  search/blackbox.cpp search/enumerate.cpp search/hybrid.cpp search/nsga2.cpp search/planning.cpp
  search/breeding.cpp search/budget.cpp search/known_structures.cpp search/prescreen.cpp search/run_context.cpp search/screening.cpp
  search/search.cpp
  front/front_file.cpp front/representatives.cpp front/twin_front.cpp front/verify.cpp
  run/pictures.cpp run/robot_picture.cpp run/report.cpp run/report_data.cpp run/run_folder.cpp run/run_inputs.cpp run/svg.cpp
  run/report/assets.cpp)
add_library(rdopt::solver ALIAS rdopt_solver)
# report.html inlines three.js from Debian's libjs-three and the explorer's own
# script and style (run/report/assets.cpp: .incbin, so a change rebuilds it).
find_file(RDOPT_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH REQUIRED)
find_file(RDOPT_ORBIT_CONTROLS_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls
          NO_DEFAULT_PATH REQUIRED)
set(report_assets ${RDOPT_THREE_JS} ${RDOPT_ORBIT_CONTROLS_JS} ${CMAKE_CURRENT_SOURCE_DIR}/run/report/app.js
    ${CMAKE_CURRENT_SOURCE_DIR}/run/report/app.css)
set_source_files_properties(run/report/assets.cpp PROPERTIES OBJECT_DEPENDS "${report_assets}"
  COMPILE_DEFINITIONS "RDOPT_THREE_JS=\"${RDOPT_THREE_JS}\";RDOPT_ORBIT_CONTROLS_JS=\"${RDOPT_ORBIT_CONTROLS_JS}\";RDOPT_APP_JS=\"${CMAKE_CURRENT_SOURCE_DIR}/run/report/app.js\";RDOPT_APP_CSS=\"${CMAKE_CURRENT_SOURCE_DIR}/run/report/app.css\"")
target_link_libraries(rdopt_solver PUBLIC rdopt::problems Threads::Threads PRIVATE Ceres::ceres fcl nlohmann_json::nlohmann_json PkgConfig::IPOPT)
set_target_properties(rdopt_solver PROPERTIES EXPORT_NAME solver)
rdopt_install_headers(solver
  support/clock.hpp support/random.hpp support/require.hpp support/thread_pool.hpp
  pareto/pareto.hpp
  types/result.hpp types/search_result.hpp
  structure/structure_space.hpp
  inner/evaluate.hpp inner/ik.hpp inner/joint_nlp.hpp inner/joint_sparse.hpp inner/structure_front.hpp
  inner/clearances.hpp inner/pose_constraints.hpp inner/torque_limits.hpp inner/warm_start.hpp
  parallel/byte_codec.hpp parallel/evaluation_store.hpp parallel/job_runner.hpp parallel/jobs.hpp
  parallel/process_pool.hpp parallel/worker_pool.hpp parallel/worker_slots.hpp
  search/blackbox.hpp search/breeding.hpp search/budget.hpp search/enumerate.hpp search/hybrid.hpp
  search/known_structures.hpp search/nsga2.hpp search/planning.hpp search/prescreen.hpp search/progress.hpp search/run_context.hpp
  search/screening.hpp
  search/search.hpp
  front/front_file.hpp front/representatives.hpp front/twin_front.hpp front/verify.hpp
  run/pictures.hpp run/report.hpp run/run_folder.hpp run/run_inputs.hpp)

# The MPI worker pool, apart: only the command line links MPI (the C API,
# found through CMake's CXX component), so the library and Python do not; it
# is not installed.
find_package(MPI REQUIRED COMPONENTS CXX)
add_library(rdopt_mpi STATIC parallel/mpi_pool.cpp)
target_link_libraries(rdopt_mpi PUBLIC rdopt_solver PRIVATE MPI::MPI_CXX)
