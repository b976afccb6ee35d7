# libFuzzer targets for the parsers of outside input, built with clang when
# -DRIGIDCAL_FUZZ=ON (with -DRIGIDCAL_SANITIZE=address,undefined: .ci/fuzz.sh). One executable per
# file a user hands rigidcal: fuzz_<file> reads the fuzzer's bytes as that file of the example
# dataset (dataset_file_fuzzer.cc). Seeds: examples/synthetic/; regression corpus: tests/fuzz/.
# Built with clang 14 and run by .ci/fuzz.sh in .ci/run (no findings so far).
# Not yet here: the sweep files and cell configurations, the PNG readers, the dVRK JSON of
# `export --system` (their libraries pull in the simulator; a next step).
add_custom_target(rigidcal_fuzzers)
foreach(file dataset.yaml touches.csv captures.csv camera.yaml truth.yaml calibration.yaml)
  string(REPLACE "." "_" name ${file})
  add_executable(fuzz_${name} dataset_file_fuzzer.cc)
  target_compile_definitions(fuzz_${name} PRIVATE RIGIDCAL_FUZZ_FILE="${file}"
                             RIGIDCAL_EXAMPLE_DATASET="${PROJECT_SOURCE_DIR}/examples/synthetic")
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE rigidcal::dataset rigidcal_warnings)
  add_dependencies(rigidcal_fuzzers fuzz_${name})
endforeach()
