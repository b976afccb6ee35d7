# rigidcal::scenarios: the only layer that composes the ones below into jobs: calibrating a dataset,
# evaluating and exporting a calibration, and the simulated cell's jobs (a dataset simulated, a view
# rendered, a touching record turned into a dataset for every source of records).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
rigidcal_library(scenarios
  SOURCES
    calibrate.cc dvrk_config.cc evaluate.cc export.cc jsonc.cc plausibility.cc synthetic_cell.cc
    record_dataset.cc recording_header.cc simulate.cc import_bag.cc procedure_events.cc
    stereo_calibrate.cc
  PUBLIC_DEPENDS rigidcal::dataset rigidcal::rig rigidcal::sim nlohmann_json::nlohmann_json rigidcal::bag
    rigidcal::rig_ros_common opencv_core  # stereo_calibrate.h takes cv::Mat images
  PRIVATE_DEPENDS rigidcal::calib rigidcal::calib_opencv rigidcal::kinematics rigidcal::vision
    yaml-cpp)

if(RIGIDCAL_BUILD_TESTS)
  foreach(name calibrate dvrk_config evaluate export jsonc plausibility synthetic_cell import_bag procedure_events)
    rigidcal_test(scenarios_${name}_test
      SOURCES test/${name}_test.cc
      DEPENDS rigidcal::scenarios rigidcal::calib_testing
      LABELS unit)
  endforeach()
  # On pairs drawn by vision's stand-in renderer (no MuJoCo).
  rigidcal_test(scenarios_stereo_calibrate_test
    SOURCES test/stereo_calibrate_test.cc
    DEPENDS rigidcal::scenarios rigidcal::calib_testing rigidcal::vision_testing
    LABELS unit)
  # It reads the documented defaults file, models/plausibility.yaml.
  target_compile_definitions(scenarios_plausibility_test PRIVATE RIGIDCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # These render (EGL, llvmpipe on CI).
  foreach(name simulate charuco_session)
    rigidcal_test(scenarios_${name}_test
      SOURCES test/${name}_test.cc
      DEPENDS rigidcal::scenarios rigidcal_sim_testing rigidcal::calib_testing rigidcal::vision
        opencv_aruco opencv_imgcodecs
      LABELS sim)
  endforeach()
endif()

# A developer's tool: the calibration view and a false-colour depth image for docs/images/
add_executable(rigidcal_render_view tools/render_view.cc)
target_link_libraries(rigidcal_render_view PRIVATE rigidcal::scenarios rigidcal::sim opencv_imgcodecs
                      opencv_imgproc rigidcal_warnings)

add_subdirectory(ros)
