# The benchmarks' tests. Unit tests run the error computations on constructed cells with known
# answers (fake_cell.h: ideal arms, no rendering); the sim-labelled ones render (EGL, llvmpipe).
add_library(rigidcal_bench_testing INTERFACE)
target_include_directories(rigidcal_bench_testing INTERFACE ${PROJECT_SOURCE_DIR})

foreach(name methods grasping dual_arm spiral figures report seeds)
  rigidcal_test(bench_${name}_test
    SOURCES ${name}_test.cc
    DEPENDS rigidcal::bench rigidcal::calib_testing opencv_imgproc
    LABELS unit)
endforeach()
foreach(name simulated_cell bench stereo_measurements)
  rigidcal_test(bench_${name}_test
    SOURCES ${name}_test.cc
    DEPENDS rigidcal::bench rigidcal::calib_testing opencv_imgproc
    LABELS sim)
endforeach()

