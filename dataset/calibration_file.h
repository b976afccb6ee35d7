#pragma once
// The calibration result file (`rigidcal calibrate -o calibration.yaml`; docs/dataset-format.md):
//   format: rigidcal-calibration, version: 1
//   meta:      what made it: program version, source revision, dataset, options, dataset provenance
//   arms:      <ARM>: {X_WB: T, method: M, by_method: {<method>: {usable, reason, X_WB,
//   diagnostics}}} camera:    {X_WC: T, usable, reason, diagnostics}         (the board in the
//   camera, capture 0) hand_eye:  <method>: {usable, reason, X_KC: T, diagnostics}
// A method that could not be used stays in the file with usable: false and its reason.

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "dataset/dataset.h"

namespace rigidcal::dataset {

inline constexpr const char* kCalibrationFormatName = "rigidcal-calibration";
inline constexpr int kCalibrationFormatVersion = 1;

/// A diagnostic value as written: a flag, a count, a measurement (its unit in its key) or a text.
using DiagnosticValue = std::variant<bool, int, double, std::string>;
using Diagnostics = std::vector<std::pair<std::string, DiagnosticValue>>;

/// One estimate of one transform by one method.
struct Estimate {
  bool usable = false;
  std::string reason;                  ///< Why not usable; empty when usable.
  std::optional<Eigen::Isometry3d> X;  ///< Absent when the method produced nothing.
  Diagnostics diagnostics;
};

/// An ordered map (insertion order is the order of the tables).
template <class T>
using Named = std::vector<std::pair<std::string, T>>;

template <class T>
const T* Find(const Named<T>& named, const std::string& key) {
  for (const auto& [name, value] : named) {
    if (name == key) return &value;
  }
  return nullptr;
}

/// The estimates of one transform by every method, and the method selected for use.
struct EstimatesByMethod {
  std::string method;  ///< The selected method (whose X is written beside by_method).
  Named<Estimate> by_method;

  const Estimate* Selected() const { return Find(by_method, method); }
};

struct CalibrationFile {
  Provenance meta;
  Named<EstimatesByMethod> arms;            ///< X is X_WB, the arm's base in the board frame.
  std::optional<EstimatesByMethod> camera;  ///< X is X_WC, the camera in W at capture 0.
  Named<Estimate> hand_eye;                 ///< X is X_KC.
};

/// The YAML text of a calibration file.
std::string CalibrationYamlText(const CalibrationFile& calibration);

/// Reads a calibration file; throws InputError for anything it does not know (an unknown key or
/// version), a missing section (a file cut short), a selected transform that differs from its
/// method's estimate, or a malformed value.
CalibrationFile ReadCalibrationFile(const std::filesystem::path& file);

}  // namespace rigidcal::dataset
