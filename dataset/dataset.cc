#include "dataset/dataset.h"

#include <algorithm>
#include <charconv>
#include <set>
#include <sstream>

#include "calib/frames.h"
#include "calib/transform.h"
#include "dataset/csv.h"
#include "dataset/files.h"
#include "dataset/yaml_io.h"
#include "kinematics/dvrk_kinematics.h"

namespace rigidcal::dataset {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTouchesHeader = {"arm", "target", "x",  "y", "z",
                                                 "qx",  "qy",     "qz", "qw"};
const std::vector<std::string> kCapturesHeader = {
    "id",       "ecm_x",     "ecm_y",     "ecm_z",     "ecm_qx",   "ecm_qy",
    "ecm_qz",   "ecm_qw",    "color",     "depth",     "marker_x", "marker_y",
    "marker_z", "marker_qx", "marker_qy", "marker_qz", "marker_qw"};

const std::vector<std::string> kCharucoCapturesHeader = {
    "id",        "ecm_x",     "ecm_y",     "ecm_z",    "ecm_qx",   "ecm_qy",
    "ecm_qz",    "ecm_qw",    "color",     "target_x", "target_y", "target_z",
    "target_qx", "target_qy", "target_qz", "target_qw"};

std::string InputErrorText(const fs::path& file, int line, const std::string& message) {
  std::ostringstream text;
  text << file.string();
  if (line > 0) text << ":" << line;
  text << ": " << message;
  // What a file held, quoted in a message, is shown byte for byte: a NUL does not cut the message,
  // a control character does not reach the terminal, and the message stays valid UTF-8.
  return Printable(text.str());
}

// A pose from 7 CSV columns starting at `first` (x y z qx qy qz qw).
Eigen::Isometry3d ParsePose(const CsvTable& table, const CsvRow& row, int first) {
  double v[7];
  for (int k = 0; k < 7; ++k) v[k] = ParseNumber(table, row, first + k);
  try {
    return TransformFromXyzw({v[0], v[1], v[2]}, {v[3], v[4], v[5], v[6]});
  } catch (const std::invalid_argument& e) {
    throw InputError(table.file, row.line, e.what());
  }
}

// Flattens a YAML map into dotted keys (provenance).
void Flatten(const YAML::Node& node, const std::string& prefix, Provenance* out) {
  if (node.IsMap()) {
    for (const auto& entry : node) {
      Flatten(entry.second,
              prefix.empty() ? entry.first.Scalar() : prefix + "." + entry.first.Scalar(), out);
    }
  } else if (node.IsSequence()) {
    YAML::Emitter emitter;
    emitter << YAML::Flow << node;
    out->emplace_back(prefix, emitter.c_str());
  } else {
    out->emplace_back(prefix, node.IsNull() ? "" : node.Scalar());
  }
}

Board ReadBoard(const YAML::Node& node, const YamlContext& context) {
  RejectUnknownKeys(
      node,
      {"aruco_dictionary", "marker_id", "marker_size_m", "dot_radius_m", "dot_angles_rad",
       "above_height_m", "pattern", "charuco_squares", "charuco_marker_size_m"},
      context);
  Board board;
  board.aruco_dictionary =
      ReadString(Require(node, "aruco_dictionary", context), context.Child("aruco_dictionary"));
  board.marker_id = ReadInteger(Require(node, "marker_id", context), context.Child("marker_id"));
  board.marker_size_m =
      ReadNumber(Require(node, "marker_size_m", context), context.Child("marker_size_m"));
  board.dot_radius_m =
      ReadNumber(Require(node, "dot_radius_m", context), context.Child("dot_radius_m"));
  board.dot_angles_rad =
      ReadNumbers(Require(node, "dot_angles_rad", context), context.Child("dot_angles_rad"));
  board.above_height_m =
      ReadNumber(Require(node, "above_height_m", context), context.Child("above_height_m"));
  // The ChArUco pattern's keys (absent: the paper's single marker).
  if (const YAML::Node pattern = node["pattern"]) {
    const std::string name = ReadString(pattern, context.Child("pattern"));
    const std::optional<BoardPattern> known = BoardPatternFromName(name);
    if (!known) context.Child("pattern").Fail(pattern, "'" + name + "' is not aruco or charuco");
    board.pattern = *known;
  }
  if (board.pattern == BoardPattern::kCharuco) {
    board.charuco_squares =
        ReadInteger(Require(node, "charuco_squares", context), context.Child("charuco_squares"));
    board.charuco_marker_size_m = ReadNumber(Require(node, "charuco_marker_size_m", context),
                                             context.Child("charuco_marker_size_m"));
  }
  if (const std::string why = board.WhyInvalid(); !why.empty()) context.Fail(node, why);
  return board;
}

void ReadTouches(Dataset* dataset) {
  const CsvTable table = ReadCsv(dataset->folder / "touches.csv", kTouchesHeader);
  const int n = dataset->board.dot_count();
  std::set<std::pair<std::string, int>> seen;
  for (const CsvRow& row : table.rows) {
    Touch touch;
    touch.line = row.line;
    touch.arm = row.fields[0];
    if (!IsKnownArm(touch.arm)) {
      throw InputError(table.file, row.line,
                       "unknown arm '" + touch.arm + "' (expected PSM1, PSM2 or ECM)");
    }
    if (std::find(dataset->arms.begin(), dataset->arms.end(), touch.arm) == dataset->arms.end()) {
      throw InputError(table.file, row.line,
                       "arm '" + touch.arm + "' is not listed in dataset.yaml's arms");
    }
    const std::string& target = row.fields[1];
    if (target == "above") {
      touch.dot = 0;
    } else {
      int dot = 0;
      const auto result = std::from_chars(target.data(), target.data() + target.size(), dot);
      if (result.ec != std::errc() || result.ptr != target.data() + target.size() || dot < 1 ||
          dot > n) {
        throw InputError(table.file, row.line,
                         "target '" + target + "' is neither a dot number 1.." + std::to_string(n) +
                             " nor 'above'");
      }
      touch.dot = dot;
    }
    if (!seen.insert({touch.arm, touch.dot}).second) {
      throw InputError(table.file, row.line, touch.arm + " touches " + target + " a second time");
    }
    touch.X_BTip = ParsePose(table, row, 2);
    dataset->touches.push_back(touch);
  }
  for (const std::string& arm : dataset->arms) {
    for (int dot = 0; dot <= n; ++dot) {
      if (!seen.count({arm, dot})) {
        throw InputError(table.file, 0,
                         arm + " has no touch of " +
                             (dot == 0 ? std::string("the point above the board (target 'above')")
                                       : "dot " + std::to_string(dot)) +
                             "; every arm touches dots 1.." + std::to_string(n) + " and 'above'");
      }
    }
  }
}

// An image named in a CSV row: a relative path inside the dataset folder, to a file that exists
// there and is not a link out of it.
void CheckImageInFolder(const Dataset& ds, const CsvTable& table, const CsvRow& row,
                        const std::string& image) {
  const std::string* name = &image;
  const Dataset* dataset = &ds;
  if (name->empty()) return;
  const fs::path path(*name);
  if (path.is_absolute() || name->find("..") != std::string::npos) {
    throw InputError(table.file, row.line,
                     "image '" + *name + "' must be a path inside the dataset folder");
  }
  if (!fs::is_regular_file(dataset->folder / path)) {
    throw InputError(table.file, row.line,
                     "image '" + *name + "' does not exist in " + dataset->folder.string());
  }
  // A link inside the folder that leads out of it would make the dataset depend on (and a
  // copy of it silently lose) a file elsewhere.
  const fs::path real = fs::weakly_canonical(dataset->folder / path);
  const fs::path root = fs::weakly_canonical(dataset->folder);
  const auto [mismatch, unused] = std::mismatch(root.begin(), root.end(), real.begin(), real.end());
  if (mismatch != root.end()) {
    throw InputError(table.file, row.line,
                     "image '" + *name + "' is a link to " + real.string() +
                         ", outside the dataset folder: copy the file in instead");
  }
}

// A stereo dataset's captures.csv: the RGB-D header and the right eye's column.
std::vector<std::string> StereoCapturesHeader() {
  std::vector<std::string> header = kCapturesHeader;
  header.emplace_back("right");
  return header;
}

void ReadCaptures(Dataset* dataset) {
  const bool stereo = dataset->camera_right.has_value();
  const CsvTable table =
      ReadCsv(dataset->folder / "captures.csv", stereo ? StereoCapturesHeader() : kCapturesHeader);
  for (const CsvRow& row : table.rows) {
    Capture capture;
    capture.line = row.line;
    const double id = ParseNumber(table, row, 0);
    if (id != static_cast<double>(dataset->captures.size())) {
      throw InputError(table.file, row.line,
                       "capture id " + row.fields[0] + " out of order: expected " +
                           std::to_string(dataset->captures.size()) + " (ids count from 0)");
    }
    capture.id = static_cast<int>(id);
    capture.X_BkK = ParsePose(table, row, 1);
    capture.color_file = row.fields[8];
    capture.depth_file = row.fields[9];
    for (const std::string* name : {&capture.color_file, &capture.depth_file}) {
      CheckImageInFolder(*dataset, table, row, *name);
    }
    if (!capture.depth_file.empty() && capture.color_file.empty()) {
      throw InputError(table.file, row.line, "a depth image without its colour image");
    }
    if (stereo) {
      capture.right_file = row.fields[17];
      CheckImageInFolder(*dataset, table, row, capture.right_file);
      if (!capture.depth_file.empty())
        throw InputError(table.file, row.line, "a stereo capture has no depth image");
      if (capture.right_file.empty() != capture.color_file.empty()) {
        throw InputError(table.file, row.line,
                         "a stereo capture needs both eyes' images (color: left, right), or none");
      }
    }
    int present = 0;
    for (int k = 10; k < 17; ++k) present += row.fields[static_cast<size_t>(k)].empty() ? 0 : 1;
    if (present == 7) {
      capture.X_CM = ParsePose(table, row, 10);
    } else if (present != 0) {
      throw InputError(table.file, row.line,
                       "the marker pose needs all 7 columns marker_x..marker_qw, or none");
    }
    if (!capture.X_CM && capture.color_file.empty()) {
      throw InputError(table.file, row.line, "the capture has neither images nor a marker pose");
    }
    dataset->captures.push_back(capture);
  }
}

void ReadCharucoCaptures(Dataset* dataset) {
  const CsvTable table = ReadCsv(dataset->folder / "charuco_captures.csv", kCharucoCapturesHeader);
  for (const CsvRow& row : table.rows) {
    CharucoCapture capture;
    capture.line = row.line;
    const double id = ParseNumber(table, row, 0);
    if (id != static_cast<double>(dataset->charuco_captures.size())) {
      throw InputError(table.file, row.line,
                       "capture id " + row.fields[0] + " out of order: expected " +
                           std::to_string(dataset->charuco_captures.size()) +
                           " (ids count from 0)");
    }
    capture.id = static_cast<int>(id);
    capture.X_BkK = ParsePose(table, row, 1);
    capture.color_file = row.fields[8];
    CheckImageInFolder(*dataset, table, row, capture.color_file);
    int present = 0;
    for (int k = 9; k < 16; ++k) present += row.fields[static_cast<size_t>(k)].empty() ? 0 : 1;
    if (present == 7) {
      capture.X_CT = ParsePose(table, row, 9);
    } else if (present != 0) {
      throw InputError(table.file, row.line,
                       "the target pose needs all 7 columns target_x..target_qw, or none");
    }
    if (!capture.X_CT && capture.color_file.empty()) {
      throw InputError(table.file, row.line, "the capture has neither an image nor a target pose");
    }
    dataset->charuco_captures.push_back(capture);
  }
}

CharucoTarget ReadCharucoTarget(const YAML::Node& node, const YamlContext& context) {
  RejectUnknownKeys(
      node, {"aruco_dictionary", "squares_x", "squares_y", "square_length_m", "marker_length_m"},
      context);
  CharucoTarget target;
  target.aruco_dictionary =
      ReadString(Require(node, "aruco_dictionary", context), context.Child("aruco_dictionary"));
  target.squares_x = ReadInteger(Require(node, "squares_x", context), context.Child("squares_x"));
  target.squares_y = ReadInteger(Require(node, "squares_y", context), context.Child("squares_y"));
  target.square_length_m =
      ReadNumber(Require(node, "square_length_m", context), context.Child("square_length_m"));
  target.marker_length_m =
      ReadNumber(Require(node, "marker_length_m", context), context.Child("marker_length_m"));
  if (const std::string why = target.WhyInvalid(); !why.empty()) context.Fail(node, why);
  return target;
}

// Appends a pose's 7 fields (x, y, z, qx, qy, qz, qw), or 7 empty fields when it is absent.
void AppendPoseFields(std::vector<std::string>& fields, const std::optional<Eigen::Isometry3d>& X) {
  if (!X) {
    fields.insert(fields.end(), 7, "");
    return;
  }
  const Eigen::Vector3d p = X->translation();
  const Eigen::Vector4d q = XyzwFromTransform(*X);
  for (double v : {p.x(), p.y(), p.z(), q[0], q[1], q[2], q[3]}) fields.push_back(FormatNumber(v));
}

void EmitBoard(YAML::Emitter& out, const Board& board) {
  out << YAML::BeginMap;
  out << YAML::Key << "aruco_dictionary" << YAML::Value << board.aruco_dictionary;
  out << YAML::Key << "marker_id" << YAML::Value << board.marker_id;
  out << YAML::Key << "marker_size_m" << YAML::Value << YamlNumber(board.marker_size_m);
  out << YAML::Key << "dot_radius_m" << YAML::Value << YamlNumber(board.dot_radius_m);
  out << YAML::Key << "dot_angles_rad" << YAML::Value;
  EmitNumbers(out, board.dot_angles_rad);
  out << YAML::Key << "above_height_m" << YAML::Value << YamlNumber(board.above_height_m);
  if (board.pattern == BoardPattern::kCharuco) {
    out << YAML::Key << "pattern" << YAML::Value << BoardPatternName(board.pattern);
    out << YAML::Key << "charuco_squares" << YAML::Value << board.charuco_squares;
    out << YAML::Key << "charuco_marker_size_m" << YAML::Value
        << YamlNumber(board.charuco_marker_size_m);
  }
  out << YAML::EndMap;
}

// Provenance back into nested maps: "a.b: v" becomes a: {b: v}. Values that were lists stay text.
void EmitProvenance(YAML::Emitter& out, const Provenance& provenance) {
  YAML::Node root(YAML::NodeType::Map);
  for (const auto& [key, value] : provenance) {
    std::vector<std::string> parts;
    std::stringstream stream(key);
    for (std::string part; std::getline(stream, part, '.');) parts.push_back(part);
    YAML::Node node = root;
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      if (!node[parts[i]]) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[parts[i]]);  // re-point; `node = ...` would overwrite the parent's content
    }
    node[parts.back()] = YamlSafeText(value);
  }
  out << root;
}

}  // namespace

