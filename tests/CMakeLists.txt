# End-to-end tests of the `rigidcal` program: real datasets on disk, the real binary, its exit codes,
# its messages and what it leaves behind.
rigidcal_test(cli_test
  SOURCES cli_test.cc
  DEPENDS rigidcal::scenarios rigidcal::dataset rigidcal::calib_testing
  LABELS cli)
target_compile_definitions(cli_test PRIVATE RIGIDCAL_BINARY="$<TARGET_FILE:rigidcal>")
add_dependencies(cli_test rigidcal)

# `rigidcal export` on a lab's dVRK files and into the ROS formats, read back by each loader's rules.
rigidcal_test(cli_export_test
  SOURCES cli_export_test.cc
  DEPENDS rigidcal::dataset rigidcal::calib_testing nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(cli_export_test PRIVATE RIGIDCAL_BINARY="$<TARGET_FILE:rigidcal>")
add_dependencies(cli_export_test rigidcal)

# The whole method on the simulated cell: simulate, calibrate from rendered pixels and depth, compare
# with the truth.
rigidcal_test(end_to_end_test
  SOURCES end_to_end_test.cc
  DEPENDS rigidcal::scenarios rigidcal::sim rigidcal::dataset rigidcal::calib_testing
  LABELS accuracy)

# The harness's floor: with every noise knob at zero the paper's chain is exact to 0.05 mm in every
# camera benchmark (the full rendered bench of seed 7, about 30 s).
rigidcal_test(noise_free_floor_test
  SOURCES noise_free_floor_test.cc
  DEPENDS rigidcal::bench rigidcal::sim rigidcal::calib_testing
  LABELS accuracy)

# The program on rendered images that are missing, broken or show no usable board.
rigidcal_test(cli_images_test
  SOURCES cli_images_test.cc
  DEPENDS rigidcal::scenarios rigidcal::sim rigidcal::vision rigidcal::dataset rigidcal::calib_testing
  LABELS cli)
target_compile_definitions(cli_images_test PRIVATE RIGIDCAL_BINARY="$<TARGET_FILE:rigidcal>")
add_dependencies(cli_images_test rigidcal)

# Noise sweeps end to end: whole vs shards merged, a real kill and resume, bad arguments.
rigidcal_test(sweep_cli_test
  SOURCES sweep_cli_test.cc
  DEPENDS rigidcal::sweep rigidcal::dataset rigidcal::calib_testing
  LABELS cli)
target_compile_definitions(sweep_cli_test PRIVATE RIGIDCAL_BINARY="$<TARGET_FILE:rigidcal>"
                           RIGIDCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sweep_cli_test rigidcal)

# The error budget end to end: its files and record, its refusals.
rigidcal_test(budget_cli_test
  SOURCES budget_cli_test.cc
  DEPENDS rigidcal::dataset rigidcal::calib_testing nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(budget_cli_test PRIVATE RIGIDCAL_BINARY="$<TARGET_FILE:rigidcal>")
add_dependencies(budget_cli_test rigidcal)

# The fast mode (the analytic sensor model) against the rendered mode on the same seeds: their
# error statistics agree within the Monte-Carlo spread and the rendered mode's zero-noise floor.
rigidcal_test(fast_mode_agreement_test
  SOURCES fast_mode_agreement_test.cc
  DEPENDS rigidcal::bench rigidcal::sim rigidcal::calib_testing
  LABELS accuracy)

# The plausibility gates as a user meets them: a table of mutated datasets, the exit code, the
# message and every file left as it was (docs/plausibility.md).
rigidcal_test(cli_plausibility_test
  SOURCES cli_plausibility_test.cc
  DEPENDS rigidcal::scenarios rigidcal::dataset rigidcal::calib_testing
  LABELS cli)
target_compile_definitions(cli_plausibility_test PRIVATE RIGIDCAL_BINARY="$<TARGET_FILE:rigidcal>")
add_dependencies(cli_plausibility_test rigidcal)

# The plausibility gates accept every level of every fast-mode noise sweep (a gate that fires on a
# plausible cell is a wrong bound), and print how close each quantity came to its bound.
rigidcal_test(plausibility_sweeps_test
  SOURCES plausibility_sweeps_test.cc
  DEPENDS rigidcal::sweep rigidcal::bench rigidcal::sim rigidcal::scenarios rigidcal::calib_testing
  LABELS accuracy)
target_compile_definitions(plausibility_sweeps_test PRIVATE RIGIDCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The ROS 1 backend end to end (tests/ros_end_to_end.sh): a roscore of its own on loopback, the
# simulator as a ROS node, `rigidcal record --backend ros --auto`, then calibrate and evaluate
# against the node's truth, compared with the in-process simulator; the node stopped part-way; a
# dry run, which must command nothing; Ctrl-C during a motion, which must hold and write nothing;
# the ChArUco target out of view, refused before anything moves; the stereo endoscope's cell.
if(RIGIDCAL_ROS_ENABLED)
  foreach(mode calibrates node-stops dry-run interrupt charuco-refuses stereo)
    add_test(NAME ros_record_${mode}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ros_end_to_end.sh ${mode} $<TARGET_FILE:rigidcal>
                     ${CMAKE_CURRENT_BINARY_DIR}/ros_${mode})
    set_tests_properties(ros_record_${mode} PROPERTIES LABELS ros TIMEOUT 400
                         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endforeach()
  # RosRig in a live graph: a target outside the envelope is refused before anything is published.
  add_test(NAME ros_rig_refuses_outside_envelope
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ros_end_to_end.sh refuses $<TARGET_FILE:rigidcal>
                   ${CMAKE_CURRENT_BINARY_DIR}/ros_refuses $<TARGET_FILE:rig_ros_rig_test>)
  set_tests_properties(ros_rig_refuses_outside_envelope PROPERTIES LABELS ros TIMEOUT 300
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

# `rigidcal import` of a ROS 1 bag and of an MCAP file (tests/ros_bag_import.sh): `rosbag record`
# (tests/rosbag_record.cc, rosbag's recorder library, which Debian ships without its executable)
# records the topics while `rigidcal record --auto` runs against `rigidcal sim-node`; the bag, or
# its MCAP rewrite, imported, must calibrate within 0.01 mm of the live recording; and the stereo
# endoscope's recording likewise.
if(RIGIDCAL_ROS_ENABLED AND RIGIDCAL_BAG_ROS1)
  find_library(RIGIDCAL_ROSBAG_LIBRARY rosbag)
  find_library(RIGIDCAL_TOPIC_TOOLS_LIBRARY topic_tools)
  if(RIGIDCAL_ROSBAG_LIBRARY AND RIGIDCAL_TOPIC_TOOLS_LIBRARY)
    add_executable(rosbag_record rosbag_record.cc)
    target_link_libraries(rosbag_record PRIVATE ${RIGIDCAL_ROSBAG_LIBRARY} ${RIGIDCAL_TOPIC_TOOLS_LIBRARY}
                          rigidcal_rosbag_storage rigidcal_warnings)
    set_target_properties(rosbag_record PROPERTIES CXX_STANDARD 17)
    # Each test's name and ros_bag_import.sh's mode. The MCAP ones rewrite the recording, every
    # message, as a ROS 2 MCAP file with the MCAP reference writer (scripts/mcap/ros1_to_mcap.mjs)
    # and are skipped (exit 77) when node or scripts/mcap's npm packages are absent.
    foreach(test IN ITEMS "ros_bag_import_calibrates calibrates" "ros_mcap_import_calibrates mcap"
                          "ros_bag_import_stereo stereo" "ros_mcap_import_stereo stereo-mcap")
      separate_arguments(test)
      list(GET test 0 name)
      list(GET test 1 mode)
      add_test(NAME ${name}
               COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ros_bag_import.sh ${mode} $<TARGET_FILE:rigidcal>
                       $<TARGET_FILE:rosbag_record> ${CMAKE_CURRENT_BINARY_DIR}/${name})
      set_tests_properties(${name} PROPERTIES LABELS ros TIMEOUT 500 SKIP_RETURN_CODE 77
                           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    endforeach()
  endif()
endif()

# The example Slurm scripts (examples/sweeps/slurm_array.sh, slurm_submit.sh) under a real
# single-node Slurm that tests/slurm_sweep.sh starts with its own slurm.conf, MUNGE key and ports
# (tests/slurm_cluster.sh): an array with a part scancelled and one requeued, one index resubmitted,
# merged by hand and by the chained merge job, each byte for byte the whole sweep. Needs root and
# Debian's slurm-wlm and munge (scripts/setup.sh); skipped, saying why, without them.
add_test(NAME slurm_sweep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep.sh $<TARGET_FILE:rigidcal>
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm_sweep)
set_tests_properties(slurm_sweep PROPERTIES LABELS slurm TIMEOUT 600 SKIP_RETURN_CODE 77
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The output policy and the strict readers: a table of careless and hostile inputs, each
# with its exit code, its message and every file left as it was.
rigidcal_test(cli_safety_test
  SOURCES cli_safety_test.cc
  DEPENDS rigidcal::scenarios rigidcal::dataset rigidcal::calib_testing
  LABELS cli)
target_compile_definitions(cli_safety_test PRIVATE RIGIDCAL_BINARY="$<TARGET_FILE:rigidcal>")
add_dependencies(cli_safety_test rigidcal)

# The stereo endoscope's cell (models/cell_endoscope.yaml) simulated and calibrated by the stereo
# camera method, against the truth: noise-free to the renderer's floor, and with the default noise
# within the method's predicted error.
rigidcal_test(stereo_end_to_end_test
  SOURCES stereo_end_to_end_test.cc
  DEPENDS rigidcal::scenarios rigidcal::sim rigidcal::dataset rigidcal::calib_testing
  LABELS accuracy)
add_dependencies(stereo_end_to_end_test rigidcal)
target_compile_definitions(stereo_end_to_end_test PRIVATE RIGIDCAL_BINARY="$<TARGET_FILE:rigidcal>")
