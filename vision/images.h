#pragma once
// RGB-D frames as the RealSense ROS driver publishes them (../shared/facts.md): colour as rgb8, and
// depth aligned to the colour image as 16UC1 in millimetres with 0 meaning "no data". On disk both
// are PNG files (8-bit RGB colour, 16-bit grey depth). OpenCV's image I/O works in BGR order: the
// conversion to and from rgb8 happens in RgbFromOpenCvBgr / OpenCvBgrFromRgb and nowhere else.

#include <filesystem>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

#include "calib/camera_model.h"

namespace rigidcal::vision {

/// One capture of the RGB-D camera. Both images have the colour camera's size; pixel (u, v) of the
/// depth image is pixel (u, v) of the colour image (depth aligned to colour).
struct RgbdImages {
  cv::Mat color_rgb8;  ///< CV_8UC3, channels in R, G, B order.
  cv::Mat depth_mm;    ///< CV_16UC1, depth along the optical axis in millimetres, 0 = no data.
  /// CV_32FC1, the same depth in metres before the stream's millimetre rounding, where the source
  /// has it (the simulator's in-memory frames); empty otherwise. The object finders prefer it.
  cv::Mat depth_m;
};

/// A colour or depth image file that is missing, unreadable, undecodable, of the wrong encoding or
/// size. `what()` reads "FILE: MESSAGE".
class ImageError : public std::runtime_error {
 public:
  ImageError(const std::filesystem::path& file, const std::string& message);
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

/// The one conversion between OpenCV's BGR channel order (imread, imwrite, imdecode) and rgb8.
/// Both take and return CV_8UC3; they are the same swap, named for the direction at the call site.
cv::Mat RgbFromOpenCvBgr(const cv::Mat& bgr);
cv::Mat OpenCvBgrFromRgb(const cv::Mat& rgb);

/// Why `color_rgb8` is not a colour image of `camera` (not CV_8UC3, or not width x height), or
/// empty. Names the encoding found ("8-bit 1-channel") and the sizes.
std::string WhyColorImageInvalid(const cv::Mat& color_rgb8, const CameraIntrinsics& camera);

/// Why `depth_mm` is not an aligned depth image of `camera` (not CV_16UC1, or not width x height),
/// or empty.
std::string WhyDepthImageInvalid(const cv::Mat& depth_mm, const CameraIntrinsics& camera);

/// OpenCV's type of an image in words, e.g. "8-bit 3-channel", "16-bit 1-channel".
std::string EncodingName(int cv_type);

/// Reads a colour PNG (8-bit, 3 channels; stored BGR by OpenCV, returned rgb8) and checks it against
/// camera.yaml's size. Throws ImageError naming the file when it does not exist, cannot be read or
/// decoded, is not 8-bit 3-channel (grey, 16-bit or with alpha are refused: the driver's colour
/// stream is rgb8) or has another size than the camera's.
cv::Mat ReadColorPng(const std::filesystem::path& file, const CameraIntrinsics& camera);

/// Reads a depth PNG (16-bit, 1 channel, millimetres) and checks it against camera.yaml's size.
/// Throws ImageError as ReadColorPng does (an 8-bit depth image is refused: it cannot hold mm).
cv::Mat ReadDepthPng(const std::filesystem::path& file, const CameraIntrinsics& camera);

/// Both images of a capture; see ReadColorPng and ReadDepthPng.
RgbdImages ReadRgbdImages(const std::filesystem::path& color_png,
                          const std::filesystem::path& depth_png, const CameraIntrinsics& camera);

/// Writes `color_rgb8` (CV_8UC3, RGB order) as a PNG, whatever the file's extension. Throws
/// std::invalid_argument for another type, ImageError when the file cannot be written.
void WriteColorPng(const std::filesystem::path& file, const cv::Mat& color_rgb8);

/// Writes `depth_mm` (CV_16UC1, millimetres) as a 16-bit PNG. Throws as WriteColorPng does.
void WriteDepthPng(const std::filesystem::path& file, const cv::Mat& depth_mm);

}  // namespace rigidcal::vision
