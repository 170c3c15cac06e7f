find_package(GTest REQUIRED)
include(GoogleTest)
# Test fixtures: #include "fixtures/..." from every test.
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

# Discovers an executable's tests, labelling the ones that gtest filters
# match: rdopt_discover_tests(TARGET [LABEL FILTER]...); the rest carry no
# label. scripts/check.sh runs the sanitized suite by label (ctest -LE).
function(rdopt_discover_tests target)
  set(args ${ARGN})
  set(labelled "")
  while(args)
    list(POP_FRONT args label filter)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "${filter}" PROPERTIES LABELS ${label})
    list(APPEND labelled "${filter}")
  endwhile()
  list(JOIN labelled ":" excluded)
  if(excluded)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${excluded}")
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# Labels. `slow`: the tests that run whole searches again and again to
# compare fronts - determinism across workers and the clock, resumes against
# uninterrupted runs, 16 resumes of a damaged store per method, the catalog
# task end to end (~280 s sanitized), every representative of the paper's
# fronts through mujoco-compile (~150 s sanitized), the black box's, the
# enumeration's and the killed rank's MPI front comparisons. Each takes over a
# minute sanitized (3-9 min for some): scripts/check.sh leaves them out there,
# while their code runs sanitized in the tests kept. `timing`: the two that
# assert a release build's wall time (a stopped worker does not hold a 5-s run
# past 9 s; a 1,200-target black box ends near its 3 s), which one sanitized
# evaluation can exceed.
set(RDOPT_SLOW_SOLVER_TESTS "Hybrid.SameSeed*:Hybrid.TheFrontDoesNot*:Hybrid.TheSameBatch*:Hybrid.AHungWorker*:Hybrid.AStructureBudgets*:Enumerate.AResumed*:Enumerate.TheFirstFill*:Enumerate.TheRelax*:Enumerate.ABound*")
set(RDOPT_SLOW_CLI_TESTS "Cli.AnInfiniteTime*:Cli.AKilled*:Cli.AComplete*:Store.ADamaged*:Cli.ACatalogsTask*:CliExport.MujocoLoads*:Mpi.TheBlackBox*:Mpi.TheEnumeration*:Mpi.AKilled*")
set(RDOPT_TIMING_CLI_TESTS "Cli.AStoppedWorker*:Cli.ATimedBlackbox*")

pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)

add_executable(model_tests
  model/design_test.cpp model/catalog_test.cpp model/hash_test.cpp model/kinematics_test.cpp model/jacobian_test.cpp
  model/target_test.cpp model/obstacle_test.cpp
  model/robot_model_test.cpp model/statics_test.cpp model/urdf_test.cpp)
target_link_libraries(model_tests PRIVATE rdopt::model rdopt::problems PkgConfig::URDFDOM GTest::gtest_main)
gtest_discover_tests(model_tests DISCOVERY_TIMEOUT 60)

# The exports read by parsers unrelated to rdopt: MuJoCo (MJCF and URDF), TinyXML and urdfdom (SRDF).
# (Not find_package(mujoco): Debian 12's config names a missing qhull include folder.)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
add_executable(export_tests model/mjcf_test.cpp model/srdf_test.cpp solver/inner/torque_hold_test.cpp
  solver/inner/clearance_contacts_test.cpp)
