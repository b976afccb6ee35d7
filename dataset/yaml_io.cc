#include "dataset/yaml_io.h"

#include <charconv>
#include <cmath>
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

}  // namespace

YAML::Node LoadYamlFile(const std::filesystem::path& file) {
  const std::string text = ReadTextFile(file);
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) throw InputError(file, 0, "expected a YAML map at the top level");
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
  if (result.ec != std::errc() || result.ptr != text.data() + text.size() || !std::isfinite(value)) {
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
  if (!node.IsMap()) context.Fail(node, "expected a transform (a map with 'matrix' or 'translation_m' and 'quaternion_xyzw')");
  if (const YAML::Node matrix = node["matrix"]) {
    if (!matrix.IsSequence() || matrix.size() != 4) context.Fail(matrix, "'matrix' must be 4 rows of 4 numbers");
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r) {
      const std::vector<double> row = ReadNumbers(matrix[static_cast<size_t>(r)], context.Child("matrix"));
      if (row.size() != 4) context.Fail(matrix, "'matrix' must be 4 rows of 4 numbers");
      for (int c = 0; c < 4; ++c) M(r, c) = row[static_cast<size_t>(c)];
    }
    const std::string why = WhyNotRigid(M);
    if (!why.empty()) context.Fail(matrix, "not a rigid transform: " + why);
    return TransformFromMatrix(M);
  }
  const std::vector<double> p = ReadNumbers(Require(node, "translation_m", context), context.Child("translation_m"));
  const std::vector<double> q = ReadNumbers(Require(node, "quaternion_xyzw", context), context.Child("quaternion_xyzw"));
  if (p.size() != 3) context.Fail(node["translation_m"], "translation_m must have 3 values");
  if (q.size() != 4) context.Fail(node["quaternion_xyzw"], "quaternion_xyzw must have 4 values");
  try {
    return TransformFromXyzw({p[0], p[1], p[2]}, {q[0], q[1], q[2], q[3]});
  } catch (const std::invalid_argument& e) {
    context.Fail(node["quaternion_xyzw"], e.what());
  }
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
