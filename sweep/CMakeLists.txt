# Noise sweeps over the simulated cell: configuration, seeded trials, shards, durable resumable
# tables, merging and plotting (`rigidcal sweep | merge | plot`).
rigidcal_library(sweep
  SOURCES sweep_config.cc cell_parameters.cc trials.cc rows.cc run.cc merge.cc plot.cc
  PUBLIC_DEPENDS rigidcal::report rigidcal::bench rigidcal::sim rigidcal::dataset
  PRIVATE_DEPENDS rigidcal::scenarios rigidcal::rig rigidcal::calib rigidcal::kinematics)

if(RIGIDCAL_BUILD_TESTS)
  rigidcal_test(sweep_unit_test SOURCES test/sweep_unit_test.cc DEPENDS rigidcal::sweep rigidcal::scenarios rigidcal::calib_testing LABELS unit)
endif()
