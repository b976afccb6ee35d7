add_library(rigidcal_calib_testing STATIC testing.cc)
add_library(rigidcal::calib_testing ALIAS rigidcal_calib_testing)
target_link_libraries(rigidcal_calib_testing PUBLIC rigidcal::calib GTest::gtest PRIVATE rigidcal_warnings)

foreach(name transform board camera_model plane_fit board_frame camera_registration hand_eye
    hand_eye_refinement error_theory metrics stereo_marker marker_pose_error stereo_pose
    stereo_target)
  rigidcal_test(calib_${name}_test
    SOURCES ${name}_test.cc
    DEPENDS rigidcal::calib rigidcal::calib_testing
    LABELS unit)
endforeach()
