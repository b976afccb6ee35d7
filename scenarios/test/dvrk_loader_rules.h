#pragma once
// The dVRK's loaders' rules, restated for the tests from sawIntuitiveResearchKit's sources, so that
// an export is judged by what the console does with it, not by what rigidcal meant:
//   2.4 system.cpp       "$id" == "dvrk-system.schema.json" and "$version" == "1" (strings), else
//   exit;
//                        an arm name twice: exit
//   2.4 arm schema       an arm's keys (dvrk-system-arm.schema.json, additionalProperties false)
//   2.4 base_frame.cdg   valid(): reference_frame and a transform (not the identity) and nothing
//   else,
//                        or component and interface and nothing else (or nothing)
//   2.4 arm_proxy.cpp    SUJ_Fixed needs arm_file (no serial); component/interface connect to an
//   arm 2.3 console.cpp      "base-frame": {transform + reference-frame} or {component +
//   interface};
//                        SUJ_Fixed needs "arm" (or the deprecated "kinematic", not both)
//   SUJFixed.cpp         suj-fixed.json: exactly 4 arms, each named ECM, PSM1, PSM2 or PSM3;
//                        measured_cp a 4 x 4 when present
// The files are parsed with nlohmann::json (comments ignored): a second parser, independent of the
// patcher's own.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "calib/transform.h"

namespace rigidcal::scenarios::testing {

struct LoadedBaseFrame {
  std::string reference_frame;                 ///< Fixed form.
  std::optional<Eigen::Isometry3d> transform;  ///< Fixed form.
  std::string component, interface;            ///< Component form.
};

struct LoadedArm {
  std::string type;
  std::optional<LoadedBaseFrame> base_frame;
  std::string arm_file;  ///< SUJ_Fixed's file.
};

inline nlohmann::json ParseWithComments(const std::string& text) {
  return nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
}

inline ::testing::AssertionResult MatrixOf(const nlohmann::json& rows, Eigen::Isometry3d* X) {
  if (!rows.is_array() || rows.size() != 4)
    return ::testing::AssertionFailure() << "not 4 rows: " << rows.dump();
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r) {
    const nlohmann::json& row = rows[static_cast<size_t>(r)];
    if (!row.is_array() || row.size() != 4)
      return ::testing::AssertionFailure() << "a row is not 4 numbers: " << row.dump();
    for (int c = 0; c < 4; ++c) {
      if (!row[static_cast<size_t>(c)].is_number())
        return ::testing::AssertionFailure() << "not a number: " << row.dump();
      M(r, c) = row[static_cast<size_t>(c)].get<double>();
    }
  }
  if (const std::string why = WhyNotRigid(M, 1e-6); !why.empty())
    return ::testing::AssertionFailure() << why;
  *X = TransformFromMatrix(M, 1e-6);
  return ::testing::AssertionSuccess();
}

