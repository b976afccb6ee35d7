#pragma once
// Writing a calibration into a lab's own dVRK configuration file, by the rules of the dVRK's
// loaders (sawIntuitiveResearchKit 2.3 `mtsIntuitiveResearchKitConsole.cpp`, 2.4 `system.cpp`,
// `arm_proxy.cpp`, `base_frame.cdg`, `mtsIntuitiveResearchKitSUJFixed.cpp`; ../shared/facts.md,
// "Loading results into a dVRK"):
//   - 2.4 system files carry `"$id": "dvrk-system.schema.json"` and `"$version": "1"` and name a
//     base frame `"base_frame": {"reference_frame", "transform"}` or `{"component", "interface"}`;
//     2.3 console files have neither and use `"base-frame": {"reference-frame", ...}`. A key of the
//     other version is ignored by the loader without a word, so a file of the other version is
//     refused here.
//   - an arm entry is found by its name (a duplicate name makes the console exit) and its base
//   frame
//     is replaced as a whole (2.4 refuses a base_frame that mixes the two forms);
//   - `suj-fixed.json` needs exactly four entries named ECM, PSM1, PSM2, PSM3 (else the console
//     exits); an entry without measured_cp only warns. Each measured_cp is the arm's RCM in the
//     cart frame; the SUJ_Fixed component then gives the ECM measured_cp = cart * ECM local and
//     every PSM the base frame inverse(ECM tip in the cart) * PSM RCM in the cart: the PSMs are
//     reported relative to the ECM tip (the camera, ISI convention) and follow the ECM as it moves,
//     which is what teleoperation expects.
// The file is patched as text: only the spans replaced or inserted change, every other byte (the
// comments, the layout) stays.

#include <Eigen/Geometry>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rigidcal::scenarios {

enum class DvrkVersion {
  k2_3,  ///< console JSON, `base-frame` keys, SUJ_Fixed's file under `arm`
  k2_4,  ///< system JSON with $id / $version, `base_frame` keys, SUJ_Fixed's file under `arm_file`
};

/// Which route the base frames take (docs/exports.md: which route for which setup).
enum class DvrkSetup {
  /// A cart without setup-joint readings and the camera on the ECM: a SUJ_Fixed arm, every
  /// calibrated arm's base frame `{component: SUJ, interface: ARM}`, and suj-fixed.json.
  kSujFixed,
  /// Each arm's base frame a fixed transform in a named reference frame (the fixed-camera route
  /// passes the PSMs in the camera's frame; the plain registration passes them in the board's).
  kFixedTransforms,
};

struct DvrkPatchOptions {
  DvrkVersion version = DvrkVersion::k2_4;
  DvrkSetup setup = DvrkSetup::kSujFixed;
  /// kFixedTransforms: the reference_frame name written with each transform.
  std::string reference_frame_name = "board";
  /// kSujFixed: the file the SUJ_Fixed entry names (relative to the system file's folder, where
  /// the dVRK looks first).
  std::string suj_fixed_file = "suj-fixed.json";
  /// kSujFixed: replace an SUJ_Classic / SUJ_Si entry by SUJ_Fixed (else refused): the calibration
  /// then stands in for the setup joints' potentiometers, valid while the setup joints stay put.
  bool replace_suj = false;
  /// kSujFixed: a line for the `//` comment that heads suj-fixed.json (what wrote it, from what).
  std::string suj_fixed_comment;
};

/// One arm's base frame: for kFixedTransforms the transform written (X_RB, R the reference frame);
/// for kSujFixed the arm's RCM in the cart frame (X_WB, the board being the cart frame).
struct DvrkArmFrame {
  std::string arm;  ///< "PSM1", "PSM2", "PSM3" or "ECM"
  Eigen::Isometry3d X;
};

struct DvrkPatchResult {
  std::string text;                ///< The patched configuration file.
  std::string suj_fixed_text;      ///< kSujFixed only: suj-fixed.json; else empty.
  std::vector<std::string> notes;  ///< What changed and what was left, one line each.
};

/// A configuration file that this dVRK version cannot load as it is, or that cannot take the
/// calibration (wrong version, no arms, a duplicate or missing arm, a base frame key of the other
/// version, an SUJ that is not SUJ_Fixed without replace_suj). what(): "FILE:LINE: message".
class DvrkConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Patches the text of a dVRK 2.4 system file or 2.3 console file (`file` names it in messages).
/// `frames` are the calibrated arms; kSujFixed needs the ECM among them. Throws DvrkConfigError,
/// or jsonc::ParseError for a file that is not JSON with comments.
DvrkPatchResult PatchDvrkConfiguration(const std::string& text, const std::filesystem::path& file,
                                       const std::vector<DvrkArmFrame>& frames,
                                       const DvrkPatchOptions& options);

/// The text of suj-fixed.json: exactly the four entries ECM, PSM1, PSM2, PSM3 in that order, each
/// with `measured_cp` (4 x 4 row-major, metres) when `frames` has it, without otherwise (the
/// SUJ_Fixed loader then only warns). A leading `//` comment says what wrote it and the cart frame.
std::string SujFixedText(const std::vector<DvrkArmFrame>& frames, const std::string& comment);

/// A 4 x 4 row-major matrix as JSON text, one row a line after the first, each continuation row
/// indented by `indent` (the column of the opening bracket plus one); numbers exact (shortest
/// round-trip decimals).
std::string MatrixText(const Eigen::Isometry3d& X, const std::string& indent);

}  // namespace rigidcal::scenarios
