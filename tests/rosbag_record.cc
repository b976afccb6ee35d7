// `rosbag record` for the bag-import test (tests/ros_bag_import.sh). Debian 12 packages rosbag's
// recorder as a library (librosbag: rosbag::Recorder, the class `rosbag record` runs) and its
// Python front end (python3-rosbag), but not the small `record` executable the front end
// starts (upstream tools/rosbag/src/record.cpp, which only parses options into RecorderOptions
// and calls Recorder::run). This is that executable, cut to the options the test uses:
//   rosbag_record -O FILE [--lz4 | --bz2] TOPIC...
// Ctrl-C (SIGINT) stops it and closes the bag, as it does `rosbag record`.
#include <ros/ros.h>
#include <rosbag/recorder.h>

#include <iostream>
#include <string>

int main(int argc, char** argv) {
  ros::init(argc, argv, "record", ros::init_options::AnonymousName);
  rosbag::RecorderOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-O" && i + 1 < argc) {
      options.prefix = argv[++i];
      options.append_date = false;
    } else if (arg == "--lz4") {
      options.compression = rosbag::compression::LZ4;
    } else if (arg == "--bz2") {
      options.compression = rosbag::compression::BZ2;
    } else if (!arg.empty() && arg[0] == '-') {
      std::cerr << "rosbag_record: unknown option " << arg << "\n";
      return 2;
    } else {
      options.topics.push_back(arg);
    }
  }
  if (options.prefix.empty() || options.topics.empty()) {
    std::cerr << "usage: rosbag_record -O FILE [--lz4 | --bz2] TOPIC...\n";
    return 2;
  }
  rosbag::Recorder recorder(options);
  return recorder.run();
}