target_include_directories(export_tests PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(export_tests PRIVATE rdopt::model rdopt::problems rdopt::solver ${MUJOCO_LIBRARY} PkgConfig::URDFDOM
                                           PkgConfig::TINYXML GTest::gtest_main)
target_compile_definitions(export_tests PRIVATE RDOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(export_tests DISCOVERY_TIMEOUT 60)

add_executable(problems_tests problems/problem_test.cpp problems/catalog_file_test.cpp problems/targets_test.cpp
  problems/workcell_test.cpp
  problems/text_file_test.cpp)
find_package(ZLIB REQUIRED)
target_link_libraries(problems_tests PRIVATE rdopt::problems ZLIB::ZLIB GTest::gtest_main)
target_compile_definitions(problems_tests PRIVATE RDOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(problems_tests DISCOVERY_TIMEOUT 60)

# tests/solver/ mirrors solver/: one folder per stage.
add_executable(solver_tests
  solver/support/clock_test.cpp solver/support/random_test.cpp solver/support/thread_pool_test.cpp
  solver/pareto/pareto_test.cpp
  solver/structure/structure_space_test.cpp
  solver/front/front_file_test.cpp solver/front/twin_front_test.cpp solver/front/verify_test.cpp
  solver/inner/evaluate_test.cpp solver/inner/ik_test.cpp solver/inner/joint_nlp_test.cpp solver/inner/joint_sparse_test.cpp solver/inner/ceres_sparse_reference.cpp
  solver/inner/structure_front_test.cpp solver/inner/clearances_test.cpp solver/inner/torque_limits_test.cpp solver/inner/joint_constraints_test.cpp
  solver/inner/warm_start_test.cpp solver/inner/solid_distances_test.cpp
  solver/parallel/byte_codec_test.cpp solver/parallel/jobs_test.cpp solver/parallel/job_runner_test.cpp
  solver/parallel/process_pool_test.cpp
  solver/search/blackbox_test.cpp solver/search/breeding_test.cpp solver/search/enumerate_test.cpp
  solver/search/hybrid_test.cpp
  solver/search/known_structures_test.cpp solver/search/nsga2_test.cpp solver/search/planning_test.cpp
  solver/search/prescreen_test.cpp
  solver/search/screening_test.cpp
  solver/search/search_test.cpp
  solver/run/report_test.cpp)
# Ceres for the sparse joint least squares' reference (solver/inner/ceres_sparse_reference.hpp).
find_package(Ceres REQUIRED)
# FCL: the oracle of the exact distances (solver/inner/solid_distances_test.cpp).
find_package(fcl 0.7 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(solver_tests PRIVATE rdopt::solver Ceres::ceres fcl nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(solver_tests PRIVATE RDOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rdopt_discover_tests(solver_tests slow "${RDOPT_SLOW_SOLVER_TESTS}")

find_package(nlohmann_json 3 REQUIRED)
add_executable(cli_tests cli/commands_test.cpp cli/common_test.cpp cli/enumerate_test.cpp cli/loads_test.cpp cli/workcell_test.cpp cli/export_test.cpp cli/mpi_test.cpp cli/pictures_test.cpp cli/runs_test.cpp
  cli/hostile_names_test.cpp cli/run_folder_test.cpp cli/store_test.cpp)
target_include_directories(cli_tests PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(cli_tests PRIVATE rdopt_cli_lib rdopt::solver nlohmann_json::nlohmann_json ${MUJOCO_LIBRARY} PkgConfig::TINYXML
                                        GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE RDOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             RDOPT_BINARY="$<TARGET_FILE:rdopt>")
add_dependencies(cli_tests rdopt)
if(RDOPT_SANITIZE)
  target_compile_definitions(cli_tests PRIVATE RDOPT_SANITIZED=1)
endif()
rdopt_discover_tests(cli_tests slow "${RDOPT_SLOW_CLI_TESTS}" timing "${RDOPT_TIMING_CLI_TESTS}")

# report.html in headless Chromium with real clicks (puppeteer-core from npm,
# installed by scripts/bootstrap.sh into build/npm).
find_program(NODE_EXECUTABLE node)
set(RDOPT_NODE_MODULES ${PROJECT_SOURCE_DIR}/build/npm/node_modules CACHE PATH "Where bootstrap.sh put puppeteer-core")
if(NODE_EXECUTABLE AND EXISTS /usr/bin/chromium)
  add_test(NAME Report.AClickOnAFrontPointShowsThatDesign
           COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_test.js $<TARGET_FILE:rdopt> ${PROJECT_SOURCE_DIR})
  set_tests_properties(Report.AClickOnAFrontPointShowsThatDesign PROPERTIES
                       ENVIRONMENT "NODE_PATH=${RDOPT_NODE_MODULES}" TIMEOUT 300)
endif()

# The benchmark harness (bench/harness/): which run serves which budget, the
# verdicts, the report; its hypervolumes are the module's.
if(TARGET rdopt_python AND EXISTS /usr/bin/python3)
  add_test(NAME Python.BenchmarkHarness
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/compare_test.py ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:rdopt>)
  set_tests_properties(Python.BenchmarkHarness PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()

# The Python module and the Optuna peer (bench/), with Debian's Python.
if(TARGET rdopt_python AND EXISTS /usr/bin/python3)
  add_test(NAME Python.ModuleMatchesTheCliAndThePeerFrontVerifies
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/peer_test.py ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:rdopt>)
  set_tests_properties(Python.ModuleMatchesTheCliAndThePeerFrontVerifies PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python" SKIP_REGULAR_EXPRESSION "SKIP:")
  # numpy results, docstrings, the progress callback, Ctrl-C's front.
  add_test(NAME Python.ApiIsNumpyDocumentedAndCtrlCKeepsTheFront
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/api_test.py ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:rdopt>)
  set_tests_properties(Python.ApiIsNumpyDocumentedAndCtrlCKeepsTheFront PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  # The benchmark suite's tasks: their seeded generator's output, loadable, reachable.
  add_test(NAME Python.SuiteTasksAreTheGeneratorsAndReachable
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/suite_test.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(Python.SuiteTasksAreTheGeneratorsAndReachable PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  # The black box's NSGA-II survival against Optuna 3.1's own _select_elite_population.
  add_test(NAME Python.Nsga2SurvivalMatchesOptuna
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/nsga2_optuna_test.py)
  set_tests_properties(Python.Nsga2SurvivalMatchesOptuna PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python" SKIP_REGULAR_EXPRESSION "SKIP:")
endif()

# The installed package: cmake --install into a temporary prefix and a
# consumer built against it with find_package(rdopt).
# (Not in a sanitizer build: its libraries need the sanitizers' runtime.)
if(NOT RDOPT_SANITIZE)
  add_test(NAME Install.AConsumerBuildsAgainstTheInstalledPackage
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(Install.AConsumerBuildsAgainstTheInstalledPackage PROPERTIES TIMEOUT 300)
endif()

# House rules: dependency direction, function and file sizes, no environment
# reads or std::hash seeds in the library.
find_program(RDOPT_PYTHON3 NAMES python3 REQUIRED)
add_test(NAME House.Rules COMMAND ${RDOPT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/house/house_test.py ${PROJECT_SOURCE_DIR})
# The format: every C++ source as clang-format writes it (.clang-format).
find_program(RDOPT_CLANG_FORMAT clang-format)
if(RDOPT_CLANG_FORMAT)
  add_test(NAME House.Format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/house/format_check.sh ${PROJECT_SOURCE_DIR})
else()
  message(STATUS "clang-format not found (scripts/bootstrap.sh installs it): no House.Format test")
endif()
