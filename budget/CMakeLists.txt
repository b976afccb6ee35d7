# The error budget over the simulated cell (`rigidcal budget`): each error source alone and removed,
# over paired seeds, per benchmark and method; its JSON, Markdown and figures.
rigidcal_library(budget
  SOURCES budget.cc outputs.cc
  PUBLIC_DEPENDS rigidcal::sweep rigidcal::bench rigidcal::report rigidcal::sim nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS rigidcal::dataset rigidcal::calib)

if(RIGIDCAL_BUILD_TESTS)
  rigidcal_test(budget_unit_test SOURCES test/budget_unit_test.cc DEPENDS rigidcal::budget rigidcal::dataset rigidcal::calib_testing LABELS unit)
  rigidcal_test(budget_accuracy_test SOURCES test/budget_accuracy_test.cc DEPENDS rigidcal::budget rigidcal::calib_testing LABELS accuracy)
endif()
