# Speed measurements, not the paper's benchmarks (those are bench/) and not tests: run by hand, their
# figures are in docs/performance.md.
#   rigidcal_render_speed FRAMES [WIDTH HEIGHT]  the renderer alone against the bare MuJoCo loop
#   rigidcal_render_speed stereo [FRAMES]       the stereo endoscope's capture against the bare
#                                               render of its two eyes
#   rigidcal_speed                              Google Benchmark: the calibration core, the image
#                                               pipeline, the simulator (built with the tests)
add_executable(rigidcal_render_speed render_speed.cc)
target_link_libraries(rigidcal_render_speed PRIVATE rigidcal::sim rigidcal_warnings)

if(RIGIDCAL_BUILD_TESTS)
  find_package(benchmark REQUIRED)
  add_executable(rigidcal_speed core_speed.cc)
  target_link_libraries(rigidcal_speed PRIVATE
    rigidcal::calib rigidcal::calib_opencv rigidcal::vision rigidcal::vision_testing rigidcal::sim
    rigidcal::scenarios rigidcal::bench rigidcal::sweep rigidcal::calib_testing benchmark::benchmark
    rigidcal_warnings)
endif()
