#include "sim/mujoco_support.h"

#include <cstdio>
#include <cstring>
#include <mutex>
#include <sstream>

namespace rigidcal::sim {
namespace {

[[noreturn]] void ThrowError(const char* message) {
  throw MujocoError(std::string("MuJoCo error: ") + message);
}

void ThrowWarning(const char* message) {
  throw MujocoError(std::string("MuJoCo warning: ") + message);
}

std::string Number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    // MuJoCo calls these instead of exiting (errors) or printing (warnings). Throwing through its C
    // frames is sound on the x86-64 and AArch64 Linux ABIs, whose unwind tables cover C code.
    mju_user_error = ThrowError;
    mju_user_warning = ThrowWarning;
  });
}

ModelPtr LoadModelFromXml(const std::string& mjcf,
                          const std::map<std::string, std::vector<std::uint8_t>>& assets) {
  InstallMujocoHandlers();
  auto vfs = std::make_unique<mjVFS>();  // about 2 MB of file-name tables: not on the stack
  mj_defaultVFS(vfs.get());
  auto add = [&](const std::string& name, const void* bytes, size_t size) {
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(size)) != 0) {
      mj_deleteVFS(vfs.get());
      throw MujocoError("cannot add '" + name + "' to MuJoCo's virtual file system");
    }
    const int index = mj_findFileVFS(vfs.get(), name.c_str());
    std::memcpy(vfs->filedata[index], bytes, size);
  };
  const std::string model_name = "rigidcal_model.xml";
  add(model_name, mjcf.data(), mjcf.size());
  for (const auto& [name, bytes] : assets) add(name, bytes.data(), bytes.size());
  char error[1024] = "";
  mjModel* model = nullptr;
  try {
    // One load at a time in the process: MuJoCo 2.2.2's XML loader keeps the last model in a
    // global (for mj_saveLastXML), and its documentation does not promise it is thread-safe; the
    // sweeps build simulators in several threads at once.
    static std::mutex load_mutex;
    const std::lock_guard<std::mutex> lock(load_mutex);
    model = mj_loadXML(model_name.c_str(), vfs.get(), error, sizeof error);
  } catch (...) {
    mj_deleteVFS(vfs.get());
    throw;
  }
  mj_deleteVFS(vfs.get());
  if (model == nullptr) throw MujocoError(std::string("MuJoCo cannot load the model: ") + error);
  if (error[0] != '\0') {
    mj_deleteModel(model);
    throw MujocoError(std::string("MuJoCo warned while loading the model: ") + error);
  }
  return ModelPtr(model);
}

DataPtr MakeData(const mjModel& model) {
  InstallMujocoHandlers();
  mjData* data = mj_makeData(&model);
  if (data == nullptr) throw MujocoError("mj_makeData failed");
  return DataPtr(data);
}

void ThrowOnDataWarnings(const mjData& data) {
  for (int i = 0; i < mjNWARNING; ++i) {
    if (data.warning[i].number > 0) {
      std::ostringstream message;
      message << "MuJoCo recorded warning " << i << " (" << data.warning[i].number
              << " times, last info " << data.warning[i].lastinfo << ")";
      throw MujocoError(message.str());
    }
  }
}

Eigen::Isometry3d PoseFromMujoco(const mjtNum* pos, const mjtNum* quat_wxyz) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(quat_wxyz[0], quat_wxyz[1], quat_wxyz[2], quat_wxyz[3])
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  return X;
}

Eigen::Isometry3d PoseFromMujocoFrame(const mjtNum* pos, const mjtNum* mat_row_major) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(mat_row_major);
  X.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  return X;
}

std::string MjcfNumbers(const std::vector<double>& values) {
  std::string text;
  for (size_t i = 0; i < values.size(); ++i) text += (i ? " " : "") + Number(values[i]);
  return text;
}

std::string MjcfPoseAttributes(const Eigen::Isometry3d& X_ParentChild) {
  Eigen::Quaterniond q(X_ParentChild.linear());
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d p = X_ParentChild.translation();
  return "pos=\"" + MjcfNumbers({p.x(), p.y(), p.z()}) + "\" quat=\"" +
         MjcfNumbers({q.w(), q.x(), q.y(), q.z()}) + "\"";
}

}  // namespace rigidcal::sim
