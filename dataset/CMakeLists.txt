# rigidcal::dataset: the file formats (docs/dataset-format.md): datasets, calibration results,
# ground truth, camera intrinsics. yaml-cpp and plain CSV.
rigidcal_library(dataset
  SOURCES files.cc outputs.cc csv.cc yaml_io.cc dataset.cc calibration_file.cc stereo_camera.cc
  PUBLIC_DEPENDS rigidcal::calib yaml-cpp
  PRIVATE_DEPENDS rigidcal::kinematics)

if(RIGIDCAL_BUILD_TESTS)
  foreach(name files outputs csv dataset calibration_file round_trip stereo_camera)
    rigidcal_test(dataset_${name}_test
      SOURCES test/${name}_test.cc
      DEPENDS rigidcal::dataset rigidcal::calib_testing
      LABELS unit)
  endforeach()
endif()
