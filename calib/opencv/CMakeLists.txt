# rigidcal::calib_opencv: OpenCV 4.6's hand-eye solvers wrapped as comparison methods. Kept apart so
# that rigidcal::calib depends on Eigen alone.
rigidcal_library(calib_opencv
  SOURCES opencv_hand_eye.cc
  PUBLIC_DEPENDS rigidcal::calib
  PRIVATE_DEPENDS opencv_core opencv_calib3d)

if(RIGIDCAL_BUILD_TESTS)
  rigidcal_test(calib_opencv_test
    SOURCES test/opencv_hand_eye_test.cc
    DEPENDS rigidcal::calib_opencv rigidcal::calib_testing
    LABELS unit)
endif()
