# The `rigidcal` program: argument parsing and what to print; the work is in scenarios/.
add_executable(rigidcal main.cc outputs.cc calibrate_command.cc evaluate_command.cc export_command.cc simulate_command.cc synthesize_command.cc bench_command.cc
  sweep_command.cc budget_command.cc record_command.cc sim_node_command.cc import_command.cc
  guide_command.cc)
target_link_libraries(rigidcal PRIVATE rigidcal::scenarios rigidcal::rig_ros_common rigidcal::sim rigidcal::bench rigidcal::sweep rigidcal::budget rigidcal::dataset rigidcal::vision CLI11::CLI11 rigidcal_warnings)
if(RIGIDCAL_ROS_ENABLED)
  # `record` and `sim-node` (the ROS 1 backend); without it they say the build lacks it.
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
  target_compile_definitions(rigidcal PRIVATE RIGIDCAL_WITH_ROS=1)
  target_link_libraries(rigidcal PRIVATE rigidcal::rig_ros rigidcal::scenarios_ros_sim_node opencv_imgcodecs
                        opencv_imgproc)
endif()
