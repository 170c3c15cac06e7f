# rdopt::model - modules, designs, chains, kinematics, URDF text. Eigen only.
add_library(rdopt_model
  module.cpp design.cpp chain.cpp kinematics.cpp rotation.cpp urdf.cpp)
add_library(rdopt::model ALIAS rdopt_model)
target_include_directories(rdopt_model PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/rdopt> $<INSTALL_INTERFACE:include>)
target_link_libraries(rdopt_model PUBLIC Eigen3::Eigen)
set_target_properties(rdopt_model PROPERTIES EXPORT_NAME model)
