#pragma once
// OpenCV 4.6's hand-eye solvers as further rows of the comparison (../shared/method.md, "The
// baseline"). This is the one place where OpenCV's R_gripper2base naming meets the project's
// frames:
//   gripper = K (ECM tip), base = Bk (ECM base), target = M (marker), cam = C (camera),
//   world (robot-world methods) = M.
// OpenCV 4.6 predates a 2024 fix for pairs with near-zero rotation in Tsai and for quaternion signs
// in Horaud and Daniilidis (../shared/facts.md): every solution is therefore checked against the
// motions with the same residuals as the project's own Tsai-Lenz, and reported unusable when it
// does not satisfy them.

#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "calib/hand_eye.h"

namespace rigidcal {

enum class OpenCvHandEyeMethod {
  kTsai,        ///< cv::CALIB_HAND_EYE_TSAI
  kPark,        ///< cv::CALIB_HAND_EYE_PARK
  kHoraud,      ///< cv::CALIB_HAND_EYE_HORAUD
  kAndreff,     ///< cv::CALIB_HAND_EYE_ANDREFF
  kDaniilidis,  ///< cv::CALIB_HAND_EYE_DANIILIDIS
  kShah,        ///< cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH (AX = ZB)
  kLi,          ///< cv::CALIB_ROBOT_WORLD_HAND_EYE_LI (AX = ZB)
};

/// Every OpenCV method, in the order of the comparison tables.
const std::vector<OpenCvHandEyeMethod>& AllOpenCvHandEyeMethods();

/// The result key of a method: "opencv_tsai", "opencv_park", ..., "opencv_li".
std::string_view OpenCvHandEyeKey(OpenCvHandEyeMethod method);

/// A solution is unusable when it fits the motions clearly worse than the project's own Tsai-Lenz
/// does on the same captures: a residual (rotation or translation, RMS over all pairs) above
/// kResidualRatio times Tsai-Lenz's plus a floor. All these solvers are least-squares fits of the
/// same equations, so right solutions misfit alike (by the marker-pose noise); OpenCV 4.6's faults
/// misfit by tens of degrees or, on exact data, by tenths of a degree where the right answer
/// misfits by 1e-12. The floors (0.01 degrees, 0.1 mm) only absorb round-off.
inline constexpr double kResidualRatio = 3.0;
inline constexpr double kResidualFloorRotation_rad = 0.01 * std::numbers::pi / 180.0;
inline constexpr double kResidualFloorTranslation_m = 1e-4;

/// Solves AX = XB (or AX = ZB) with OpenCV for X = X_KC. Degenerate motions (WhyMotionsDegenerate),
/// an OpenCV exception, a non-finite or non-rotation output, or residuals above the bound give an
/// unusable estimate with the reason.
HandEyeEstimate SolveHandEyeOpenCv(const HandEyeMotions& motions, OpenCvHandEyeMethod method);

}  // namespace rigidcal
