#include "dataset/yaml_io.h"

#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>

#include "calib/transform.h"
#include "dataset/dataset.h"
#include "dataset/files.h"

namespace rigidcal::dataset {
namespace {

int LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

// yaml-cpp keeps every entry of a map with a repeated key and answers lookups with the first; a
// repeated key is a mistake to show, not a choice to make.
void RejectDuplicateKeys(const YAML::Node& node, const YamlContext& context) {
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i)
      RejectDuplicateKeys(node[i], context.Child(std::to_string(i)));
  }
  if (!node.IsMap()) return;
  std::vector<std::pair<std::string, int>> seen;
  for (const auto& entry : node) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
    for (const auto& [name, line] : seen) {
      if (name == key) {
        context.Fail(entry.first, "the key '" + Printable(key) + "' appears twice (lines " +
                                      std::to_string(line) + " and " +
                                      std::to_string(LineOf(entry.first)) + "): keep one");
      }
    }
    seen.emplace_back(key, LineOf(entry.first));
    RejectDuplicateKeys(entry.second, context.Child(key));
  }
}

}  // namespace

YAML::Node LoadYamlFile(const std::filesystem::path& file) {
  const std::string text = ReadTextFile(file);
  CheckTextIsUtf8(file, text);
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) throw InputError(file, 0, "expected a YAML map at the top level");
    RejectDuplicateKeys(root, {file, ""});
    return root;
  } catch (const YAML::ParserException& e) {
    throw InputError(file, e.mark.is_null() ? 0 : e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
}

void YamlContext::Fail(const YAML::Node& node, const std::string& message) const {
  throw InputError(file, LineOf(node), (key.empty() ? "" : key + ": ") + message);
}

YAML::Node Require(const YAML::Node& map, const std::string& name, const YamlContext& context) {
  if (!map.IsMap()) context.Fail(map, "expected a map");
  const YAML::Node child = map[name];
  if (!child) context.Fail(map, "missing key '" + name + "'");
  return child;
}

double ReadNumber(const YAML::Node& node, const YamlContext& context) {
  if (!node.IsScalar()) context.Fail(node, "expected a number");
  const std::string& text = node.Scalar();
  double value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size() ||
      !std::isfinite(value)) {
    context.Fail(node, "'" + text + "' is not a finite number");
  }
  return value;
}

int ReadInteger(const YAML::Node& node, const YamlContext& context) {
  const double value = ReadNumber(node, context);
  if (value != std::floor(value) || std::abs(value) > 1e9) {
    context.Fail(node, "'" + node.Scalar() + "' is not an integer");
  }
  return static_cast<int>(value);
}

std::string ReadString(const YAML::Node& node, const YamlContext& context) {
  if (!node.IsScalar()) context.Fail(node, "expected a text value");
  return node.Scalar();
}

std::vector<double> ReadNumbers(const YAML::Node& node, const YamlContext& context) {
  if (!node.IsSequence()) context.Fail(node, "expected a list of numbers");
  std::vector<double> values;
  for (size_t i = 0; i < node.size(); ++i) {
    values.push_back(ReadNumber(node[i], context.Child(std::to_string(i))));
  }
  return values;
}