InputError::InputError(const fs::path& file, int line, const std::string& message)
    : std::runtime_error(InputErrorText(file, line, message)), file_(file), line_(line) {}

std::vector<Touch> Dataset::TouchesOf(const std::string& arm) const {
  std::vector<Touch> result;
  for (const Touch& touch : touches) {
    if (touch.arm == arm) result.push_back(touch);
  }
  // Dots 1..n first, then the point above (dot 0).
  std::sort(result.begin(), result.end(), [](const Touch& a, const Touch& b) {
    return (a.dot == 0 ? 1 << 30 : a.dot) < (b.dot == 0 ? 1 << 30 : b.dot);
  });
  return result;
}

CameraIntrinsics ReadCameraYaml(const fs::path& file) {
  const YAML::Node root = LoadYamlFile(file);
  const YamlContext context{file, ""};
  CameraIntrinsics camera;
  if (root["camera_name"])
    camera.camera_name = ReadString(root["camera_name"], context.Child("camera_name"));
  camera.width = ReadInteger(Require(root, "image_width", context), context.Child("image_width"));
  camera.height =
      ReadInteger(Require(root, "image_height", context), context.Child("image_height"));
  const YAML::Node matrix = Require(root, "camera_matrix", context);
  const std::vector<double> K = ReadNumbers(Require(matrix, "data", context.Child("camera_matrix")),
                                            context.Child("camera_matrix.data"));
  if (K.size() != 9)
    context.Child("camera_matrix.data").Fail(matrix, "needs 9 values (3 x 3, row-major)");
  if (K[1] != 0 || K[3] != 0 || K[6] != 0 || K[7] != 0 || K[8] != 1) {
    context.Child("camera_matrix.data")
        .Fail(matrix, "is not a pinhole camera matrix [fx 0 cx; 0 fy cy; 0 0 1]");
  }
  camera.fx = K[0];
  camera.cx = K[2];
  camera.fy = K[4];
  camera.cy = K[5];
  if (root["distortion_model"])
    camera.distortion_model =
        ReadString(root["distortion_model"], context.Child("distortion_model"));
  if (const YAML::Node d = root["distortion_coefficients"]) {
    camera.distortion = ReadNumbers(Require(d, "data", context.Child("distortion_coefficients")),
                                    context.Child("distortion_coefficients.data"));
    if (std::all_of(camera.distortion.begin(), camera.distortion.end(),
                    [](double v) { return v == 0; })) {
      camera.distortion.clear();
    }
  }
  if (const std::string why = camera.WhyInvalid(); !why.empty()) throw InputError(file, 0, why);
  return camera;
}

