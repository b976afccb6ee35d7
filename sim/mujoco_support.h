#pragma once
// MuJoCo 2.2.2 at the boundary: its complaints as exceptions, models loaded from text, and the one
// conversion of its poses (row-major matrices, w-first quaternions) to Eigen.

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace rigidcal::sim {

/// A MuJoCo error or warning, or a model MuJoCo refused to load.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Installs mju_user_error and mju_user_warning handlers that throw MujocoError (idempotent,
/// thread-safe). Every function of this layer that calls MuJoCo calls this first.
void InstallMujocoHandlers();

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Compiles MJCF text, with the files it names (textures) given as bytes, through MuJoCo's virtual
/// file system: nothing is read from or written to disk. Throws MujocoError with MuJoCo's message.
ModelPtr LoadModelFromXml(const std::string& mjcf,
                          const std::map<std::string, std::vector<std::uint8_t>>& assets = {});

DataPtr MakeData(const mjModel& model);

/// Throws MujocoError when mjData recorded any warning (MuJoCo also counts warnings in
/// d->warning[], for example a bad qacc).
void ThrowOnDataWarnings(const mjData& data);

/// The pose of a frame from MuJoCo's position and w-first quaternion.
Eigen::Isometry3d PoseFromMujoco(const mjtNum* pos, const mjtNum* quat_wxyz);

/// The pose of a frame from MuJoCo's position and row-major 3 x 3 rotation (xpos/xmat, site_xmat).
Eigen::Isometry3d PoseFromMujocoFrame(const mjtNum* pos, const mjtNum* mat_row_major);

/// MJCF attribute text for a pose: pos="x y z" quat="w x y z", every number to 17 significant
/// digits so that the model MuJoCo compiles is the one described (to double round-off).
std::string MjcfPoseAttributes(const Eigen::Isometry3d& X_ParentChild);

/// Numbers as MJCF attribute text, 17 significant digits, space separated.
std::string MjcfNumbers(const std::vector<double>& values);

}  // namespace rigidcal::sim
