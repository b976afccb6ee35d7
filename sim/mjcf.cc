#include "sim/mjcf.h"

#include <cmath>
#include <numbers>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "sim/mujoco_support.h"
#include "vision/charuco_detection.h"

namespace rigidcal::sim {
namespace {

std::string Rgba(const std::array<double, 4>& rgba) {
  return MjcfNumbers({rgba[0], rgba[1], rgba[2], rgba[3]});
}

void WriteGeom(std::ostringstream& x, const UrdfVisual& visual, const std::string& indent) {
  x << indent << "<geom ";
  switch (visual.shape) {
    case UrdfVisual::Shape::kBox:
      x << "type=\"box\" size=\""
        << MjcfNumbers(
               {visual.box_size_m.x() / 2, visual.box_size_m.y() / 2, visual.box_size_m.z() / 2})
        << "\" ";
      break;
    case UrdfVisual::Shape::kCylinder:
      // URDF cylinders become capsules: the same axis and length, rounded ends.
      x << "type=\"capsule\" size=\"" << MjcfNumbers({visual.radius_m, visual.length_m / 2})
        << "\" ";
      break;
    case UrdfVisual::Shape::kSphere:
      x << "type=\"sphere\" size=\"" << MjcfNumbers({visual.radius_m}) << "\" ";
      break;
  }
  x << MjcfPoseAttributes(visual.X_LinkVisual) << " rgba=\"" << Rgba(visual.rgba) << "\"/>\n";
}

// The things mounted on an arm's tip frame, by arm.
void WriteTipAttachments(std::ostringstream& x, const std::string& arm, const CellConfig& cell,
                         const CellTruthGeometry& truth, const CameraConfig& camera,
                         const std::string& indent) {
  if (arm == "PSM1") {
    x << indent << "<geom name=\"PSM1/marker\" type=\"sphere\" size=\""
      << MjcfNumbers({cell.psm1_marker_diameter_m / 2}) << "\" rgba=\"0.1 0.85 0.2 1\"/>\n";
  }
  if (arm == "ECM") {
    const Eigen::Isometry3d X_CG(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()));
    if (camera.stereo()) {
      // The stereo endoscope's eyes at its tip, both looking along the shaft (sim/config.h): the
      // left is C, the right where it truly is (truth.X_CR: at +baseline along C's x, parallel
      // to it, a rectified pair, but for the stereo calibration's error). The
      // touching adapter, which would sit in their view, is taken off the scope before the
      // captures: only its tip's site is modelled, unrendered.
      x << indent << "<camera name=\"" << kStereoLeftCameraName << "\" "
        << MjcfPoseAttributes(cell.X_KC * X_CG) << " fovy=\"" << MjcfNumbers({camera.fovy_deg})
        << "\"/>\n";
      x << indent << "<camera name=\"" << kStereoRightCameraName << "\" "
        << MjcfPoseAttributes(cell.X_KC * truth.X_CR * X_CG) << " fovy=\""
        << MjcfNumbers({camera.fovy_deg}) << "\"/>\n";
      // In site group 4, which MuJoCo does not render by default: 30 mm in front of the eyes, the
      // site's 1 mm sphere would cover 34 px of the view's centre.
      x << indent << "<site name=\"ECM/adapter_tip\" " << MjcfPoseAttributes(truth.X_KA)
        << " size=\"0.0005\" group=\"4\"/>\n";
      return;
    }
    // The adapter: a thin rod along the endoscope's axis ending at its tip A.
    const Eigen::Vector3d p_KA = truth.X_KA.translation();
    const double r = 0.0015;
    const Eigen::Vector3d end = p_KA - r * p_KA.normalized();
    x << indent << "<geom name=\"ECM/adapter\" type=\"capsule\" fromto=\""
      << MjcfNumbers({0, 0, 0, end.x(), end.y(), end.z()}) << "\" size=\"" << r
      << "\" rgba=\"0.9 0.9 0.85 1\"/>\n";
    Eigen::Isometry3d X_KA = truth.X_KA;
    x << indent << "<site name=\"ECM/adapter_tip\" " << MjcfPoseAttributes(X_KA)
      << " size=\"0.0005\"/>\n";
    // The D435 on its mount: the camera frame G is the optical frame C turned by pi about x.
    const Eigen::Isometry3d X_KG = cell.X_KC * X_CG;
    x << indent << "<camera name=\"" << kCameraName << "\" " << MjcfPoseAttributes(X_KG)
      << " fovy=\"" << MjcfNumbers({camera.fovy_deg}) << "\"/>\n";
    // The D435's body (90 x 25 x 25 mm) just behind its optical centre, long side along C's x.
    Eigen::Isometry3d X_CBody = Eigen::Isometry3d::Identity();
    X_CBody.translation() = Eigen::Vector3d(0.0, 0.0, -0.0135);
    x << indent << "<geom name=\"ECM/d435\" type=\"box\" size=\"0.045 0.0125 0.0125\" "
      << MjcfPoseAttributes(cell.X_KC * X_CBody) << " rgba=\"0.2 0.2 0.22 1\"/>\n";
    // The mount: a bar from the endoscope to the camera body.
    const Eigen::Vector3d p_KC = cell.X_KC.translation();
    const Eigen::Vector3d from(0, 0, p_KC.z() - 0.02), to(p_KC.x(), p_KC.y(), p_KC.z() - 0.02);
    x << indent << "<geom name=\"ECM/mount\" type=\"capsule\" fromto=\""
      << MjcfNumbers({from.x(), from.y(), from.z(), to.x(), to.y(), to.z()})
      << "\" size=\"0.006\" rgba=\"0.9 0.5 0.1 1\"/>\n";
  }
}

void WriteArm(std::ostringstream& x, const std::string& arm_name, const UrdfArm& arm,
              const Eigen::Isometry3d& X_WB, const CellConfig& cell, const CellTruthGeometry& truth,
              const CameraConfig& camera) {
  x << "    <body name=\"" << arm_name << "/base\" " << MjcfPoseAttributes(X_WB) << ">\n";
  std::string indent = "      ";
  for (const UrdfVisual& visual : arm.links.front().visuals) WriteGeom(x, visual, indent);
  for (size_t i = 0; i < arm.joints.size(); ++i) {
    const UrdfJoint& joint = arm.joints[i];
    const UrdfLink& link = arm.links[i + 1];
    x << indent << "<body name=\"" << arm_name << "/" << link.name << "\" "
      << MjcfPoseAttributes(joint.X_ParentJoint) << ">\n";
    indent += "  ";
    x << indent << "<joint name=\"" << MjcfJointName(arm_name, joint.name) << "\" type=\""
      << (joint.type == kinematics::JointType::kRevolute ? "hinge" : "slide") << "\" axis=\""
      << MjcfNumbers({joint.axis.x(), joint.axis.y(), joint.axis.z()})
      << "\" limited=\"true\" range=\"" << MjcfNumbers({joint.lower, joint.upper}) << "\"/>\n";
    // A tiny inertia so that links without geometry still compile; masses play no part here.
    x << indent << "<inertial pos=\"0 0 0\" mass=\"0.1\" diaginertia=\"1e-4 1e-4 1e-4\"/>\n";
    for (const UrdfVisual& visual : link.visuals) WriteGeom(x, visual, indent);
  }
  x << indent << "<body name=\"" << arm_name << "/tip\" " << MjcfPoseAttributes(arm.X_LastTip)
    << ">\n"
    << indent << "  <site name=\"" << arm_name << "/tip\" size=\"0.0005\"/>\n";
  WriteTipAttachments(x, arm_name, cell, truth, camera, indent + "  ");
  x << indent << "</body>\n";
  for (size_t i = 0; i < arm.joints.size(); ++i) {
    indent.resize(indent.size() - 2);
    x << indent << "</body>\n";
  }
  x << "    </body>\n";
}

}  // namespace

