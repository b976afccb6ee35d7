cmake_minimum_required(VERSION 3.25)
project(rigidcal VERSION 0.1.0 DESCRIPTION "Rigid 3-D calibration of the dVRK, with a MuJoCo validation harness"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RIGIDCAL_BUILD_TESTS "Build the test suite (default: when rigidcal is the top-level project)"
       ${PROJECT_IS_TOP_LEVEL})
option(RIGIDCAL_WERROR "Treat compiler warnings as errors" OFF)
# A sanitized build (.ci/run builds one into build-asan and runs the unit, cli and sim tests in it):
# -DRIGIDCAL_SANITIZE=address,undefined instruments every target of the project (not the system's
# libraries) and makes the first error fatal, so that a test in which one fires fails.
set(RIGIDCAL_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), e.g. address,undefined; empty: none")
if(RIGIDCAL_SANITIZE)
  add_compile_options(-fsanitize=${RIGIDCAL_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${RIGIDCAL_SANITIZE})
  message(STATUS "rigidcal: sanitizers ${RIGIDCAL_SANITIZE}")
endif()
# libFuzzer targets (fuzz/, clang only). libFuzzer's coverage instrumentation goes on the parsers'
# libraries only (fuzz/CMakeLists.txt), so the tests of the same tree run at plain ASan speed.
option(RIGIDCAL_FUZZ "Build the libFuzzer targets of fuzz/ (clang; with RIGIDCAL_SANITIZE)" OFF)
if(RIGIDCAL_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "rigidcal: RIGIDCAL_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++; scripts/setup.sh installs it)")
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(RigidcalTargets)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d imgproc imgcodecs aruco)
# PCL only for the point-cloud plane fit of vision/ (kept inside vision/*.cc, never in a header).
find_package(PCL 1.13 REQUIRED COMPONENTS common sample_consensus)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(mujoco 2.2 REQUIRED)                      # sim: the simulated cell
find_package(urdfdom REQUIRED)                         # sim: the arm models
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)    # sim: headless rendering through EGL

# The ROS 1 hardware backend (rig/ros/; `rigidcal record --backend ros`, `rigidcal sim-node`):
# AUTO builds it when Debian's ROS 1 packages are found (scripts/setup.sh installs them), ON
# requires them, OFF leaves it out. Without it everything else builds and tests the same.
set(RIGIDCAL_WITH_ROS AUTO CACHE STRING "Build the ROS 1 backend: AUTO (if found), ON or OFF")
set_property(CACHE RIGIDCAL_WITH_ROS PROPERTY STRINGS AUTO ON OFF)
set(RIGIDCAL_ROS_ENABLED OFF)
if(NOT RIGIDCAL_WITH_ROS STREQUAL "OFF")
  find_package(PkgConfig)
  if(PkgConfig_FOUND)
    # Debian's ROS 1 is catkin-less: its packages install pkg-config files.
    pkg_check_modules(ROS1 IMPORTED_TARGET roscpp std_msgs sensor_msgs geometry_msgs)
  endif()
  if(ROS1_FOUND)
    set(RIGIDCAL_ROS_ENABLED ON)
    message(STATUS "rigidcal: the ROS 1 backend is on (roscpp ${ROS1_roscpp_VERSION})")
  elseif(RIGIDCAL_WITH_ROS STREQUAL "ON")
    message(FATAL_ERROR "rigidcal: RIGIDCAL_WITH_ROS=ON but roscpp, std_msgs, sensor_msgs, "
                        "or geometry_msgs was not found by pkg-config (scripts/setup.sh installs them)")
  else()
    message(STATUS "rigidcal: the ROS 1 backend is off: roscpp, std_msgs, sensor_msgs and geometry_msgs "
                   "were not all found by pkg-config (scripts/setup.sh installs them)")
  endif()
else()
  message(STATUS "rigidcal: the ROS 1 backend is off (RIGIDCAL_WITH_ROS=OFF)")
endif()

if(RIGIDCAL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# Layers, lowest first (cmake/Layers.cmake says which each may use; the configuration fails on a
# link against it, the test layers_include_check on an include). Each folder holds its layer's
# library targets (rigidcal::<folder>, rigidcal::<folder>_<part>) and their test/.
include(Layers)
add_subdirectory(calib)        # calibration mathematics; Eigen only
add_subdirectory(kinematics)   # dVRK arm kinematics (modified DH); Eigen only
add_subdirectory(dataset)      # the dataset and result file formats (YAML, CSV)
add_subdirectory(bag)          # recorded bags (ROS 1 bag, MCAP) read into typed, stamped messages
add_subdirectory(vision)       # image pipeline: ArUco, depth alignment, object finders (OpenCV, PCL)
add_subdirectory(report)       # statistics, charts and tables of results
add_subdirectory(rig)          # the backend interface (arms, camera), CRTK-named; its backends
add_subdirectory(sim)          # the simulated cell: MuJoCo, EGL, noise models; a rig backend
add_subdirectory(scenarios)    # the only layer that composes: every job the command line runs
add_subdirectory(bench)        # the paper's benchmarks on the simulated cell, every method vs the truth
add_subdirectory(sweep)        # noise sweeps: seeded trials, shards, resume, merge, plots
add_subdirectory(budget)       # the error budget: which error source limits each method
add_subdirectory(cli)          # the `rigidcal` program
add_subdirectory(speed)        # speed measurements (not the paper's benchmarks)
if(RIGIDCAL_FUZZ)
  add_subdirectory(fuzz)       # libFuzzer targets for the readers of outside input
endif()
rigidcal_check_layer_links()

if(RIGIDCAL_BUILD_TESTS)
  add_subdirectory(tests)      # end-to-end tests of the `rigidcal` program
  add_test(NAME layers_include_check
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayerIncludes.cmake)
  set_tests_properties(layers_include_check PROPERTIES LABELS unit)
endif()
