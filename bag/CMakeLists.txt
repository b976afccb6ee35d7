# rigidcal::bag: recorded bags read into typed, stamped messages (bag/recording.h): MCAP (ROS 2's
# bags, bag/mcap.h; always built), and ROS 1 bags through Debian's librosbag-storage
# (bag/ros1_bag.h), when the ROS 1 backend is built and librosbag-storage-dev is found. Depends on calib only: scenarios/import_bag.h turns a recording
# into a dataset.
set(bag_ros1 OFF)
if(RIGIDCAL_ROS_ENABLED)
  # Not through pkg-config: Debian 12's rosbag_storage.pc requires pluginlib.pc, which Debian's
  # pluginlib-dev does not install, so pkg-config refuses it. The library and its headers directly.
  find_library(RIGIDCAL_ROSBAG_STORAGE_LIBRARY rosbag_storage)
  find_library(RIGIDCAL_ROSLZ4_LIBRARY roslz4)
  find_library(RIGIDCAL_CONSOLE_BRIDGE_LIBRARY console_bridge)
  find_path(RIGIDCAL_ROSBAG_INCLUDE_DIR rosbag/bag.h)
  # rosbag/bag.h includes <pluginlib/class_loader.hpp>, which includes class_loader, rcpputils,
  # rcutils and ament_index_cpp headers (Debian's pluginlib is ROS 2's): Debian puts each under
  # include/<name>/<name>/.
  set(rosbag_header_dirs ${RIGIDCAL_ROSBAG_INCLUDE_DIR})
  set(rosbag_headers_found ${RIGIDCAL_ROSBAG_INCLUDE_DIR})
  foreach(header pluginlib/class_loader.hpp class_loader/multi_library_class_loader.hpp
                 rcpputils/shared_library.hpp rcutils/types.h ament_index_cpp/get_package_prefix.hpp)
    get_filename_component(package ${header} DIRECTORY)
    find_path(RIGIDCAL_${package}_INCLUDE_DIR ${header} PATH_SUFFIXES ${package})
    if(NOT RIGIDCAL_${package}_INCLUDE_DIR)
      set(rosbag_headers_found OFF)
    endif()
    list(APPEND rosbag_header_dirs ${RIGIDCAL_${package}_INCLUDE_DIR})
  endforeach()
  if(RIGIDCAL_ROSBAG_STORAGE_LIBRARY AND RIGIDCAL_ROSLZ4_LIBRARY AND RIGIDCAL_CONSOLE_BRIDGE_LIBRARY
     AND rosbag_headers_found)
    set(bag_ros1 ON)
    add_library(rigidcal_rosbag_storage INTERFACE)
    target_include_directories(rigidcal_rosbag_storage SYSTEM INTERFACE ${rosbag_header_dirs})
    target_link_libraries(rigidcal_rosbag_storage INTERFACE ${RIGIDCAL_ROSBAG_STORAGE_LIBRARY}
                          ${RIGIDCAL_ROSLZ4_LIBRARY} ${RIGIDCAL_CONSOLE_BRIDGE_LIBRARY} PkgConfig::ROS1)
    message(STATUS "rigidcal: the ROS 1 bag reader is on (${RIGIDCAL_ROSBAG_STORAGE_LIBRARY})")
  else()
    message(STATUS "rigidcal: the ROS 1 bag reader is off: librosbag_storage not found "
                   "or the headers it includes (librosbag-storage-dev, librcpputils-dev, "
                   "libament-index-cpp-dev; scripts/setup.sh installs them)")
  endif()
endif()
set(RIGIDCAL_BAG_ROS1 ${bag_ros1} PARENT_SCOPE)

# MCAP's chunk compressions: libzstd and liblz4 (their pkg-config files).
find_package(PkgConfig REQUIRED)
pkg_check_modules(RIGIDCAL_ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(RIGIDCAL_LZ4 REQUIRED IMPORTED_TARGET liblz4)
rigidcal_library(bag
  SOURCES recording.cc mcap.cc
  PUBLIC_DEPENDS rigidcal::calib
  PRIVATE_DEPENDS PkgConfig::RIGIDCAL_ZSTD PkgConfig::RIGIDCAL_LZ4)
if(bag_ros1)
  # A library of its own: ROS 1's generated message headers need C++17 (rig/ros/README.md).
  rigidcal_library(bag_ros1
    SOURCES ros1_bag.cc
    PUBLIC_DEPENDS rigidcal::calib rigidcal::bag  # a cycle of two static libraries, which CMake links
    PRIVATE_DEPENDS rigidcal_rosbag_storage PkgConfig::ROS1)
  set_target_properties(rigidcal_bag_ros1 PROPERTIES CXX_STANDARD 17)
  target_compile_definitions(rigidcal_bag PRIVATE RIGIDCAL_BAG_WITH_ROS1=1)
  target_link_libraries(rigidcal_bag PRIVATE rigidcal::bag_ros1)
endif()

if(RIGIDCAL_BUILD_TESTS)
  rigidcal_test(bag_recording_test
    SOURCES test/recording_test.cc
    DEPENDS rigidcal::bag
    LABELS unit)
  # On the fixtures scripts/mcap/write_fixture.mjs wrote with the MCAP reference writer.
  rigidcal_test(bag_mcap_test
    SOURCES test/mcap_test.cc
    DEPENDS rigidcal::bag
    LABELS unit)
  if(bag_ros1)
    rigidcal_test(bag_ros1_bag_test
      SOURCES test/ros1_bag_test.cc
      DEPENDS rigidcal::bag rigidcal_rosbag_storage PkgConfig::ROS1
      LABELS unit)
    set_target_properties(bag_ros1_bag_test PROPERTIES CXX_STANDARD 17)
  endif()
endif()