Eigen::Isometry3d ReadTransform(const YAML::Node& node, const YamlContext& context) {
  if (!node.IsMap())
    context.Fail(
        node,
        "expected a transform (a map with 'matrix' or 'translation_m' and 'quaternion_xyzw')");
  RejectUnknownKeys(node, {"matrix", "translation_m", "quaternion_xyzw"}, context);
  std::optional<Eigen::Isometry3d> from_matrix;
  if (const YAML::Node matrix = node["matrix"]) {
    if (!matrix.IsSequence() || matrix.size() != 4)
      context.Fail(matrix, "'matrix' must be 4 rows of 4 numbers");
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r) {
      const std::vector<double> row =
          ReadNumbers(matrix[static_cast<size_t>(r)], context.Child("matrix"));
      if (row.size() != 4) context.Fail(matrix, "'matrix' must be 4 rows of 4 numbers");
      for (int c = 0; c < 4; ++c) M(r, c) = row[static_cast<size_t>(c)];
    }
    const std::string why = WhyNotRigid(M);
    if (!why.empty()) context.Fail(matrix, "not a rigid transform: " + why);
    from_matrix = TransformFromMatrix(M);
  }
  const YAML::Node translation = node["translation_m"];
  const YAML::Node quaternion = node["quaternion_xyzw"];
  if (from_matrix && !translation && !quaternion) return *from_matrix;
  if (!translation || !quaternion) {
    context.Fail(node, from_matrix ? "has 'matrix' and only one of 'translation_m' and "
                                     "'quaternion_xyzw': give both (they must agree) or neither"
                                   : "needs 'matrix', or 'translation_m' and 'quaternion_xyzw'");
  }
  const std::vector<double> p = ReadNumbers(translation, context.Child("translation_m"));
  const std::vector<double> q = ReadNumbers(quaternion, context.Child("quaternion_xyzw"));
  if (p.size() != 3) context.Fail(translation, "translation_m must have 3 values");
  if (q.size() != 4) context.Fail(quaternion, "quaternion_xyzw must have 4 values");
  Eigen::Isometry3d from_parts;
  try {
    from_parts = TransformFromXyzw({p[0], p[1], p[2]}, {q[0], q[1], q[2], q[3]});
  } catch (const std::invalid_argument& e) {
    context.Fail(quaternion, e.what());
  }
  if (from_matrix) {
    // The writers give all three forms of one transform, each to the last digit, so they agree to
    // rounding; a hand edit of one form without the others is a contradiction, not a choice.
    constexpr double kAgreementM = 1e-9, kAgreementRad = 1e-9;
    const double distance_m = (from_matrix->translation() - from_parts.translation()).norm();
    const double angle_rad =
        Eigen::AngleAxisd(from_matrix->linear().transpose() * from_parts.linear()).angle();
    if (!(distance_m <= kAgreementM && angle_rad <= kAgreementRad)) {
      context.Fail(node, "'matrix' and 'translation_m'/'quaternion_xyzw' disagree (by " +
                             FormatNumber(distance_m) + " m and " + FormatNumber(angle_rad) +
                             " rad): edit all of them, or keep only one form");
    }
    return *from_matrix;
  }
  return from_parts;
}

void RejectUnknownKeys(const YAML::Node& map, const std::vector<std::string>& allowed,
                       const YamlContext& context) {
  if (!map.IsMap()) context.Fail(map, "expected a map");
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    bool known = false;
    for (const auto& name : allowed) known = known || name == key;
    if (!known) {
      std::string list;
      for (const auto& name : allowed) list += (list.empty() ? "" : ", ") + name;
      context.Fail(entry.first, "unknown key '" + key + "' (expected one of: " + list + ")");
    }
  }
}

std::string YamlNumber(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return FormatNumber(value);
}

void EmitNumbers(YAML::Emitter& out, const std::vector<double>& values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (double v : values) out << YamlNumber(v);
  out << YAML::EndSeq;
}

void EmitTransform(YAML::Emitter& out, const Eigen::Isometry3d& X) {
  out << YAML::BeginMap << YAML::Key << "matrix" << YAML::Value << YAML::BeginSeq;
  for (int r = 0; r < 4; ++r) {
    EmitNumbers(out, {X.matrix()(r, 0), X.matrix()(r, 1), X.matrix()(r, 2), X.matrix()(r, 3)});
  }
  out << YAML::EndSeq;
  const Eigen::Vector3d p = X.translation();
  const Eigen::Vector4d q = XyzwFromTransform(X);
  out << YAML::Key << "translation_m" << YAML::Value;
  EmitNumbers(out, {p.x(), p.y(), p.z()});
  out << YAML::Key << "quaternion_xyzw" << YAML::Value;
  EmitNumbers(out, {q[0], q[1], q[2], q[3]});
  out << YAML::EndMap;
}

}  // namespace rigidcal::dataset
