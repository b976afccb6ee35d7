#include "rig/rig.h"

#include <numbers>
#include <sstream>
#include <utility>

namespace rigidcal::rig {
namespace {

std::string UnreachableMessage(const std::string& arm, const std::string& target,
                               double position_residual_m, double orientation_residual_rad,
                               const std::string& why) {
  std::ostringstream message;
  message << arm << " cannot reach " << target << ": best attempt misses by "
          << position_residual_m * 1e3 << " mm and "
          << orientation_residual_rad * 180 / std::numbers::pi << " deg";
  if (!why.empty()) message << " (" << why << ")";
  return message.str();
}

}  // namespace

UnreachableError::UnreachableError(std::string arm, std::string target, double position_residual_m,
                                   double orientation_residual_rad, const std::string& why)
    : std::runtime_error(
          UnreachableMessage(arm, target, position_residual_m, orientation_residual_rad, why)),
      arm_(std::move(arm)),
      target_(std::move(target)),
      position_residual_m_(position_residual_m),
      orientation_residual_rad_(orientation_residual_rad) {}

}  // namespace rigidcal::rig