/// Loads a 2.4 system file (`v24`) or a 2.3 console file by the loaders' rules; the arms by name.
inline ::testing::AssertionResult LoadsAsDvrk(const std::string& text, bool v24,
                                              std::map<std::string, LoadedArm>* arms) {
  nlohmann::json root;
  try {
    root = ParseWithComments(text);
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "not JSON with comments: " << e.what();
  }
  if (v24) {
    if (!root.contains("$id") || root["$id"] != "dvrk-system.schema.json")
      return ::testing::AssertionFailure() << "no $id";
    if (!root.contains("$version") || root["$version"] != "1")
      return ::testing::AssertionFailure() << "no $version \"1\"";
  } else if (root.contains("$id") || root.contains("$version")) {
    return ::testing::AssertionFailure() << "a 2.3 console file with $id/$version";
  }
  const std::set<std::string> arm_keys_24 = {
      "name",       "type",      "serial",     "IO",
      "name_on_IO", "arm_file",  "simulation", "base_frame",
      "period",     "IO_file",   "PID_file",   "IO_gripper_file",
      "PID_period", "component", "interface",  "skip_ROS_bridge"};
  const char* base_key = v24 ? "base_frame" : "base-frame";
  const char* reference_key = v24 ? "reference_frame" : "reference-frame";
  for (const nlohmann::json& arm : root.at("arms")) {
    const std::string name = arm.at("name");
    if (arms->count(name))
      return ::testing::AssertionFailure() << "arm " << name << " twice: the console exits";
    LoadedArm loaded;
    loaded.type = arm.value("type", "");
    for (const auto& [key, value] : arm.items()) {
      if (v24 && !arm_keys_24.count(key))
        return ::testing::AssertionFailure() << name << ": key " << key << " unknown to 2.4";
      if (!v24 && key == "base_frame")
        return ::testing::AssertionFailure() << name << ": 2.4's base_frame in a 2.3 file";
    }
    if (arm.contains(base_key)) {
      const nlohmann::json& b = arm[base_key];
      LoadedBaseFrame frame;
      for (const auto& [key, value] : b.items()) {
        if (key != reference_key && key != "transform" && key != "component" &&
            key != "interface") {
          return ::testing::AssertionFailure() << name << ": unknown base frame key " << key;
        }
      }
      frame.reference_frame = b.value(reference_key, "");
      frame.component = b.value("component", "");
      frame.interface = b.value("interface", "");
      if (b.contains("transform")) {
        Eigen::Isometry3d X;
        if (auto ok = MatrixOf(b["transform"], &X); !ok)
          return ok << " (" << name << "'s transform)";
        frame.transform = X;
      }
      const bool fixed = !frame.reference_frame.empty() && frame.transform &&
                         !frame.transform->isApprox(Eigen::Isometry3d::Identity(), 0) &&
                         frame.component.empty() && frame.interface.empty();
      const bool component = frame.reference_frame.empty() && !frame.transform &&
                             !frame.component.empty() && !frame.interface.empty();
      if (!fixed && !component)
        return ::testing::AssertionFailure()
               << name << ": base frame neither fixed nor component: " << b.dump();
      loaded.base_frame = frame;
    }
    if (loaded.type == "SUJ_Fixed") {
      const char* file_key = v24 ? "arm_file" : "arm";
      if (!v24 && arm.contains("arm") && arm.contains("kinematic"))
        return ::testing::AssertionFailure() << "arm and kinematic";
      loaded.arm_file = arm.value(file_key, arm.value("kinematic", ""));
      if (loaded.arm_file.empty())
        return ::testing::AssertionFailure() << name << ": SUJ_Fixed without its file";
    }
    (*arms)[name] = loaded;
  }
  for (const auto& [name, arm] : *arms) {
    if (!arm.base_frame || arm.base_frame->component.empty()) continue;
    const auto provider = arms->find(arm.base_frame->component);
    if (provider == arms->end())
      return ::testing::AssertionFailure()
             << name << ": base frame from a component that is not an arm";
    if (provider->second.type == "SUJ_Fixed") {
      static const std::set<std::string> interfaces = {"ECM", "PSM1", "PSM2", "PSM3"};
      if (!interfaces.count(arm.base_frame->interface))
        return ::testing::AssertionFailure()
               << name << ": no SUJ interface " << arm.base_frame->interface;
    }
  }
  return ::testing::AssertionSuccess();
}

/// Loads suj-fixed.json by SUJFixed::Configure's rules: the measured_cp of each arm that has one.
inline ::testing::AssertionResult LoadsAsSujFixed(
    const std::string& text, std::map<std::string, Eigen::Isometry3d>* measured_cp) {
  nlohmann::json root;
  try {
    root = ParseWithComments(text);
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "not JSON with comments: " << e.what();
  }
  const nlohmann::json& arms = root["arms"];
  if (!arms.is_array() || arms.size() != 4)
    return ::testing::AssertionFailure() << "not exactly 4 SUJ arms: the console exits";
  std::set<std::string> names;
  for (const nlohmann::json& arm : arms) {
    const std::string name = arm.value("name", "");
    if (name != "ECM" && name != "PSM1" && name != "PSM2" && name != "PSM3") {
      return ::testing::AssertionFailure()
             << "incorrect arm name for SUJ \"" << name << "\": the console exits";
    }
    if (!names.insert(name).second) return ::testing::AssertionFailure() << name << " twice";
    if (arm.contains("measured_cp")) {
      Eigen::Isometry3d X;
      if (auto ok = MatrixOf(arm["measured_cp"], &X); !ok) return ok << " (" << name << ")";
      (*measured_cp)[name] = X;
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace rigidcal::scenarios::testing
