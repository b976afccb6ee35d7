# rigidcal::sim, the simulated dVRK cell: MuJoCo 2.2.2 rendering through EGL, the arms from URDF
# (urdfdom), the noise models, and a backend of rig/'s interface. Depends on calib, kinematics and
# rig, and privately on dataset (its YAML reader) and vision (the analytic sensor model solves the
# marker pose as the pipeline does); nothing below it depends on it.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs aruco)

rigidcal_library(sim
  SOURCES
    mujoco_support.cc egl_context.cc config.cc urdf_arm.cc arm_error.cc mjcf.cc renderer.cc
    rgbd_noise.cc camera_error.cc true_cell.cc cell_state.cc simulator.cc analytic_sensor.cc
    stereo_camera.cc
  PUBLIC_DEPENDS rigidcal::calib rigidcal::kinematics rigidcal::rig mujoco::mujoco
    Eigen3::Eigen
  PRIVATE_DEPENDS rigidcal::dataset rigidcal::vision urdfdom::urdfdom_model OpenGL::EGL OpenGL::OpenGL yaml-cpp
    opencv_core opencv_imgproc opencv_imgcodecs opencv_aruco)
# The whole-image pixel passes (sim/pixel_pass.h): vectorisable sqrt, round and selects, and no
# contraction into FMA, so that their AVX2 and baseline versions give the same bytes.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(renderer.cc rgbd_noise.cc PROPERTIES
    COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
endif()
target_compile_definitions(rigidcal_sim PRIVATE
  RIGIDCAL_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

# Writes models/psm.urdf and models/ecm.urdf from the DH tables (the checked-in files are its output).
add_executable(rigidcal_write_models tools/write_models.cc)
target_link_libraries(rigidcal_write_models PRIVATE rigidcal::sim rigidcal_warnings)

if(RIGIDCAL_BUILD_TESTS)
  add_library(rigidcal_sim_testing STATIC test/mujoco_fixture.cc)
  target_link_libraries(rigidcal_sim_testing PUBLIC rigidcal::sim GTest::gtest PRIVATE rigidcal_warnings)
  foreach(name mujoco_support config urdf_arm arm_error rgbd_noise counter_random analytic_sensor)
    rigidcal_test(sim_${name}_test
      SOURCES test/${name}_test.cc
      DEPENDS rigidcal::sim rigidcal_sim_testing rigidcal::calib_testing
      LABELS unit)
  endforeach()
  # The camera unit's errors in the fast mode's model: the marker's corners from vision/.
  rigidcal_test(sim_camera_error_test
    SOURCES test/camera_error_test.cc
    DEPENDS rigidcal::sim rigidcal_sim_testing rigidcal::calib_testing rigidcal::vision opencv_core
    LABELS unit)
  # These render (EGL, llvmpipe on CI): a handful of frames each.
  foreach(name egl_context mjcf renderer simulator analytic_sensor_rendered camera_error_rendered
      stereo_camera)
    rigidcal_test(sim_${name}_test
      SOURCES test/${name}_test.cc
      DEPENDS rigidcal::sim rigidcal_sim_testing rigidcal::calib_testing rigidcal::vision opencv_aruco
        opencv_imgcodecs
      LABELS sim)
  endforeach()
endif()


# docs/fast-mode.md's measurement of the rendered pipeline's ArUco corner error (the analytic sensor
# model's corner terms).
add_executable(rigidcal_corner_error tools/corner_error.cc)
target_link_libraries(rigidcal_corner_error PRIVATE rigidcal::sim rigidcal::vision opencv_core
                      rigidcal_warnings)
