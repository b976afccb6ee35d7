# rigidcal::kinematics: dVRK arm kinematics (modified DH, nominal parameters from facts.md). Eigen
# only; the simulator builds its MuJoCo model and its "true" perturbed arms from these.
rigidcal_library(kinematics
  SOURCES dvrk_kinematics.cc
  PUBLIC_DEPENDS Eigen3::Eigen)

if(RIGIDCAL_BUILD_TESTS)
  rigidcal_test(kinematics_dvrk_kinematics_test
    SOURCES test/dvrk_kinematics_test.cc
    DEPENDS rigidcal::kinematics rigidcal::calib_testing
    LABELS unit)
endif()
