# rigidcal::rig_replay: a recorded dataset as a rig backend (images read with OpenCV). Apart from
# rigidcal::rig so that the interface itself stays Eigen-only.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
rigidcal_library(rig_replay
  SOURCES replay_rig.cc
  PUBLIC_DEPENDS rigidcal::rig rigidcal::dataset
  PRIVATE_DEPENDS opencv_core opencv_imgproc opencv_imgcodecs)

if(RIGIDCAL_BUILD_TESTS)
  rigidcal_test(rig_replay_rig_test
    SOURCES test/replay_rig_test.cc
    DEPENDS rigidcal::rig_replay rigidcal::calib_testing opencv_imgcodecs
    LABELS unit)
endif()
