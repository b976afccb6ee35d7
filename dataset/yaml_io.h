#pragma once
// Reading and writing the project's YAML files (yaml-cpp), with messages that name the file, the
// line and the key. A transform T is a map with `matrix` (4 x 4 row-major, metres) or with
// `translation_m` and `quaternion_xyzw` (ROS order); readers accept either, writers write all three.

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

namespace rigidcal::dataset {

/// Parses a YAML file; throws InputError for a missing file or a syntax error (with its line).
YAML::Node LoadYamlFile(const std::filesystem::path& file);

/// Context for messages: the file a node came from and the dotted key path that reached it.
struct YamlContext {
  std::filesystem::path file;
  std::string key;

  YamlContext Child(const std::string& name) const { return {file, key.empty() ? name : key + "." + name}; }
  /// Throws InputError at the node's line: "FILE:LINE: KEY: message".
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& message) const;
};

/// The child `name` of a map, which must exist; throws naming the key.
YAML::Node Require(const YAML::Node& map, const std::string& name, const YamlContext& context);

double ReadNumber(const YAML::Node& node, const YamlContext& context);
int ReadInteger(const YAML::Node& node, const YamlContext& context);
std::string ReadString(const YAML::Node& node, const YamlContext& context);
std::vector<double> ReadNumbers(const YAML::Node& node, const YamlContext& context);
Eigen::Isometry3d ReadTransform(const YAML::Node& node, const YamlContext& context);

/// Throws when `map` has a key not in `allowed` (catches misspelt settings).
void RejectUnknownKeys(const YAML::Node& map, const std::vector<std::string>& allowed,
                       const YamlContext& context);

/// A number as YAML text: the shortest exact decimal, or .nan / .inf / -.inf.
std::string YamlNumber(double value);

/// Emits a transform as a map with `matrix`, `translation_m` and `quaternion_xyzw`.
void EmitTransform(YAML::Emitter& out, const Eigen::Isometry3d& X);

/// Emits a flow sequence of numbers.
void EmitNumbers(YAML::Emitter& out, const std::vector<double>& values);

}  // namespace rigidcal::dataset
