# rigidcal::kinematics: dVRK arm kinematics (modified DH, nominal parameters from facts.md) and its
# inverse by damped least squares. Eigen only; the simulator builds its MuJoCo model and its "true"
# perturbed arms from these.
rigidcal_library(kinematics
  SOURCES dvrk_kinematics.cc inverse_kinematics.cc
  PUBLIC_DEPENDS Eigen3::Eigen)

if(RIGIDCAL_BUILD_TESTS)
  foreach(name dvrk_kinematics inverse_kinematics)
    rigidcal_test(kinematics_${name}_test
      SOURCES test/${name}_test.cc
      DEPENDS rigidcal::kinematics rigidcal::calib_testing
      LABELS unit)
  endforeach()
endif()
