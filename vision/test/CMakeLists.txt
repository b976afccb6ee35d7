# rigidcal::vision_testing: a stand-in for real captures. Renders an RGB-D pair of the board by plain
# projective geometry (no MuJoCo), for vision's tests and for the later harness to reuse.
add_library(rigidcal_vision_testing STATIC synthetic_rgbd.cc)
add_library(rigidcal::vision_testing ALIAS rigidcal_vision_testing)
target_link_libraries(rigidcal_vision_testing PUBLIC rigidcal::vision
                      PRIVATE opencv_imgproc opencv_aruco rigidcal_warnings)

foreach(name cv_conversions images aruco_detection depth_points depth_alignment camera_pipeline
             report_image synthetic_rgbd charuco_detection object_finders stereo_depth
             corner_edge_fit stereo_object_finders stereo_marker stereo_rectification
             stereo_charuco)
  rigidcal_test(vision_${name}_test
    SOURCES ${name}_test.cc
    DEPENDS rigidcal::vision rigidcal::vision_testing rigidcal::calib_testing
            opencv_imgproc opencv_imgcodecs
    LABELS unit)
endforeach()
