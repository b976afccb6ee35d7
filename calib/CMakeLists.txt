# rigidcal::calib, the calibration mathematics of ../shared/method.md. Eigen only, by design: it
# builds and tests in seconds and can be reused without the simulator or OpenCV.
rigidcal_library(calib
  SOURCES
    transform.cc board.cc plane_fit.cc board_frame.cc camera_registration.cc hand_eye.cc
    error_theory.cc metrics.cc camera_model.cc charuco_target.cc hand_eye_refinement.cc
    stereo_marker.cc marker_pose_error.cc stereo_pose.cc stereo_target.cc
    ${RIGIDCAL_REVISION_FILE}
  PUBLIC_DEPENDS Eigen3::Eigen)
add_dependencies(rigidcal_calib rigidcal_revision_stamp)

add_subdirectory(opencv)

if(RIGIDCAL_BUILD_TESTS)
  add_subdirectory(test)
endif()
