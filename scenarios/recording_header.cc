#include "scenarios/recording_header.h"

#include <ctime>

#include "dataset/files.h"
#include "kinematics/dvrk_kinematics.h"

namespace rigidcal::scenarios {

DatasetHeader RecordingHeader(const rig::ros_backend::RecordConfig& config,
                              const CameraIntrinsics& camera, dataset::Provenance provenance) {
  DatasetHeader header;
  for (const rig::ros_backend::RosArmConfig& arm : config.arms) header.arms.push_back(arm.name);
  header.board = config.board;
  // The adapter, designed along the shaft (K0), in the tip frame K of the endoscope the dVRK
  // reports the ECM with: the frame of the captures' ECM poses too.
  header.X_KA = rig::ros_backend::AdapterInEcmTip(config);
  header.ecm_endoscope = kinematics::EndoscopeTypeName(*config.endoscope);
  header.camera = camera;
  header.provenance = std::move(provenance);
  dataset::Provenance& p = header.provenance;
  const rig::ros_backend::RosCameraConfig& c = config.camera;
  if (c.stereo()) {
    p.emplace_back("topic." + c.left_topic, "sensor_msgs/Image");
    p.emplace_back("topic." + c.right_topic, "sensor_msgs/Image");
    p.emplace_back("topic." + c.left_camera_info_topic, "sensor_msgs/CameraInfo");
    p.emplace_back("topic." + c.right_camera_info_topic, "sensor_msgs/CameraInfo");
    p.emplace_back("config.camera.type", c.type);
    p.emplace_back("config.camera.rectified",
                   c.rectified ? "true (the topics' images as they are; camera_info's P)"
                               : "false (rectified by rigidcal from camera_info's K, D, R, P: "
                                 "vision/stereo_rectification.h)");
  } else {
    p.emplace_back("topic." + c.color_topic, "sensor_msgs/Image");
    p.emplace_back("topic." + c.depth_topic, "sensor_msgs/Image");
    p.emplace_back("topic." + c.camera_info_topic, "sensor_msgs/CameraInfo");
  }
  const rig::ros_backend::RosTiming& t = config.timing;
  p.emplace_back("config.timing.still_window_s", dataset::FormatNumber(t.still_window_s));
  p.emplace_back("config.timing.still_min_samples", std::to_string(t.still_min_samples));
  p.emplace_back("config.timing.still_position_m", dataset::FormatNumber(t.still_position_m));
  p.emplace_back("config.timing.still_rotation_rad", dataset::FormatNumber(t.still_rotation_rad));
  p.emplace_back("config.timing.arm_max_age_s", dataset::FormatNumber(t.arm_max_age_s));
  p.emplace_back("config.timing.camera_max_age_s", dataset::FormatNumber(t.camera_max_age_s));
  p.emplace_back("config.timing.command_rate_hz", dataset::FormatNumber(t.command_rate_hz));
  p.emplace_back("config.camera.sync_tolerance_s",
                 dataset::FormatNumber(config.camera.sync_tolerance_s));
  p.emplace_back("config.endoscope", kinematics::EndoscopeTypeName(*config.endoscope));
  const Eigen::Vector3d p_K0A = config.X_K0A.translation();
  p.emplace_back("config.adapter.p_K0A_m", dataset::FormatNumber(p_K0A.x()) + " " +
                                               dataset::FormatNumber(p_K0A.y()) + " " +
                                               dataset::FormatNumber(p_K0A.z()));
  return header;
}

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

}  // namespace rigidcal::scenarios
