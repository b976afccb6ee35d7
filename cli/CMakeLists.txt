# The `rigidcal` program: argument parsing and what to print; the work is in scenarios/.
add_executable(rigidcal main.cc calibrate_command.cc evaluate_command.cc export_command.cc simulate_command.cc synthesize_command.cc bench_command.cc
  sweep_command.cc)
target_link_libraries(rigidcal PRIVATE rigidcal::scenarios rigidcal::sim rigidcal::bench rigidcal::sweep rigidcal::dataset CLI11::CLI11 rigidcal_warnings)
