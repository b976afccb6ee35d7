#include "vision/images.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <opencv2/imgcodecs.hpp>

#include "vision/test/synthetic_rgbd.h"

namespace rigidcal::vision {
namespace {

namespace fs = std::filesystem;

class ImagesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("rigidcal_images_test_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    camera_ = testing::D435ColourCamera();
  }
  void TearDown() override { fs::remove_all(folder_); }

  // A colour image of the camera's size whose channels differ, so that a swap shows.
  cv::Mat ColourImage() const {
    cv::Mat rgb(camera_.height, camera_.width, CV_8UC3, cv::Scalar(10, 120, 230));
    rgb.at<cv::Vec3b>(5, 7) = cv::Vec3b(1, 2, 3);
    return rgb;
  }
  cv::Mat DepthImage() const {
    cv::Mat depth(camera_.height, camera_.width, CV_16UC1, cv::Scalar(350));
    depth.at<uint16_t>(3, 4) = 65535;
    depth.at<uint16_t>(4, 3) = 0;
    return depth;
  }
  void ExpectImageError(const std::function<void()>& read, const fs::path& file,
                        const std::string& fragment) {
    try {
      read();
      ADD_FAILURE() << "no ImageError for " << file;
    } catch (const ImageError& e) {
      EXPECT_EQ(e.file(), file);
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }

  fs::path folder_;
  CameraIntrinsics camera_;
};

TEST_F(ImagesTest, ColourRoundTripKeepsRgbOrder) {
  const fs::path file = folder_ / "color.png";
  WriteColorPng(file, ColourImage());
  const cv::Mat read = ReadColorPng(file, camera_);
  ASSERT_EQ(read.type(), CV_8UC3);
  EXPECT_EQ(read.at<cv::Vec3b>(0, 0), cv::Vec3b(10, 120, 230));
  EXPECT_EQ(read.at<cv::Vec3b>(5, 7), cv::Vec3b(1, 2, 3));
  // On disk it is an ordinary PNG: OpenCV's own reader sees BGR.
  EXPECT_EQ(cv::imread(file.string()).at<cv::Vec3b>(0, 0), cv::Vec3b(230, 120, 10));
}

TEST_F(ImagesTest, DepthRoundTripIsExactIn16Bit) {
  const fs::path file = folder_ / "depth.png";
  WriteDepthPng(file, DepthImage());
  const cv::Mat read = ReadDepthPng(file, camera_);
  ASSERT_EQ(read.type(), CV_16UC1);
  EXPECT_EQ(cv::norm(read, DepthImage(), cv::NORM_INF), 0.0);
}

TEST_F(ImagesTest, BgrAndRgbAreOneSwap) {
  const cv::Mat rgb = ColourImage();
  EXPECT_EQ(OpenCvBgrFromRgb(rgb).at<cv::Vec3b>(0, 0), cv::Vec3b(230, 120, 10));
  EXPECT_EQ(cv::norm(RgbFromOpenCvBgr(OpenCvBgrFromRgb(rgb)), rgb, cv::NORM_INF), 0.0);
}

TEST_F(ImagesTest, ReadsAFrame) {
  WriteColorPng(folder_ / "c.png", ColourImage());
  WriteDepthPng(folder_ / "d.png", DepthImage());
  const RgbdImages frame = ReadRgbdImages(folder_ / "c.png", folder_ / "d.png", camera_);
  EXPECT_EQ(frame.color_rgb8.size(), cv::Size(1280, 720));
  EXPECT_EQ(frame.depth_mm.at<uint16_t>(0, 0), 350);
}

TEST_F(ImagesTest, MissingFileIsNamed) {
  const fs::path file = folder_ / "nowhere.png";
  ExpectImageError([&] { ReadColorPng(file, camera_); }, file, "does not exist");
  ExpectImageError([&] { ReadDepthPng(file, camera_); }, file, "does not exist");
  WriteColorPng(folder_ / "c.png", ColourImage());
  ExpectImageError([&] { ReadRgbdImages(folder_ / "c.png", file, camera_); }, file,
                   "does not exist");
}

TEST_F(ImagesTest, UnreadableFileIsNamed) {
  const fs::path garbage = folder_ / "garbage.png";
  std::ofstream(garbage, std::ios::binary) << "\x89PNG this is not really a PNG file at all";
  ExpectImageError([&] { ReadColorPng(garbage, camera_); }, garbage, "cannot be decoded");
  ExpectImageError([&] { ReadDepthPng(garbage, camera_); }, garbage, "cannot be decoded");
  const fs::path empty = folder_ / "empty.png";
  std::ofstream(empty, std::ios::binary).close();
  ExpectImageError([&] { ReadColorPng(empty, camera_); }, empty, "empty");
  ExpectImageError([&] { ReadColorPng(folder_, camera_); }, folder_, "not a regular file");
}

TEST_F(ImagesTest, WrongSizeNamesBothSizes) {
  const fs::path colour = folder_ / "small_color.png", depth = folder_ / "small_depth.png";
  cv::Mat small_rgb(480, 640, CV_8UC3, cv::Scalar(1, 2, 3));
  WriteColorPng(colour, small_rgb);
  WriteDepthPng(depth, cv::Mat(480, 640, CV_16UC1, cv::Scalar(300)));
  ExpectImageError([&] { ReadColorPng(colour, camera_); }, colour, "640 x 480");
  ExpectImageError([&] { ReadColorPng(colour, camera_); }, colour, "1280 x 720");
  ExpectImageError([&] { ReadDepthPng(depth, camera_); }, depth, "camera.yaml");
}

TEST_F(ImagesTest, WrongEncodingIsNamed) {
  // Grey colour image, 16-bit colour, colour with alpha.
  const fs::path grey = folder_ / "grey.png";
  cv::imwrite(grey.string(), cv::Mat(camera_.height, camera_.width, CV_8UC1, cv::Scalar(100)));
  ExpectImageError([&] { ReadColorPng(grey, camera_); }, grey, "8-bit 1-channel");
  const fs::path deep = folder_ / "deep_colour.png";
  cv::imwrite(deep.string(), cv::Mat(camera_.height, camera_.width, CV_16UC3, cv::Scalar(1, 2, 3)));
  ExpectImageError([&] { ReadColorPng(deep, camera_); }, deep, "16-bit 3-channel");
  const fs::path alpha = folder_ / "alpha.png";
  cv::imwrite(alpha.string(),
              cv::Mat(camera_.height, camera_.width, CV_8UC4, cv::Scalar(1, 2, 3, 4)));
  ExpectImageError([&] { ReadColorPng(alpha, camera_); }, alpha, "8-bit 4-channel");
  // 8-bit depth (a depth image saved through an 8-bit viewer), colour saved as depth.
  const fs::path depth8 = folder_ / "depth8.png";
  cv::imwrite(depth8.string(), cv::Mat(camera_.height, camera_.width, CV_8UC1, cv::Scalar(35)));
  ExpectImageError([&] { ReadDepthPng(depth8, camera_); }, depth8, "8-bit 1-channel");
  ExpectImageError([&] { ReadDepthPng(depth8, camera_); }, depth8, "16UC1");
  const fs::path colour_as_depth = folder_ / "colour_as_depth.png";
  WriteColorPng(colour_as_depth, ColourImage());
  ExpectImageError([&] { ReadDepthPng(colour_as_depth, camera_); }, colour_as_depth,
                   "8-bit 3-channel");
}

TEST_F(ImagesTest, WritersRefuseTheWrongType) {
  EXPECT_THROW(WriteColorPng(folder_ / "x.png", DepthImage()), std::invalid_argument);
  EXPECT_THROW(WriteDepthPng(folder_ / "x.png", ColourImage()), std::invalid_argument);
  EXPECT_THROW(WriteColorPng(folder_ / "no_such_folder" / "x.png", ColourImage()), ImageError);
}

TEST_F(ImagesTest, InMemoryChecksNameTheProblem) {
  EXPECT_EQ(WhyColorImageInvalid(ColourImage(), camera_), "");
  EXPECT_EQ(WhyDepthImageInvalid(DepthImage(), camera_), "");
  EXPECT_NE(WhyColorImageInvalid(cv::Mat(), camera_).find("empty"), std::string::npos);
  EXPECT_NE(WhyDepthImageInvalid(cv::Mat(720, 1280, CV_32FC1), camera_).find("32-bit float"),
            std::string::npos);
}

}  // namespace
}  // namespace rigidcal::vision
