# libFuzzer targets for the parsers of outside input, built with clang when -DRIGIDCAL_FUZZ=ON
# (with -DRIGIDCAL_SANITIZE=address,undefined: the tree of .ci/asan-tree.sh, run by .ci/fuzz.sh).
# One executable per file a user hands rigidcal: fuzz_<file> reads the fuzzer's bytes as that
# file of the example dataset (dataset_file_fuzzer.cc). Seeds: examples/synthetic/; regression
# corpus: tests/fuzz/.
# Built with clang 14 in build-asan and run by .ci/fuzz.sh in .ci/run; what they found is in
# tests/fuzz/mcap/ and tests/fuzz/dvrk_json/ (each fixed, kept as a regression input).
# input_fuzzer.cc has the other readers of a user's files: cell and sweep configurations, record's
# and import's configuration, the PNG readers, the dVRK JSON of `export --system` and the MCAP reader.
# Each links only the library (or the sources) its reader needs, to keep the sanitized build short.
# Not fuzzed: the ROS 1 bag reader (ROS's own librosbag_storage; the fuzz build is without ROS).
add_custom_target(rigidcal_fuzzers)

# libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link) on the code that reads outside
# input: the libraries below, which are parsers through and through, and each fuzzer's own sources
# (-fsanitize=fuzzer). The readers that live in a larger library (sim/config.cc in rigidcal_sim,
# sweep/sweep_config.cc with the cell parameters it reads, vision/images.cc, scenarios' JSON) are
# compiled into their fuzzer. The rest of the tree is not instrumented, so that the tests of this
# tree (.ci/sanitize.sh) run at plain ASan speed rather than with coverage counters in every
# function.
foreach(parsers rigidcal_dataset rigidcal_bag rigidcal_rig_ros_common)
  target_compile_options(${parsers} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()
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

# fuzz_NAME: input_fuzzer.cc with its reader (RIGIDCAL_FUZZ_<KIND>), the file name the input is
# written as, and what the reader needs.
function(rigidcal_input_fuzzer name kind file_name)
  cmake_parse_arguments(FUZZ "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(fuzz_${name} input_fuzzer.cc ${FUZZ_SOURCES})
  target_compile_definitions(fuzz_${name} PRIVATE RIGIDCAL_FUZZ_${kind}=1
                             RIGIDCAL_FUZZ_INPUT_NAME="${file_name}")
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE ${FUZZ_LIBRARIES} rigidcal_warnings)
  add_dependencies(rigidcal_fuzzers fuzz_${name})
endfunction()
rigidcal_input_fuzzer(cell_yaml CELL_YAML cell.yaml
  SOURCES ${PROJECT_SOURCE_DIR}/sim/config.cc
  LIBRARIES rigidcal::sim)
rigidcal_input_fuzzer(sweep_yaml SWEEP_YAML sweep.yaml
  SOURCES ${PROJECT_SOURCE_DIR}/sweep/sweep_config.cc
          ${PROJECT_SOURCE_DIR}/sweep/cell_parameters.cc
  LIBRARIES rigidcal::bench rigidcal::sim rigidcal::dataset rigidcal::kinematics)
rigidcal_input_fuzzer(record_yaml RECORD_YAML record.yaml LIBRARIES rigidcal::rig_ros_common)
rigidcal_input_fuzzer(color_png PNG color.png
  SOURCES ${PROJECT_SOURCE_DIR}/vision/images.cc
  LIBRARIES rigidcal::calib opencv_core opencv_imgcodecs)
rigidcal_input_fuzzer(depth_png PNG depth.png
  SOURCES ${PROJECT_SOURCE_DIR}/vision/images.cc
  LIBRARIES rigidcal::calib opencv_core opencv_imgcodecs)
rigidcal_input_fuzzer(dvrk_json DVRK_JSON system.json
  SOURCES ${PROJECT_SOURCE_DIR}/scenarios/jsonc.cc ${PROJECT_SOURCE_DIR}/scenarios/dvrk_config.cc
  LIBRARIES rigidcal::dataset)
rigidcal_input_fuzzer(mcap MCAP recording.mcap LIBRARIES rigidcal::bag)
