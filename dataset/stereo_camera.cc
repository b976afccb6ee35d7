#include "dataset/stereo_camera.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "dataset/dataset.h"
#include "dataset/files.h"
#include "dataset/yaml_io.h"

namespace rigidcal::dataset {
namespace {

std::string Number(double value) { return YamlNumber(value); }

}  // namespace

StereoRight StereoRightOf(const RectifiedStereo& pair) {
  StereoRight right;
  right.camera = pair.left;
  right.camera.camera_name = "right";
  right.camera.cx = pair.right_cx_px;
  right.baseline_m = pair.baseline_m;
  return right;
}

StereoRight ReadStereoRightYaml(const std::filesystem::path& file, const CameraIntrinsics& left) {
  StereoRight right;
  right.camera = ReadCameraYaml(file);
  const YAML::Node root = LoadYamlFile(file);
  const YamlContext context{file, ""};
  const YAML::Node matrix = Require(root, "projection_matrix", context);
  const YamlContext data_context = context.Child("projection_matrix.data");
  const YAML::Node data = Require(matrix, "data", context.Child("projection_matrix"));
  const std::vector<double> P = ReadNumbers(data, data_context);
  if (P.size() != 12) data_context.Fail(data, "needs 12 values (3 x 4, row-major)");
  for (double v : P) {
    if (!std::isfinite(v)) data_context.Fail(data, "has a value that is not finite");
  }
  if (P[1] != 0 || P[4] != 0 || P[8] != 0 || P[9] != 0 || P[10] != 1 || P[7] != 0 || P[11] != 0 ||
      !(P[0] > 0) || !(P[5] > 0)) {
    data_context.Fail(data,
                      "is not a rectified stereo projection [fx 0 cx Tx; 0 fy cy 0; 0 0 1 0] "
                      "with fx, fy > 0");
  }
  const double Tx = P[3];
  if (!(Tx < 0)) {
    data_context.Fail(data, "P[0][3] = Tx = " + Number(Tx) +
                                ": the right eye of a pair needs Tx = -fx B < 0 (B the baseline; "
                                "0 is a left eye's or a single camera's)");
  }
  if (right.camera.width != left.width || right.camera.height != left.height) {
    context.Child("image_width")
        .Fail(root["image_width"], std::to_string(right.camera.width) + " x " +
                                       std::to_string(right.camera.height) +
                                       ", the left eye's is " + std::to_string(left.width) + " x " +
                                       std::to_string(left.height));
  }
  // Rectified: one focal length and aligned rows. 1e-6 relative: what a YAML round trip of a
  // calibration tool's numbers keeps, far below a pixel.
  auto same = [](double a, double b) { return std::abs(a - b) <= 1e-6 * std::abs(b); };
  if (!same(P[0], left.fx) || !same(P[5], left.fy) || !same(P[6], left.cy)) {
    data_context.Fail(data, "fx " + Number(P[0]) + ", fy " + Number(P[5]) + ", cy " + Number(P[6]) +
                                " differ from the left eye's " + Number(left.fx) + ", " +
                                Number(left.fy) + ", " + Number(left.cy) +
                                ": the pair is not rectified");
  }
  right.camera.fx = P[0];
  right.camera.cx = P[2];
  right.camera.fy = P[5];
  right.camera.cy = P[6];
  right.camera.distortion.clear();
  if (const std::string why = right.camera.WhyInvalid(); !why.empty()) data_context.Fail(data, why);
  right.baseline_m = -Tx / P[0];
  return right;
}

std::string StereoRightYamlText(const StereoRight& right) {
  if (const std::string why = right.camera.WhyInvalid(); !why.empty())
    throw std::invalid_argument("StereoRightYamlText: " + why);
  if (!(right.baseline_m > 0) || !std::isfinite(right.baseline_m))
    throw std::invalid_argument("StereoRightYamlText: baseline_m = " + Number(right.baseline_m) +
                                " must be finite and > 0");
  // The right eye's image is rectified with the left's: no distortion of its own.
  CameraIntrinsics rectified = right.camera;
  rectified.distortion.clear();
  return CameraYamlText(rectified, -rectified.fx * right.baseline_m);
}

}  // namespace rigidcal::dataset
