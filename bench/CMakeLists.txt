# rigidcal::bench, the benchmarks of ../shared/method.md ("Benchmarks") on the simulated cell, for
# every calibration method, against ground truth; and their tables, CSVs and figures
# (docs/benchmarks.md). The finders of its objects are vision's (vision/object_finders.h).

rigidcal_library(bench
  SOURCES
    methods.cc simulated_cell.cc camera_measurements.cc grasping.cc dual_arm.cc spiral.cc
    bench.cc figures.cc report.cc seeds.cc
  PUBLIC_DEPENDS rigidcal::report rigidcal::scenarios rigidcal::sim rigidcal::rig rigidcal::vision rigidcal::calib rigidcal::dataset
    opencv_core nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS rigidcal::vision opencv_imgproc opencv_imgcodecs)

if(RIGIDCAL_BUILD_TESTS)
  add_subdirectory(test)
endif()

# docs/fast-mode.md's comparison of the fast mode with the rendered mode on the same seeds.
add_executable(rigidcal_fast_mode_compare tools/fast_mode_compare.cc)
target_link_libraries(rigidcal_fast_mode_compare PRIVATE rigidcal::bench rigidcal_warnings)
