// The ROS 1 bag reader on bags written here by librosbag-storage (rosbag::Bag, the library
// `rosbag record` writes with), uncompressed and lz4-compressed, one file and split in two.
#include "bag/ros1_bag.h"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>

#include <filesystem>

namespace rigidcal::bag {
namespace {

namespace fs = std::filesystem;

geometry_msgs::PoseStamped Pose(double stamp_s, double x) {
  geometry_msgs::PoseStamped msg;
  msg.header.stamp = ros::Time(stamp_s);
  msg.pose.position.x = x;
  msg.pose.position.y = 0.02;
  msg.pose.position.z = -0.1;
  msg.pose.orientation.x = std::sqrt(0.5);
  msg.pose.orientation.w = std::sqrt(0.5);
  return msg;
}

sensor_msgs::Image Depth(double stamp_s) {
  sensor_msgs::Image msg;
  msg.header.stamp = ros::Time(stamp_s);
  msg.width = 2;
  msg.height = 1;
  msg.encoding = "16UC1";
  msg.step = 4;
  msg.data = {0xe8, 0x03, 0x00, 0x00};  // 1000 mm, then no data
  return msg;
}

class Ros1BagTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rigidcal_ros1_bag_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Two bags of one recording: the second continues the first (as --split writes them).
  std::vector<fs::path> WriteRecording(rosbag::compression::CompressionType compression) {
    std::vector<fs::path> files = {dir_ / "cell_0.bag", dir_ / "cell_1.bag"};
    for (int part = 0; part < 2; ++part) {
      rosbag::Bag bag(files[part].string(), rosbag::bagmode::Write);
      bag.setCompression(compression);
      for (int i = 0; i < 5; ++i) {
        const double t = 100 + part * 5 + i;
        bag.write("/PSM1/local/measured_cp", ros::Time(t + 0.001), Pose(t, 0.001 * (part * 5 + i)));
        geometry_msgs::TransformStamped transform;
        transform.header.stamp = ros::Time(t);
        transform.transform.rotation.w = 1;
        transform.transform.translation.z = 0.2;
        bag.write("/ECM/local/measured_cp", ros::Time(t + 0.001), transform);
        sensor_msgs::JointState joints;
        joints.header.stamp = ros::Time(t);
        joints.position = {0.1, -0.2, 0.05 + i};
        bag.write("/PSM1/measured_js", ros::Time(t + 0.001), joints);
        bag.write("/camera/aligned_depth_to_color/image_raw", ros::Time(t + 0.01), Depth(t));
      }
      sensor_msgs::CameraInfo info;
      info.header.stamp = ros::Time(100.5 + part);
      info.header.frame_id = "camera_color_optical_frame";
      info.width = 1280;
      info.height = 720;
      info.K = {920, 0, 640, 0, 920, 360, 0, 0, 1};
      info.D = {0, 0, 0, 0, 0};
      info.distortion_model = "plumb_bob";
      info.R = {1, 0, 0, 0, 0.6, -0.8, 0, 0.8, 0.6};
      info.P = {900, 0, 630, -3.87, 0, 900, 350, 0, 0, 0, 1, 0};
      bag.write("/camera/color/camera_info", ros::Time(100.5 + part), info);
      // CRTK's invalid reading: stamped 0, counted and dropped.
      bag.write("/PSM1/local/measured_cp", ros::Time(200), Pose(0, 9));
    }
    return files;
  }