std::string CameraYamlText(const CameraIntrinsics& camera, double projection_tx) {
  YAML::Emitter out;
  auto matrix = [&out](const char* name, int rows, int cols, const std::vector<double>& data) {
    out << YAML::Key << name << YAML::Value << YAML::BeginMap << YAML::Key << "rows" << YAML::Value
        << rows << YAML::Key << "cols" << YAML::Value << cols << YAML::Key << "data" << YAML::Value;
    EmitNumbers(out, data);
    out << YAML::EndMap;
  };
  out << YAML::BeginMap;
  out << YAML::Key << "image_width" << YAML::Value << camera.width;
  out << YAML::Key << "image_height" << YAML::Value << camera.height;
  out << YAML::Key << "camera_name" << YAML::Value << YamlSafeText(camera.camera_name);
  matrix("camera_matrix", 3, 3, {camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1});
  out << YAML::Key << "distortion_model" << YAML::Value << "plumb_bob";
  matrix("distortion_coefficients", 1, 5,
         camera.distortion.empty() ? std::vector<double>(5, 0.0) : camera.distortion);
  matrix("rectification_matrix", 3, 3, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  matrix("projection_matrix", 3, 4,
         {camera.fx, 0, camera.cx, projection_tx, 0, camera.fy, camera.cy, 0, 0, 0, 1, 0});
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

Truth ReadTruth(const fs::path& file) {
  const YAML::Node root = LoadYamlFile(file);
  const YamlContext context{file, ""};
  Truth truth;
  if (const YAML::Node arms = root["arms"]) {
    if (!arms.IsMap()) context.Child("arms").Fail(arms, "expected a map of arms");
    for (const auto& entry : arms) {
      const std::string arm = entry.first.Scalar();
      const YamlContext arm_context = context.Child("arms").Child(arm);
      if (!IsKnownArm(arm)) arm_context.Fail(entry.first, "unknown arm '" + arm + "'");
      truth.X_WB[arm] =
          ReadTransform(Require(entry.second, "X_WB", arm_context), arm_context.Child("X_WB"));
    }
  }
  if (const YAML::Node camera = root["camera"]) {
    const YamlContext camera_context = context.Child("camera");
    if (camera["X_WC"]) truth.X_WC = ReadTransform(camera["X_WC"], camera_context.Child("X_WC"));
    if (camera["X_KC"]) truth.X_KC = ReadTransform(camera["X_KC"], camera_context.Child("X_KC"));
  }
  return truth;
}

std::string TruthYamlText(const Truth& truth) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "arms" << YAML::Value << YAML::BeginMap;
  for (const auto& [arm, X_WB] : truth.X_WB) {
    out << YAML::Key << arm << YAML::Value << YAML::BeginMap << YAML::Key << "X_WB" << YAML::Value;
    EmitTransform(out, X_WB);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "camera" << YAML::Value << YAML::BeginMap;
  if (truth.X_WC) {
    out << YAML::Key << "X_WC" << YAML::Value;
    EmitTransform(out, *truth.X_WC);
  }
  if (truth.X_KC) {
    out << YAML::Key << "X_KC" << YAML::Value;
    EmitTransform(out, *truth.X_KC);
  }
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

Dataset ReadDataset(const fs::path& folder) {
  if (!fs::is_directory(folder)) throw InputError(folder, 0, "no such dataset folder");
  Dataset dataset;
  dataset.folder = folder;
  const fs::path file = folder / "dataset.yaml";
  const YAML::Node root = LoadYamlFile(file);
  const YamlContext context{file, ""};
  RejectUnknownKeys(root,
                    {"format", "version", "arms", "board", "ecm_adapter", "ecm_endoscope", "camera",
                     "camera_right", "charuco_target", "provenance"},
                    context);
  if (ReadString(Require(root, "format", context), context.Child("format")) != kFormatName) {
    context.Child("format").Fail(root["format"], std::string("expected '") + kFormatName + "'");
  }
  dataset.version = ReadInteger(Require(root, "version", context), context.Child("version"));
  if (dataset.version < 1 || dataset.version > kFormatVersion) {
    context.Child("version").Fail(root["version"],
                                  "version " + std::to_string(dataset.version) +
                                      " is not supported (this rigidcal reads version 1)");
  }
  const YAML::Node arms = Require(root, "arms", context);
  if (!arms.IsSequence() || arms.size() == 0)
    context.Child("arms").Fail(arms, "expected a list such as [PSM1, PSM2, ECM]");
  for (size_t i = 0; i < arms.size(); ++i) {
    const std::string arm = ReadString(arms[i], context.Child("arms"));
    if (!IsKnownArm(arm))
      context.Child("arms").Fail(arms[i], "unknown arm '" + arm + "' (expected PSM1, PSM2 or ECM)");
    if (std::find(dataset.arms.begin(), dataset.arms.end(), arm) != dataset.arms.end()) {
      context.Child("arms").Fail(arms[i], "arm '" + arm + "' is listed twice");
    }
    dataset.arms.push_back(arm);
  }
  const YAML::Node board = Require(root, "board", context);
  if (board.IsScalar()) {
    dataset.board_file = board.Scalar();
    const fs::path board_file = folder / board.Scalar();
    const YAML::Node board_root = LoadYamlFile(board_file);
    dataset.board = ReadBoard(board_root, {board_file, ""});
  } else {
    dataset.board = ReadBoard(board, context.Child("board"));
  }
  if (const YAML::Node adapter = root["ecm_adapter"]) {
    dataset.X_KA = ReadTransform(Require(adapter, "X_KA", context.Child("ecm_adapter")),
                                 context.Child("ecm_adapter.X_KA"));
  } else if (std::find(dataset.arms.begin(), dataset.arms.end(), "ECM") != dataset.arms.end()) {
    context.Fail(root,
                 "the ECM is listed but 'ecm_adapter: {X_KA: ...}' is missing (the touching "
                 "adapter's offset)");
  }
  if (const YAML::Node endoscope = root["ecm_endoscope"]) {
    const std::string name = ReadString(endoscope, context.Child("ecm_endoscope"));
    const std::optional<kinematics::EndoscopeType> type = kinematics::EndoscopeTypeFromName(name);
    if (!type)
      context.Child("ecm_endoscope")
          .Fail(endoscope, "'" + name + "' is not straight, 30_up or 30_down");
    dataset.ecm_endoscope = kinematics::EndoscopeTypeName(*type);
  }
  if (const YAML::Node camera = root["camera"]) {
    dataset.camera_file = ReadString(camera, context.Child("camera"));
    dataset.camera = ReadCameraYaml(folder / dataset.camera_file);
  }
  if (const YAML::Node right = root["camera_right"]) {
    dataset.camera_right_file = ReadString(right, context.Child("camera_right"));
    if (!dataset.camera) {
      context.Child("camera_right")
          .Fail(right, "the right eye needs the left's: dataset.yaml has no 'camera: camera.yaml'");
    }
    dataset.camera_right = ReadStereoRightYaml(folder / dataset.camera_right_file, *dataset.camera);
  }
  if (const YAML::Node provenance = root["provenance"])
    Flatten(provenance, "", &dataset.provenance);
  ReadTouches(&dataset);
  ReadCaptures(&dataset);
  // The patch is read by the stereo methods; the RGB-D camera's align their depth about the single
  // marker, which such a board does not have.
  const bool monocular_images =
      !dataset.camera_right &&
      std::any_of(dataset.captures.begin(), dataset.captures.end(),
                  [](const Capture& capture) { return !capture.color_file.empty(); });
  if (dataset.board.pattern == BoardPattern::kCharuco && monocular_images) {
    context.Child("board").Fail(
        board,
        "a board with a ChArUco patch needs a stereo dataset (camera_right): the RGB-D "
        "camera's methods read the single marker");
  }
  if (const YAML::Node target = root["charuco_target"]) {
    dataset.charuco_target = ReadCharucoTarget(target, context.Child("charuco_target"));
    ReadCharucoCaptures(&dataset);
    for (const CharucoCapture& capture : dataset.charuco_captures) {
      if (!capture.color_file.empty() && !dataset.camera) {
        throw InputError(folder / "charuco_captures.csv", capture.line,
                         "images need intrinsics: dataset.yaml has no 'camera: camera.yaml'");
      }
    }
  } else if (fs::exists(folder / "charuco_captures.csv")) {
    throw InputError(folder / "charuco_captures.csv", 0,
                     "ChArUco captures without their target: dataset.yaml has no 'charuco_target'");
  }
  for (const Capture& capture : dataset.captures) {
    if (!capture.color_file.empty() && !dataset.camera) {
      throw InputError(folder / "captures.csv", capture.line,
                       "images need intrinsics: dataset.yaml has no 'camera: camera.yaml'");
    }
  }
  if (fs::is_regular_file(folder / "truth.yaml")) dataset.truth = ReadTruth(folder / "truth.yaml");
  return dataset;
}

std::vector<fs::path> DatasetFiles(const Dataset& dataset) {
  std::vector<fs::path> files = {dataset.folder / "dataset.yaml", dataset.folder / "touches.csv",
                                 dataset.folder / "captures.csv"};
  if (!dataset.board_file.empty()) files.push_back(dataset.folder / dataset.board_file);
  if (!dataset.camera_file.empty()) files.push_back(dataset.folder / dataset.camera_file);
  if (!dataset.camera_right_file.empty())
    files.push_back(dataset.folder / dataset.camera_right_file);
  if (dataset.truth) files.push_back(dataset.folder / "truth.yaml");
  for (const Capture& capture : dataset.captures) {
    if (!capture.color_file.empty()) files.push_back(dataset.folder / capture.color_file);
    if (!capture.depth_file.empty()) files.push_back(dataset.folder / capture.depth_file);
    if (!capture.right_file.empty()) files.push_back(dataset.folder / capture.right_file);
  }
  if (dataset.charuco_target) files.push_back(dataset.folder / "charuco_captures.csv");
  for (const CharucoCapture& capture : dataset.charuco_captures) {
    if (!capture.color_file.empty()) files.push_back(dataset.folder / capture.color_file);
  }
  return files;
}

void WriteDatasetFiles(const Dataset& dataset, const fs::path& folder) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kFormatName;
  out << YAML::Key << "version" << YAML::Value << kFormatVersion;
  out << YAML::Key << "arms" << YAML::Value << YAML::Flow << dataset.arms;
  out << YAML::Key << "board" << YAML::Value;
  EmitBoard(out, dataset.board);
  out << YAML::Key << "ecm_adapter" << YAML::Value << YAML::BeginMap << YAML::Key << "X_KA"
      << YAML::Value;
  EmitTransform(out, dataset.X_KA);
  out << YAML::EndMap;
  if (dataset.ecm_endoscope)
    out << YAML::Key << "ecm_endoscope" << YAML::Value << *dataset.ecm_endoscope;
  if (dataset.camera) out << YAML::Key << "camera" << YAML::Value << "camera.yaml";
  if (dataset.camera_right)
    out << YAML::Key << "camera_right" << YAML::Value << "camera_right.yaml";
  if (dataset.charuco_target) {
    const CharucoTarget& target = *dataset.charuco_target;
    out << YAML::Key << "charuco_target" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "aruco_dictionary" << YAML::Value << target.aruco_dictionary;
    out << YAML::Key << "squares_x" << YAML::Value << target.squares_x;
    out << YAML::Key << "squares_y" << YAML::Value << target.squares_y;
    out << YAML::Key << "square_length_m" << YAML::Value << YamlNumber(target.square_length_m);
    out << YAML::Key << "marker_length_m" << YAML::Value << YamlNumber(target.marker_length_m);
    out << YAML::EndMap;
  }
  out << YAML::Key << "provenance" << YAML::Value;
  EmitProvenance(out, dataset.provenance);
  out << YAML::EndMap;
  WriteFileAtomically(folder / "dataset.yaml", std::string(out.c_str()) + "\n");

  std::string touches = CsvLine(kTouchesHeader);
  for (const Touch& touch : dataset.touches) {
    // Through CsvLine, which refuses a field the dialect cannot hold (an arm or file name with a
    // comma or a line end) before anything is written.
    std::vector<std::string> fields = {
        touch.arm, touch.dot == 0 ? std::string("above") : std::to_string(touch.dot)};
    AppendPoseFields(fields, touch.X_BTip);
    touches += CsvLine(fields);
  }
  WriteFileAtomically(folder / "touches.csv", touches);

  const bool stereo = dataset.camera_right.has_value();
  if (stereo && !dataset.camera)
    throw std::invalid_argument("WriteDatasetFiles: a right eye without the left's camera");
  std::string captures = CsvLine(stereo ? StereoCapturesHeader() : kCapturesHeader);
  for (const Capture& capture : dataset.captures) {
    if (!stereo && !capture.right_file.empty())
      throw std::invalid_argument("WriteDatasetFiles: a right image without camera_right");
    std::vector<std::string> fields = {std::to_string(capture.id)};
    AppendPoseFields(fields, capture.X_BkK);
    fields.push_back(capture.color_file);
    fields.push_back(capture.depth_file);
    AppendPoseFields(fields, capture.X_CM);
    if (stereo) fields.push_back(capture.right_file);
    captures += CsvLine(fields);
  }
  WriteFileAtomically(folder / "captures.csv", captures);
  if (dataset.charuco_target) {
    std::string charuco = CsvLine(kCharucoCapturesHeader);
    for (const CharucoCapture& capture : dataset.charuco_captures) {
      std::vector<std::string> fields = {std::to_string(capture.id)};
      AppendPoseFields(fields, capture.X_BkK);
      fields.push_back(capture.color_file);
      AppendPoseFields(fields, capture.X_CT);
      charuco += CsvLine(fields);
    }
    WriteFileAtomically(folder / "charuco_captures.csv", charuco);
  }
  if (dataset.camera) WriteFileAtomically(folder / "camera.yaml", CameraYamlText(*dataset.camera));
  if (dataset.camera_right) {
    WriteFileAtomically(folder / "camera_right.yaml", StereoRightYamlText(*dataset.camera_right));
  }
  if (dataset.truth) WriteFileAtomically(folder / "truth.yaml", TruthYamlText(*dataset.truth));
}

void WriteDataset(const Dataset& dataset, const fs::path& folder,
                  const std::optional<fs::path>& staged_images, const OutputOptions& options) {
  if (const std::string why = WhyFolderNotWritable(folder, options); !why.empty()) {
    throw OutputError(why);
  }
  StagedFolder staged(folder, options);
  if (staged_images && fs::is_directory(*staged_images / "images")) {
    fs::rename(*staged_images / "images", staged.path() / "images");
  }
  WriteDatasetFiles(dataset, staged.path());
  staged.Commit();
}

}  // namespace rigidcal::dataset
