#pragma once
// What a dataset recorded from a dVRK's ROS topics says of its cell, whether `rigidcal record`
// recorded it live or `rigidcal import` read it from a bag: the one place that turns a recording
// configuration (rig/ros/record_config.h) into a dataset header and its provenance.

#include <string>

#include "calib/camera_model.h"
#include "dataset/dataset.h"
#include "rig/ros/record_config.h"
#include "scenarios/record_dataset.h"

namespace rigidcal::scenarios {

/// The header of a recording made with `config`: the arms, the board, the adapter in the
/// configured endoscope's tip frame (rig::ros_backend::AdapterInEcmTip) and that endoscope's name,
/// the camera's intrinsics (a stereo endoscope's: its rectified left eye; the caller adds the
/// right, camera_right), and as provenance `provenance` (the caller's: generator, version, date,
/// the topics it read) followed by the camera's topics and every knob of the configuration that
/// shaped the recording (config.timing.*, config.camera.sync_tolerance_s, a stereo camera's
/// config.camera.type and .rectified, config.endoscope, config.adapter.p_K0A_m). `config` must be
/// valid (WhyRecordConfigInvalid) and name its endoscope.
DatasetHeader RecordingHeader(const rig::ros_backend::RecordConfig& config,
                              const CameraIntrinsics& camera, dataset::Provenance provenance);

/// Now in UTC, as provenance's date_utc: "YYYY-MM-DDTHH:MM:SSZ".
std::string UtcNow();

}  // namespace rigidcal::scenarios
