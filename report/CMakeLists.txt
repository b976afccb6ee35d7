# rigidcal::report: what the benchmarks and the sweeps both report with: summary statistics with
# their intervals (statistics.h) and a small chart kit on OpenCV (chart.h). No knowledge of either.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
rigidcal_library(report
  SOURCES statistics.cc chart.cc
  PUBLIC_DEPENDS opencv_core
  PRIVATE_DEPENDS rigidcal::dataset opencv_imgproc opencv_imgcodecs)

if(RIGIDCAL_BUILD_TESTS)
  foreach(name statistics chart)
    rigidcal_test(report_${name}_test
      SOURCES test/${name}_test.cc
      DEPENDS rigidcal::report opencv_imgproc
      LABELS unit)
  endforeach()
endif()
