// The MCAP reader on fixtures written by the MCAP reference writer (@mcap/core, with @foxglove/cdr
// for the messages: scripts/mcap/write_fixture.mjs), chunked and uncompressed, zstd- and
// lz4-compressed: the values the script encodes, read back exactly.
#include "bag/mcap.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace rigidcal::bag {
namespace {

namespace fs = std::filesystem;

TopicSelection Selection() {
  TopicSelection selection;
  selection.poses = {"/PSM1/local/measured_cp", "/ECM/local/measured_cp",
                     "/PSM2/local/measured_cp"};
  selection.joints = {"/PSM1/measured_js"};
  selection.images = {"/camera/aligned_depth_to_color/image_raw"};
  selection.camera_infos = {"/camera/color/camera_info"};
  return selection;
}

class McapTest : public ::testing::TestWithParam<std::string> {};

TEST_P(McapTest, ReadsWhatTheReferenceWriterWrote) {
  const fs::path file = fs::path("bag/test/data") / ("recording_" + GetParam() + ".mcap");
  const std::unique_ptr<BagReader> reader = OpenBags({file});  // by its magic
  Recording recording = reader->Read(Selection());
  EXPECT_EQ(recording.topic_types["/PSM1/local/measured_cp"], "geometry_msgs/msg/PoseStamped");
  EXPECT_EQ(recording.topic_types["/ECM/local/measured_cp"], "geometry_msgs/msg/TransformStamped");
  const auto& psm1 = recording.poses["/PSM1/local/measured_cp"];
  ASSERT_EQ(psm1.size(), 20u);
  EXPECT_EQ(recording.zero_stamps["/PSM1/local/measured_cp"], 1);
  for (int i = 0; i < 20; ++i) {
    const StampedPose& p = psm1[static_cast<size_t>(i)];
    EXPECT_NEAR(p.stamp_s, 100 + 0.01 * i, 1e-9);
    EXPECT_NEAR(p.receipt_s, 100.001 + 0.01 * i, 1e-9);  // log_time
    EXPECT_DOUBLE_EQ(p.X.translation().x(), 0.001 * i);
    EXPECT_NEAR((p.X.linear() * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 0,
                1e-12);
  }
  const auto& ecm = recording.poses["/ECM/local/measured_cp"];
  ASSERT_EQ(ecm.size(), 20u);
  EXPECT_DOUBLE_EQ(ecm[5].X.translation().z(), 0.205);
  EXPECT_EQ(recording.poses.count("/PSM2/local/measured_cp"), 0u);  // not recorded
  const auto& joints = recording.joints["/PSM1/measured_js"];
  ASSERT_EQ(joints.size(), 20u);
  EXPECT_EQ(joints[3].position.size(), 3);
  EXPECT_DOUBLE_EQ(joints[3].position[2], 3.05);
  const auto& infos = recording.camera_infos["/camera/color/camera_info"];
  ASSERT_EQ(infos.size(), 2u);
  EXPECT_EQ(infos[0].intrinsics.width, 1280);
  EXPECT_EQ(infos[0].intrinsics.fx, 920);
  EXPECT_EQ(infos[0].intrinsics.cy, 360);
  EXPECT_EQ(infos[0].intrinsics.camera_name, "camera_color_optical_frame");
  // R and P as written (scripts/mcap/write_fixture.mjs): a stereo eye's rectification.
  EXPECT_EQ(infos[0].R, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
  EXPECT_EQ(infos[0].P, (std::array<double, 12>{920, 0, 640, 0, 0, 920, 360, 0, 0, 0, 1, 0}));
  std::vector<StampedImage>& depth = recording.images["/camera/aligned_depth_to_color/image_raw"];
  ASSERT_EQ(depth.size(), 20u);
  EXPECT_EQ(depth[7].width, 2);
  EXPECT_EQ(depth[7].encoding, "16UC1");
  EXPECT_TRUE(depth[7].data.empty());
  reader->FetchImages("/camera/aligned_depth_to_color/image_raw", {&depth[7], &depth[19]});
  EXPECT_EQ(DepthMmOf(depth[7], "/d"), (std::vector<std::uint16_t>{1007, 0}));
  EXPECT_EQ(DepthMmOf(depth[19], "/d"), (std::vector<std::uint16_t>{1019, 0}));
}

INSTANTIATE_TEST_SUITE_P(EveryChunkCompression, McapTest, ::testing::Values("none", "zstd", "lz4"));

TEST(Mcap, RefusesATruncatedFileNamingIt) {
  const fs::path source = "bag/test/data/recording_zstd.mcap";
  const fs::path file = fs::temp_directory_path() / "rigidcal_truncated.mcap";
  fs::copy_file(source, file, fs::copy_options::overwrite_existing);
  fs::resize_file(file, fs::file_size(source) / 2);
  try {
    OpenBags({file})->Read(Selection());
    FAIL();
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  fs::remove(file);
}

TEST(Mcap, RefusesATopicOfAnotherTypeNamingIt) {
  TopicSelection selection;
  selection.joints = {"/ECM/local/measured_cp"};
  try {
    OpenBags({"bag/test/data/recording_lz4.mcap"})->Read(selection);
    FAIL();
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "/ECM/local/measured_cp: messages of type geometry_msgs/msg/TransformStamped"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rigidcal::bag