std::string MjcfJointName(const std::string& arm, const std::string& urdf_joint) {
  return arm + "/" + urdf_joint;
}

int ArucoDictionaryId(const std::string& name) {
  static const std::map<std::string, int> ids = {
      {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
      {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
      {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
      {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
      {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
      {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
      {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL}};
  const auto found = ids.find(name);
  if (found == ids.end()) throw std::invalid_argument("unknown ArUco dictionary '" + name + "'");
  return found->second;
}

namespace {

std::vector<std::uint8_t> PngOfRgb(const cv::Mat& rgb) {
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<std::uint8_t> png;
  cv::imencode(".png", bgr, png);
  return png;
}

}  // namespace

std::vector<std::uint8_t> MarkerTexturePng(const Board& board) {
  if (board.pattern == BoardPattern::kCharuco) {
    // The patch fills the marker's square edge to edge (no margin): T's origin at its top left.
    return PngOfRgb(
        vision::CharucoTargetImage(board.CharucoPatch(), kCharucoTexturePxPerSquare, 0));
  }
  const cv::Ptr<cv::aruco::Dictionary> dictionary =
      cv::aruco::getPredefinedDictionary(ArucoDictionaryId(board.aruco_dictionary));
  const int cells = dictionary->markerSize + 2;  // the bits and the black border
  cv::Mat marker;
  cv::aruco::drawMarker(dictionary, board.marker_id, 100 * cells, marker, 1);
  cv::Mat rgb;
  cv::cvtColor(marker, rgb, cv::COLOR_GRAY2BGR);
  std::vector<std::uint8_t> png;
  cv::imencode(".png", rgb, png);
  return png;
}

std::vector<std::uint8_t> CharucoTexturePng(const CharucoTarget& target) {
  return PngOfRgb(vision::CharucoTargetImage(target, kCharucoTexturePxPerSquare,
                                             kCharucoTexturePxPerSquare / 2));
}

Eigen::Isometry3d CharucoBodyPose(const CharucoTarget& target, const Eigen::Isometry3d& X_WT) {
  // The box's +z face shows the print with its right along +x and its up along +y; T (the
  // chessboard's top-left corner of the print, y down it, z into it) is turned by pi about x from
  // the body, and the body's centre lies half the plate's thickness behind the print.
  Eigen::Isometry3d X_TBody = Eigen::Isometry3d::Identity();
  X_TBody.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  X_TBody.translation() =
      Eigen::Vector3d(target.size_m().x() / 2, target.size_m().y() / 2, kCharucoThickness_m / 2);
  return X_WT * X_TBody;
}

std::string CellMjcf(const CellConfig& cell, const CameraConfig& camera,
                     const CellTruthGeometry& truth) {
  const Board& board = cell.board;
  std::ostringstream x;
  x << "<mujoco model=\"rigidcal_cell\">\n"
    << "  <!-- Generated by rigidcal (sim/mjcf.cc) from models/*.urdf and the cell configuration. "
       "-->\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "  <option gravity=\"0 0 0\"/>\n"
    // Pinned so that the depth buffer's linearisation is known: near = znear * extent.
    << "  <statistic extent=\"1\" center=\"0 0 0.1\"/>\n"
    << "  <visual>\n"
    << "    <global offwidth=\"" << camera.width << "\" offheight=\"" << camera.height << "\"/>\n"
    << "    <map znear=\"" << MjcfNumbers({kNearClip_m}) << "\" zfar=\""
    << MjcfNumbers({kFarClip_m}) << "\"/>\n"
    << "    <quality shadowsize=\"0\" offsamples=\"4\"/>\n"
    << "    <headlight ambient=\"0.35 0.35 0.35\" diffuse=\"0.4 0.4 0.4\" specular=\"0 0 0\"/>\n"
    << "  </visual>\n"
    << "  <default><geom contype=\"0\" conaffinity=\"0\"/></default>\n"
    << "  <asset>\n"
    << "    <texture name=\"marker\" type=\"2d\" file=\"" << kMarkerTextureFile << "\"/>\n"
    << "    <material name=\"marker\" texture=\"marker\" texrepeat=\"1 1\" specular=\"0\" "
       "shininess=\"0\" reflectance=\"0\"/>\n"
    << "    <texture name=\"charuco\" type=\"2d\" file=\"" << kCharucoTextureFile << "\"/>\n"
    << "    <material name=\"charuco\" texture=\"charuco\" texrepeat=\"1 1\" specular=\"0\" "
       "shininess=\"0\" reflectance=\"0\"/>\n"
    << "  </asset>\n"
    << "  <worldbody>\n"
    << "    <light directional=\"true\" pos=\"0 0 2\" dir=\"0 0 -1\" diffuse=\"0.5 0.5 0.5\" "
       "specular=\"0 0 0\" castshadow=\"false\"/>\n";
  // The table, the board, and what is printed on the board (sim/mjcf.h: the board's top, the
  // marker's and W's x-y plane are one plane; the board is four boxes around the marker's square).
  const double board_thickness = 0.01, half = cell.board_size_m / 2;
  const double m = board.marker_size_m / 2;
  x << "    <geom name=\"table\" type=\"box\" size=\"0.6 0.6 0.01\" pos=\""
    << MjcfNumbers({0, 0, -board_thickness - 0.01}) << "\" rgba=\"0.35 0.3 0.25 1\"/>\n";
  struct Piece {
    const char* name;
    double x0, x1, y0, y1;
  };
  for (const Piece& piece :
       {Piece{"board_top", -half, half, m, half}, Piece{"board_bottom", -half, half, -half, -m},
        Piece{"board_left", -half, -m, -m, m}, Piece{"board_right", m, half, -m, m}}) {
    x << "    <geom name=\"" << piece.name << "\" type=\"box\" size=\""
      << MjcfNumbers({(piece.x1 - piece.x0) / 2, (piece.y1 - piece.y0) / 2, board_thickness / 2})
      << "\" pos=\""
      << MjcfNumbers({(piece.x0 + piece.x1) / 2, (piece.y0 + piece.y1) / 2, -board_thickness / 2})
      << "\" rgba=\"0.96 0.96 0.94 1\"/>\n";
  }
  // OpenCV's marker frame M: x to the marker image's right, y up in it, z out of the board. W's x
  // points at dot 1 and the marker's x does too, so M's axes are W's.
  x << "    <geom name=\"marker\" type=\"box\" material=\"marker\" size=\""
    << MjcfNumbers({m, m, board_thickness / 2}) << "\" pos=\""
    << MjcfNumbers({0, 0, -board_thickness / 2}) << "\"/>\n";
  const Eigen::Matrix3Xd p_WD = board.DotsInBoard();
  for (int i = 0; i < board.dot_count(); ++i) {
    x << "    <geom name=\"dot" << i + 1 << "\" type=\"cylinder\" size=\""
      << MjcfNumbers({cell.dot_diameter_m / 2, kPrintThickness_m / 2}) << "\" pos=\""
      << MjcfNumbers({p_WD(0, i), p_WD(1, i), kPrintThickness_m / 2})
      << "\" rgba=\"0.05 0.05 0.05 1\"/>\n";
  }
  // The ring: a mocap body (moved by the simulator) made of capsules around its centre line; hidden
  // under the table until placed.
  const double tube = cell.ring_tube_diameter_m / 2;
  const double centre_line = cell.ring_outer_diameter_m / 2 - tube;
  x << "    <body name=\"" << kRingBody << "\" mocap=\"true\" pos=\"0 0 -0.5\">\n";
  constexpr int kSegments = 16;
  for (int k = 0; k < kSegments; ++k) {
    const double a0 = 2 * std::numbers::pi * k / kSegments,
                 a1 = 2 * std::numbers::pi * (k + 1) / kSegments;
    x << "      <geom type=\"capsule\" size=\"" << MjcfNumbers({tube}) << "\" fromto=\""
      << MjcfNumbers({centre_line * std::cos(a0), centre_line * std::sin(a0), 0,
                      centre_line * std::cos(a1), centre_line * std::sin(a1), 0})
      << "\" rgba=\"0.95 0.35 0.1 1\"/>\n";
  }
  x << "    </body>\n";
  // The ChArUco target: its printed face (the box's +z face, the print's right along +x and its up
  // along +y, as the board's marker) spans the chessboard and its margin; hidden until placed.
  const double margin = cell.charuco.square_length_m / 2;
  x << "    <body name=\"" << kCharucoBody << "\" mocap=\"true\" pos=\"0 0 -0.6\">\n"
    << "      <geom name=\"charuco\" type=\"box\" material=\"charuco\" size=\""
    << MjcfNumbers({cell.charuco.size_m().x() / 2 + margin, cell.charuco.size_m().y() / 2 + margin,
                    kCharucoThickness_m / 2})
    << "\"/>\n    </body>\n";
  for (const auto& [name, arm] : truth.arms) {
    WriteArm(x, name, arm, truth.X_WB.at(name), cell, truth, camera);
  }
  x << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

}  // namespace rigidcal::sim
