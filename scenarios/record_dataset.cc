#include "scenarios/record_dataset.h"

#include <cstdint>
#include <cstdio>
#include <opencv2/core.hpp>

#include "vision/images.h"

namespace rigidcal::scenarios {

dataset::Dataset DatasetOfRecord(const rig::TouchingRecord& record, const DatasetHeader& header,
                                 const std::filesystem::path& image_dir) {
  dataset::Dataset dataset;
  dataset.arms = header.arms;
  dataset.board = header.board;
  dataset.X_KA = header.X_KA;
  dataset.ecm_endoscope = header.ecm_endoscope;
  dataset.camera_file = "camera.yaml";
  dataset.camera = header.camera;
  dataset.camera_right = header.camera_right;
  if (header.camera_right) dataset.camera_right_file = "camera_right.yaml";
  dataset.provenance = header.provenance;
  for (const rig::RecordedTouch& touch : record.touches) {
    dataset::Touch row;
    row.arm = touch.arm;
    row.dot = touch.target.dot;
    row.X_BTip = touch.measured_cp.X_BTip;
    dataset.touches.push_back(row);
  }
  if (!image_dir.empty()) std::filesystem::create_directories(image_dir / "images");
  for (const rig::RecordedCapture& capture : record.captures) {
    dataset::Capture row;
    row.id = capture.id;
    row.X_BkK = capture.ecm_measured_cp.X_BTip;
    if (!image_dir.empty() && header.camera_right) {
      row.color_file = ImageName("color", capture.id);
      row.right_file = ImageName("right", capture.id);
      WriteStereoFrame(capture.frame, image_dir / row.color_file, image_dir / row.right_file);
    } else if (!image_dir.empty()) {
      row.color_file = ImageName("color", capture.id);
      row.depth_file = ImageName("depth", capture.id);
      WriteRgbdFrame(capture.frame, image_dir / row.color_file, image_dir / row.depth_file);
    }
    dataset.captures.push_back(row);
  }
  return dataset;
}

void AddCharucoSession(const CharucoTarget& target, const std::vector<CharucoFrame>& session,
                       const std::filesystem::path& image_dir, dataset::Dataset* dataset) {
  if (session.empty()) return;
  dataset->charuco_target = target;
  std::filesystem::create_directories(image_dir / "images");
  for (size_t j = 0; j < session.size(); ++j) {
    dataset::CharucoCapture row;
    row.id = static_cast<int>(j);
    row.X_BkK = session[j].X_BkK;
    row.color_file = ImageName("charuco", row.id);
    WriteColorFrame(session[j].frame, image_dir / row.color_file);
    dataset->charuco_captures.push_back(row);
  }
}

std::string ImageName(std::string_view kind, int id) {
  char number[16];
  std::snprintf(number, sizeof number, "%03d", id);
  return "images/" + std::string(kind) + "_" + number + ".png";
}

vision::RgbdImages ImagesOf(const rig::RgbdFrame& frame) {
  const int W = frame.camera.width, H = frame.camera.height;
  const size_t pixels = W > 0 && H > 0 ? static_cast<size_t>(W) * static_cast<size_t>(H) : 0;
  vision::RgbdImages images;
  if (pixels == 0) return images;
  // cv::Mat's view constructor takes a non-const pointer; the views are only read.
  if (frame.rgb.size() == 3 * pixels) {
    images.color_rgb8 = cv::Mat(H, W, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  }
  if (frame.depth_mm.size() == pixels) {
    images.depth_mm = cv::Mat(H, W, CV_16UC1, const_cast<std::uint16_t*>(frame.depth_mm.data()));
  }
  if (!frame.depth_m.empty()) {
    // A metric depth of the wrong size is kept as a 1-row image, so that the finders name it.
    images.depth_m = frame.depth_m.size() == pixels
                         ? cv::Mat(H, W, CV_32FC1, const_cast<float*>(frame.depth_m.data()))
                         : cv::Mat(1, static_cast<int>(frame.depth_m.size()), CV_32FC1,
                                   const_cast<float*>(frame.depth_m.data()));
  }
  return images;
}

void WriteRgbdFrame(const rig::RgbdFrame& frame, const std::filesystem::path& color_file,
                    const std::filesystem::path& depth_file) {
  const vision::RgbdImages images = ImagesOf(frame);
  vision::WriteColorPng(color_file, images.color_rgb8);
  vision::WriteDepthPng(depth_file, images.depth_mm);
}

cv::Mat RightEyeOf(const rig::RgbdFrame& frame) {
  const int W = frame.camera.width, H = frame.camera.height;
  const size_t bytes = W > 0 && H > 0 ? static_cast<size_t>(W) * static_cast<size_t>(H) * 3 : 0;
  if (bytes == 0 || frame.right_rgb.size() != bytes) return {};
  // cv::Mat's view constructor takes a non-const pointer; the view is only read.
  return cv::Mat(H, W, CV_8UC3, const_cast<std::uint8_t*>(frame.right_rgb.data()));
}

void WriteStereoFrame(const rig::RgbdFrame& frame, const std::filesystem::path& left_file,
                      const std::filesystem::path& right_file) {
  vision::WriteColorPng(left_file, ImagesOf(frame).color_rgb8);
  // A frame without its right eye gives an empty image, which the writer names.
  vision::WriteColorPng(right_file, RightEyeOf(frame));
}

void WriteColorFrame(const rig::RgbdFrame& frame, const std::filesystem::path& color_file) {
  vision::WriteColorPng(color_file, ImagesOf(frame).color_rgb8);
}

}  // namespace rigidcal::scenarios
