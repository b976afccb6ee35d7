# rigidcal::rig, the backend boundary: the rig's arms and camera behind one CRTK-named interface, and
# the touching procedure that runs on any backend. Eigen only (and calib's camera model), so that a
# ROS backend can implement it without pulling in the simulator.
rigidcal_library(rig
  SOURCES rig.cc touching.cc charuco_poses.cc
  PUBLIC_DEPENDS rigidcal::calib rigidcal::kinematics Eigen3::Eigen)

if(RIGIDCAL_BUILD_TESTS)
  foreach(name rig touching charuco_poses)
    rigidcal_test(rig_${name}_test
      SOURCES test/${name}_test.cc
      DEPENDS rigidcal::rig rigidcal::calib_testing
      LABELS unit)
  endforeach()
endif()

add_subdirectory(replay)
add_subdirectory(ros)
