# The layers of rigidcal, lowest first, and the layers each may use (include and link). A layer is a
# top-level folder; its library targets are rigidcal_<folder> and rigidcal_<folder>_<part>. Nothing
# may use a layer above it or beside it unless listed here: tests/layers_test (CheckLayerIncludes.cmake)
# fails on an #include that breaks this, and rigidcal_check_layer_links() fails the configuration
# on a link that does.
set(RIGIDCAL_LAYERS calib kinematics dataset bag vision report rig sim scenarios bench sweep budget cli)
set(RIGIDCAL_LAYER_USES_calib      "")
set(RIGIDCAL_LAYER_USES_kinematics "calib")
set(RIGIDCAL_LAYER_USES_dataset    "calib;kinematics")  # kinematics: the endoscope types' names
set(RIGIDCAL_LAYER_USES_bag        "calib")  # recorded bags to typed, stamped messages
set(RIGIDCAL_LAYER_USES_vision     "calib")
set(RIGIDCAL_LAYER_USES_report     "calib;dataset")
set(RIGIDCAL_LAYER_USES_rig        "calib;kinematics;dataset;vision")  # dataset: replay; vision: rig/ros stereo rectification
set(RIGIDCAL_LAYER_USES_sim        "calib;kinematics;dataset;vision;rig")
set(RIGIDCAL_LAYER_USES_scenarios  "calib;kinematics;dataset;bag;vision;rig;sim")
set(RIGIDCAL_LAYER_USES_bench      "calib;kinematics;dataset;vision;report;rig;sim;scenarios")
set(RIGIDCAL_LAYER_USES_sweep      "calib;kinematics;dataset;vision;report;rig;sim;scenarios;bench")
set(RIGIDCAL_LAYER_USES_budget     "calib;kinematics;dataset;vision;report;rig;sim;scenarios;bench;sweep")
set(RIGIDCAL_LAYER_USES_cli        "${RIGIDCAL_LAYERS}")
# Above every layer, so they may use any: the program's end-to-end tests, the speed measurements and
# the fuzz targets.
set(RIGIDCAL_TOP_FOLDERS tests speed fuzz)

# The layer of a target name (rigidcal_sim_testing, rigidcal::rig_ros -> sim, rig), or "" when the
# target is not one of a layer's.
function(rigidcal_layer_of target out)
  string(REGEX REPLACE "^rigidcal(::|_)" "" name "${target}")
  set(found "")
  if(NOT name STREQUAL target)
    foreach(layer IN LISTS RIGIDCAL_LAYERS)
      if(name STREQUAL layer OR name MATCHES "^${layer}_")
        set(found ${layer})
        break()
      endif()
    endforeach()
  endif()
  set(${out} "${found}" PARENT_SCOPE)
endfunction()

# Fails the configuration when a layer's library links a layer it may not use.
function(rigidcal_check_layer_links)
  get_property(targets GLOBAL PROPERTY RIGIDCAL_LIBRARY_TARGETS)
  foreach(target IN LISTS targets)
    rigidcal_layer_of(${target} layer)
    get_target_property(links ${target} LINK_LIBRARIES)
    get_target_property(interface_links ${target} INTERFACE_LINK_LIBRARIES)
    foreach(link IN LISTS links interface_links)
      rigidcal_layer_of("${link}" used)
      if(used AND NOT used STREQUAL layer AND NOT used IN_LIST RIGIDCAL_LAYER_USES_${layer})
        message(FATAL_ERROR "rigidcal: ${target} (layer ${layer}) links ${link} (layer ${used}), "
                            "which cmake/Layers.cmake does not let ${layer} use")
      endif()
    endforeach()
  endforeach()
endfunction()
