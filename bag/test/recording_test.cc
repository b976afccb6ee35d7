#include "bag/recording.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace rigidcal::bag {
namespace {

StampedImage Image(const std::string& encoding, int width, int height, int bytes_per_pixel,
                   int padding = 0) {
  StampedImage image;
  image.encoding = encoding;
  image.width = width;
  image.height = height;
  image.step = static_cast<std::uint32_t>(width * bytes_per_pixel + padding);
  image.data.resize(static_cast<size_t>(image.step) * height);
  for (size_t i = 0; i < image.data.size(); ++i) image.data[i] = static_cast<std::uint8_t>(i % 251);
  return image;
}

TEST(Rgb8Of, CopiesRgbAndSwapsBgrAcrossAPaddedStep) {
  StampedImage rgb = Image("rgb8", 3, 2, 3, /*padding=*/2);
  const std::vector<std::uint8_t> out = Rgb8Of(rgb, "/c");
  ASSERT_EQ(out.size(), 18u);
  EXPECT_EQ(out[9], rgb.data[rgb.step]);  // row 1 starts after the padding
  rgb.encoding = "bgr8";
  const std::vector<std::uint8_t> swapped = Rgb8Of(rgb, "/c");
  EXPECT_EQ(swapped[0], rgb.data[2]);
  EXPECT_EQ(swapped[2], rgb.data[0]);
}

TEST(Rgb8Of, RefusesAnotherEncodingOrAShortBufferNamingTheTopic) {
  StampedImage image = Image("mono8", 2, 2, 1);
  try {
    Rgb8Of(image, "/camera/color/image_raw");
    FAIL();
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find("/camera/color/image_raw"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mono8"), std::string::npos) << e.what();
  }
  image = Image("rgb8", 2, 2, 3);
  image.data.pop_back();
  EXPECT_THROW(Rgb8Of(image, "/c"), BagError);
}

TEST(DepthMmOf, ReadsEitherEndianness) {
  StampedImage depth = Image("16UC1", 1, 1, 2);
  depth.data = {0x01, 0x02};
  depth.is_bigendian = false;
  EXPECT_EQ(DepthMmOf(depth, "/d")[0], 0x0201);
  depth.is_bigendian = true;
  EXPECT_EQ(DepthMmOf(depth, "/d")[0], 0x0102);
  depth.encoding = "32FC1";
  EXPECT_THROW(DepthMmOf(depth, "/d"), BagError);
}

TEST(IntrinsicsOfCameraInfo, ConvertsKAndTreatsAllZeroDAsNone) {
  const double K[9] = {920, 0, 640, 0, 921, 360, 0, 0, 1};
  const CameraIntrinsics camera = IntrinsicsOfCameraInfo(
      "/info", "camera_color_optical_frame", 1280, 720, K, "plumb_bob", {0, 0, 0, 0, 0});
  EXPECT_EQ(camera.fx, 920);
  EXPECT_EQ(camera.fy, 921);
  EXPECT_EQ(camera.cx, 640);
  EXPECT_EQ(camera.cy, 360);
  EXPECT_TRUE(camera.distortion.empty());
  const double skewed[9] = {920, 1, 640, 0, 921, 360, 0, 0, 1};
  EXPECT_THROW(IntrinsicsOfCameraInfo("/info", "", 1280, 720, skewed, "plumb_bob", {}), BagError);
  EXPECT_THROW(IntrinsicsOfCameraInfo("/info", "", 1280, 720, K, "equidistant", {}), BagError);
}

TEST(OpenBags, RefusesWhatIsNotABagNamingTheFile) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "rigidcal_not_a_bag.txt";
  std::ofstream(file) << "hello";
  try {
    OpenBags({file});
    FAIL();
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
  EXPECT_THROW(OpenBags({file}), BagError);  // missing
  EXPECT_THROW(OpenBags({}), BagError);
}

}  // namespace
}  // namespace rigidcal::bag
