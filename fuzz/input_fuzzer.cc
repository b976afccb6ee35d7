// libFuzzer targets for the rest of rigidcal's outside input (dataset_file_fuzzer.cc has the
// dataset's own files): the fuzzer's bytes are written to a file of this process and the reader a
// user's file goes through runs on it. RIGIDCAL_FUZZ_INPUT picks the reader:
//   cell_yaml    sim::LoadSimulationConfig   (models/*.yaml, `--config` of simulate, bench, ...)
//   sweep_yaml   sweep::LoadSweepConfig      (examples/sweeps/*.yaml)
//   record_yaml  LoadRecordConfig            (rig/ros/record.yaml: record's and import's --config)
//   color_png    vision::ReadColorPng        (a capture's colour image, 16 x 12 camera)
//   depth_png    vision::ReadDepthPng        (its depth image)
//   dvrk_json    PatchDvrkConfiguration      (the dVRK system / console file `export --system` reads,
//                                             both versions and both setups)
//   mcap         bag::OpenBags + Read + FetchImages (`rigidcal import`'s MCAP reader; the ROS 1
//                                             bag reader is ROS's own librosbag_storage, not fuzzed)
// Refusing the input (any exception: the program's exit 2 with the message) is the reader's job; a
// crash, a sanitizer report, a hang or a leak is a bug. The file is removed after each input, so a
// run leaves nothing behind. Built with clang: -DRIGIDCAL_FUZZ=ON (fuzz/CMakeLists.txt).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#ifdef RIGIDCAL_FUZZ_CELL_YAML
#include "sim/config.h"
#endif
#ifdef RIGIDCAL_FUZZ_SWEEP_YAML
#include "sweep/sweep_config.h"
#endif
#ifdef RIGIDCAL_FUZZ_RECORD_YAML
#include "rig/ros/record_config.h"
#endif
#ifdef RIGIDCAL_FUZZ_PNG
#include "vision/images.h"
#endif
#ifdef RIGIDCAL_FUZZ_DVRK_JSON
#include "scenarios/dvrk_config.h"
#endif
#ifdef RIGIDCAL_FUZZ_MCAP
#include "bag/recording.h"
#endif

namespace {

namespace fs = std::filesystem;

// The file of this process that each input is written to (its name ends as the reader expects).
const fs::path& InputFile() {
  static const fs::path file =
      fs::temp_directory_path() /
      ("rigidcal-fuzz-" + std::to_string(::getpid()) + "-" + RIGIDCAL_FUZZ_INPUT_NAME);
  return file;
}

void Read(const fs::path& file, const std::uint8_t* data, std::size_t size) {
#if defined(RIGIDCAL_FUZZ_CELL_YAML)
  rigidcal::sim::LoadSimulationConfig(file);
#elif defined(RIGIDCAL_FUZZ_SWEEP_YAML)
  rigidcal::sweep::LoadSweepConfig(file);
#elif defined(RIGIDCAL_FUZZ_RECORD_YAML)
  rigidcal::rig::ros_backend::LoadRecordConfig(file);
#elif defined(RIGIDCAL_FUZZ_PNG)
  rigidcal::CameraIntrinsics camera;
  camera.width = 16;
  camera.height = 12;
  camera.fx = camera.fy = 20;
  camera.cx = 8;
  camera.cy = 6;
  if (std::string(RIGIDCAL_FUZZ_INPUT_NAME) == "color.png") {
    rigidcal::vision::ReadColorPng(file, camera);
  } else {
    rigidcal::vision::ReadDepthPng(file, camera);
  }
#elif defined(RIGIDCAL_FUZZ_DVRK_JSON)
  namespace sc = rigidcal::scenarios;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  const std::vector<sc::DvrkArmFrame> frames = {{"PSM1", X}, {"PSM2", X}, {"ECM", X}};
  for (const sc::DvrkVersion version : {sc::DvrkVersion::k2_4, sc::DvrkVersion::k2_3}) {
    for (const sc::DvrkSetup setup : {sc::DvrkSetup::kSujFixed, sc::DvrkSetup::kFixedTransforms}) {
      sc::DvrkPatchOptions options;
      options.version = version;
      options.setup = setup;
      options.replace_suj = true;
      try {
        sc::PatchDvrkConfiguration(text, file, frames, options);
      } catch (const std::exception&) {
      }
    }
  }
#elif defined(RIGIDCAL_FUZZ_MCAP)
  namespace bag = rigidcal::bag;
  // MCAP files only: OpenBags hands a "#ROSBAG V2.0" file to librosbag_storage, ROS's own reader,
  // which this target does not fuzz (the fuzzer reached it by mutating the magic, and ROS's reader
  // overflowed a heap buffer in a memcpy on one such bag, in a run that did not reproduce alone).
  if (size < 8 || std::memcmp(data, "\x89MCAP0\r\n", 8) != 0) return;
  const std::unique_ptr<bag::BagReader> reader = bag::OpenBags({file});
  bag::TopicSelection selection;
  // The topics of the import's default configuration (rig/ros/record.yaml) and of the fixtures.
  for (const char* arm : {"PSM1", "PSM2", "ECM"}) {
    selection.poses.push_back(std::string("/") + arm + "/local/measured_cp");
    selection.joints.push_back(std::string("/") + arm + "/measured_js");
  }
  selection.joints.push_back("/ECM/move_jp");
  selection.images = {"/camera/color/image_raw", "/camera/aligned_depth_to_color/image_raw"};
  selection.camera_infos = {"/camera/color/camera_info"};
  bag::Recording recording = reader->Read(selection);
  for (auto& [topic, images] : recording.images) {
    std::vector<bag::StampedImage*> all;
    for (bag::StampedImage& image : images) all.push_back(&image);
    reader->FetchImages(topic, all);
    for (const bag::StampedImage& image : images) {
      try {
        if (topic.find("depth") != std::string::npos) {
          bag::DepthMmOf(image, topic);
        } else {
          bag::Rgb8Of(image, topic);
        }
      } catch (const std::exception&) {
      }
    }
  }
#else
#error "RIGIDCAL_FUZZ_INPUT names no reader"
#endif
  (void)data;
  (void)size;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path& file = InputFile();
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    Read(file, data, size);
  } catch (const std::exception&) {
    // Refused: what the program reports with exit 2.
  }
  std::error_code ignored;
  fs::remove(file, ignored);
  return 0;
}
