# rigidcal::vision, the image pipeline of ../shared/method.md Step 2: ArUco detection on the colour
# image, the marker pose aligned on the depth image's point cloud, X_CW by Step 1's construction, and
# the annotated report image; and the benchmarks' object finders (the ring, the tip marker). OpenCV is
# public (cv::Mat is the image type of the API); PCL is private and confined to ransac_plane.cc and
# object_finders.cc (its k-d tree), so that no other translation unit pays for its headers.
find_package(PCL 1.13 REQUIRED COMPONENTS common sample_consensus search kdtree)
rigidcal_library(vision
  SOURCES
    cv_conversions.cc images.cc aruco_detection.cc depth_points.cc depth_alignment.cc
    camera_pipeline.cc report_image.cc charuco_detection.cc ransac_plane.cc object_finders.cc
    stereo_marker.cc stereo_depth.cc corner_edge_fit.cc stereo_object_finders.cc
    stereo_rectification.cc stereo_charuco.cc
  PUBLIC_DEPENDS rigidcal::calib opencv_core
  PRIVATE_DEPENDS opencv_imgproc opencv_imgcodecs opencv_calib3d opencv_aruco
                  pcl_common pcl_sample_consensus pcl_search pcl_kdtree)

if(RIGIDCAL_BUILD_TESTS)
  add_subdirectory(test)
endif()
