# rigidcal::scenarios: the jobs the command line runs, composed from the layers below.
rigidcal_library(scenarios
  SOURCES calibrate.cc dvrk_config.cc evaluate.cc export.cc jsonc.cc plausibility.cc synthetic_cell.cc
    import_bag.cc
  PUBLIC_DEPENDS rigidcal::dataset nlohmann_json::nlohmann_json rigidcal::bag rigidcal::rig_ros_common
  PRIVATE_DEPENDS rigidcal::calib rigidcal::calib_opencv rigidcal::kinematics rigidcal::vision)

if(RIGIDCAL_BUILD_TESTS)
  foreach(name calibrate dvrk_config evaluate export jsonc plausibility synthetic_cell import_bag)
    rigidcal_test(scenarios_${name}_test
      SOURCES test/${name}_test.cc
      DEPENDS rigidcal::scenarios rigidcal::calib_testing
      LABELS unit)
  endforeach()
  # It reads the documented defaults file, models/plausibility.yaml.
  target_compile_definitions(scenarios_plausibility_test PRIVATE RIGIDCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
