# End-to-end tests of the `rigidcal` program: real datasets on disk, the real binary, its exit codes,
# its messages and what it leaves behind.
rigidcal_test(cli_test
  SOURCES cli_test.cc
  DEPENDS rigidcal::scenarios rigidcal::dataset rigidcal::calib_testing
  LABELS cli)
target_compile_definitions(cli_test PRIVATE RIGIDCAL_BINARY="$<TARGET_FILE:rigidcal>")
add_dependencies(cli_test rigidcal)