  fs::path dir_;
};

TopicSelection Selection() {
  TopicSelection selection;
  selection.poses = {"/PSM1/local/measured_cp", "/ECM/local/measured_cp",
                     "/PSM2/local/measured_cp"};
  selection.joints = {"/PSM1/measured_js"};
  selection.images = {"/camera/aligned_depth_to_color/image_raw"};
  selection.camera_infos = {"/camera/color/camera_info"};
  return selection;
}

TEST_F(Ros1BagTest, ReadsEveryTypeFromSplitCompressedBagsInStampOrder) {
  for (auto compression :
       {rosbag::compression::Uncompressed, rosbag::compression::LZ4, rosbag::compression::BZ2}) {
    const std::vector<fs::path> files = WriteRecording(compression);
    const std::unique_ptr<BagReader> reader = OpenBags(files);
    Recording recording = reader->Read(Selection());
    ASSERT_EQ(recording.poses["/PSM1/local/measured_cp"].size(), 10u);
    const StampedPose& p = recording.poses["/PSM1/local/measured_cp"][7];
    EXPECT_DOUBLE_EQ(p.stamp_s, 107);
    EXPECT_NEAR(p.receipt_s, 107.001, 1e-9);
    EXPECT_DOUBLE_EQ(p.X.translation().x(), 0.007);
    // The quaternion (x, y, z, w) = (sqrt(1/2), 0, 0, sqrt(1/2)): 90 degrees about x.
    EXPECT_NEAR((p.X.linear() * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 0,
                1e-12);
    EXPECT_EQ(recording.zero_stamps["/PSM1/local/measured_cp"], 2);
    ASSERT_EQ(recording.poses["/ECM/local/measured_cp"].size(), 10u);  // TransformStamped
    EXPECT_DOUBLE_EQ(recording.poses["/ECM/local/measured_cp"][3].X.translation().z(), 0.2);
    EXPECT_EQ(recording.poses.count("/PSM2/local/measured_cp"), 0u);  // not in the bag: left out
    ASSERT_EQ(recording.joints["/PSM1/measured_js"].size(), 10u);
    EXPECT_DOUBLE_EQ(recording.joints["/PSM1/measured_js"][2].position[2], 2.05);
    ASSERT_EQ(recording.camera_infos["/camera/color/camera_info"].size(), 2u);
    EXPECT_EQ(recording.camera_infos["/camera/color/camera_info"][0].intrinsics.fx, 920);
    // R and P row-major, as the message holds them (a stereo eye's rectification).
    EXPECT_EQ(recording.camera_infos["/camera/color/camera_info"][0].R,
              (std::array<double, 9>{1, 0, 0, 0, 0.6, -0.8, 0, 0.8, 0.6}));
    EXPECT_EQ(recording.camera_infos["/camera/color/camera_info"][0].P,
              (std::array<double, 12>{900, 0, 630, -3.87, 0, 900, 350, 0, 0, 0, 1, 0}));
    EXPECT_EQ(recording.topic_types["/ECM/local/measured_cp"], "geometry_msgs/TransformStamped");
    // Images: headers first, the payloads of the chosen ones on request.
    std::vector<StampedImage>& images =
        recording.images["/camera/aligned_depth_to_color/image_raw"];
    ASSERT_EQ(images.size(), 10u);
    EXPECT_TRUE(images[8].data.empty());
    reader->FetchImages("/camera/aligned_depth_to_color/image_raw", {&images[8], &images[2]});
    EXPECT_EQ(DepthMmOf(images[8], "/d"), (std::vector<std::uint16_t>{1000, 0}));
    EXPECT_EQ(images[2].data.size(), 4u);
    EXPECT_TRUE(images[3].data.empty());
  }
}

TEST_F(Ros1BagTest, RefusesATopicOfAnotherTypeNamingIt) {
  const std::vector<fs::path> files = WriteRecording(rosbag::compression::Uncompressed);
  TopicSelection selection;
  selection.joints = {"/PSM1/local/measured_cp"};
  try {
    OpenBags(files)->Read(selection);
    FAIL();
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "/PSM1/local/measured_cp: messages of type geometry_msgs/PoseStamped"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(Ros1BagTest, RefusesATruncatedBagNamingTheFile) {
  const std::vector<fs::path> files = WriteRecording(rosbag::compression::Uncompressed);
  fs::resize_file(files[0], 200);
  try {
    OpenBags({files[0]})->Read(Selection());
    FAIL();
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find(files[0].string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rigidcal::bag
