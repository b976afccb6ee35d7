#include "vision/images.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <vector>

namespace rigidcal::vision {
namespace {

std::string SizeMismatch(const cv::Mat& image, const CameraIntrinsics& camera) {
  if (image.cols == camera.width && image.rows == camera.height) return "";
  std::ostringstream why;
  why << "the image is " << image.cols << " x " << image.rows << " pixels but camera.yaml ('"
      << camera.camera_name << "') says " << camera.width << " x " << camera.height;
  return why.str();
}

std::vector<uchar> ReadBytes(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::exists(file, error))
    throw ImageError(file, "the image file does not exist");
  if (!std::filesystem::is_regular_file(file, error)) {
    throw ImageError(file, "is not a regular file");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ImageError(file, "the image file cannot be opened for reading");
  std::vector<uchar> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw ImageError(file, "reading the image file failed");
  return bytes;
}

// The size a PNG declares in its IHDR chunk (bytes 16..23, big-endian), checked against the
// camera before anything is decoded: a corrupt or hostile header declaring 15000 x 15000 pixels is
// refused at once instead of after seconds of decoding and gigabytes of memory.
void CheckPngHeader(const std::filesystem::path& file, const std::vector<uchar>& bytes,
                    const CameraIntrinsics& camera) {
  static const uchar kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (bytes.size() < 24 || !std::equal(kSignature, kSignature + 8, bytes.begin()) ||
      !std::equal(bytes.begin() + 12, bytes.begin() + 16, "IHDR")) {
    throw ImageError(file, "cannot be decoded: it is not a PNG file (no PNG signature and header)");
  }
  const auto be32 = [&bytes](size_t at) {
    return (std::uint64_t{bytes[at]} << 24) | (std::uint64_t{bytes[at + 1]} << 16) |
           (std::uint64_t{bytes[at + 2]} << 8) | std::uint64_t{bytes[at + 3]};
  };
  const std::uint64_t width = be32(16), height = be32(20);
  if (width != static_cast<std::uint64_t>(camera.width) ||
      height != static_cast<std::uint64_t>(camera.height)) {
    std::ostringstream why;
    why << "the PNG declares " << width << " x " << height << " pixels but camera.yaml ('"
        << camera.camera_name << "') says " << camera.width << " x " << camera.height
        << " (not decoded)";
    throw ImageError(file, why.str());
  }
}

// Decodes the file as stored (IMREAD_UNCHANGED: no silent conversion of grey to colour or of
// 16-bit to 8-bit, so that the encoding can be checked), after its header matched the camera.
cv::Mat DecodeAsStored(const std::filesystem::path& file, const CameraIntrinsics& camera) {
  const std::vector<uchar> bytes = ReadBytes(file);
  if (bytes.empty()) throw ImageError(file, "the image file is empty");
  CheckPngHeader(file, bytes, camera);
  cv::Mat image;
  try {
    image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw ImageError(file, std::string("cannot be decoded as an image (OpenCV: ") + e.what() + ")");
  }
  if (image.empty()) throw ImageError(file, "cannot be decoded as an image (not a PNG?)");
  return image;
}

void WriteEncoded(const std::filesystem::path& file, const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) throw ImageError(file, "PNG encoding failed");
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw ImageError(file, "cannot be opened for writing");
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw ImageError(file, "writing the image file failed");
}

}  // namespace

ImageError::ImageError(const std::filesystem::path& file, const std::string& message)
    : std::runtime_error(file.string() + ": " + message), file_(file) {}

cv::Mat RgbFromOpenCvBgr(const cv::Mat& bgr) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

cv::Mat OpenCvBgrFromRgb(const cv::Mat& rgb) {
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

std::string EncodingName(int cv_type) {
  const int depth = CV_MAT_DEPTH(cv_type);
  const int channels = CV_MAT_CN(cv_type);
  std::string bits;
  switch (depth) {
    case CV_8U:
      bits = "8-bit";
      break;
    case CV_8S:
      bits = "8-bit signed";
      break;
    case CV_16U:
      bits = "16-bit";
      break;
    case CV_16S:
      bits = "16-bit signed";
      break;
    case CV_32S:
      bits = "32-bit integer";
      break;
    case CV_32F:
      bits = "32-bit float";
      break;
    case CV_64F:
      bits = "64-bit float";
      break;
    default:
      bits = "unknown-depth";
      break;
  }
  return bits + " " + std::to_string(channels) + "-channel";
}

std::string WhyColorImageInvalid(const cv::Mat& color_rgb8, const CameraIntrinsics& camera) {
  if (color_rgb8.empty()) return "the colour image is empty";
  if (color_rgb8.type() != CV_8UC3) {
    return "the colour image is " + EncodingName(color_rgb8.type()) +
           ", expected 8-bit 3-channel (rgb8)";
  }
  const std::string size = SizeMismatch(color_rgb8, camera);
  return size.empty() ? "" : "colour: " + size;
}

std::string WhyDepthImageInvalid(const cv::Mat& depth_mm, const CameraIntrinsics& camera) {
  if (depth_mm.empty()) return "the depth image is empty";
  if (depth_mm.type() != CV_16UC1) {
    return "the depth image is " + EncodingName(depth_mm.type()) +
           ", expected 16-bit 1-channel (16UC1, millimetres)";
  }
  const std::string size = SizeMismatch(depth_mm, camera);
  return size.empty() ? "" : "depth: " + size;
}

cv::Mat ReadColorPng(const std::filesystem::path& file, const CameraIntrinsics& camera) {
  const cv::Mat stored = DecodeAsStored(file, camera);
  if (stored.type() != CV_8UC3) {
    throw ImageError(file, "the colour image is " + EncodingName(stored.type()) +
                               ", expected 8-bit 3-channel (rgb8)");
  }
  const cv::Mat rgb = RgbFromOpenCvBgr(stored);
  const std::string why = WhyColorImageInvalid(rgb, camera);
  if (!why.empty()) throw ImageError(file, why);
  return rgb;
}

cv::Mat ReadDepthPng(const std::filesystem::path& file, const CameraIntrinsics& camera) {
  const cv::Mat depth_mm = DecodeAsStored(file, camera);
  const std::string why = WhyDepthImageInvalid(depth_mm, camera);
  if (!why.empty()) throw ImageError(file, why);
  return depth_mm;
}

RgbdImages ReadRgbdImages(const std::filesystem::path& color_png,
                          const std::filesystem::path& depth_png, const CameraIntrinsics& camera) {
  RgbdImages images;
  images.color_rgb8 = ReadColorPng(color_png, camera);
  images.depth_mm = ReadDepthPng(depth_png, camera);
  return images;
}

void WriteColorPng(const std::filesystem::path& file, const cv::Mat& color_rgb8) {
  if (color_rgb8.empty() || color_rgb8.type() != CV_8UC3) {
    throw std::invalid_argument(
        "WriteColorPng(" + file.string() + "): expected a CV_8UC3 rgb8 image, got " +
        (color_rgb8.empty() ? std::string("an empty one") : EncodingName(color_rgb8.type())));
  }
  WriteEncoded(file, OpenCvBgrFromRgb(color_rgb8));
}

void WriteDepthPng(const std::filesystem::path& file, const cv::Mat& depth_mm) {
  if (depth_mm.empty() || depth_mm.type() != CV_16UC1) {
    throw std::invalid_argument(
        "WriteDepthPng(" + file.string() + "): expected a CV_16UC1 image in mm, got " +
        (depth_mm.empty() ? std::string("an empty one") : EncodingName(depth_mm.type())));
  }
  WriteEncoded(file, depth_mm);
}

}  // namespace rigidcal::vision
