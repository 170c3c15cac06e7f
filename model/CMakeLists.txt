# rdopt::model - modules, designs, chains, kinematics, URDF, MJCF and SRDF text. Eigen only.
configure_file(version.hpp.in ${PROJECT_BINARY_DIR}/generated/rdopt/model/version.hpp @ONLY)
add_library(rdopt_model
  module.cpp catalog.cpp design.cpp chain.cpp hash.cpp kinematics.cpp rotation.cpp robot_model.cpp statics.cpp urdf.cpp mjcf.cpp obstacle.cpp
  srdf.cpp)
add_library(rdopt::model ALIAS rdopt_model)
target_include_directories(rdopt_model PUBLIC
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(rdopt_model PUBLIC cxx_std_20)
target_link_libraries(rdopt_model PUBLIC Eigen3::Eigen)
set_target_properties(rdopt_model PROPERTIES EXPORT_NAME model)
rdopt_install_headers(model catalog.hpp chain.hpp design.hpp format.hpp hash.hpp kinematics.hpp load.hpp module.hpp obstacle.hpp
  robot_model.hpp rotation.hpp statics.hpp target.hpp urdf.hpp)
install(FILES ${PROJECT_BINARY_DIR}/generated/rdopt/model/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rdopt/model)
