# Google Benchmark measurements of the calibration core, the image pipeline and the simulator
# (docs/performance.md). Not tests: run build/benchmarks/rigidcal_benchmarks by hand.
find_package(benchmark REQUIRED)
add_executable(rigidcal_benchmarks core_benchmarks.cc)
target_link_libraries(rigidcal_benchmarks PRIVATE
  rigidcal::calib rigidcal::calib_opencv rigidcal::vision rigidcal::vision_testing rigidcal::sim
  rigidcal::scenarios rigidcal::bench rigidcal::sweep rigidcal::calib_testing benchmark::benchmark rigidcal_warnings)
