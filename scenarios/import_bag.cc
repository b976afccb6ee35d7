#include "scenarios/import_bag.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <sstream>

#include "calib/frames.h"
#include "calib/units.h"
#include "calib/version.h"
#include "dataset/files.h"
#include "kinematics/dvrk_kinematics.h"
#include "rig/ros/safety.h"
#include "scenarios/record_dataset.h"
#include "scenarios/recording_header.h"
#include "vision/stereo_rectification.h"

namespace rigidcal::scenarios {
namespace {

namespace rb = rig::ros_backend;

std::string JoinTopic(const std::string& prefix, const std::string& name) {
  if (!prefix.empty() && prefix.back() == '/') return prefix + name;
  return prefix + "/" + name;
}

std::string Fixed(double value, int digits = 3) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << value;
  return out.str();
}

std::string JoinReasons(const std::vector<std::string>& reasons) {
  std::string text = "the bag cannot be imported:";
  for (const std::string& reason : reasons) text += "\n  - " + reason;
  return text;
}

std::string TargetLabel(int index, int dot_count) {
  return index < dot_count ? "dot " + std::to_string(index + 1) : "above";
}

// Readings older than max_age_s when the recorder received them (the header stamp against the
// bag's receipt time), dropped as `record` refuses them; how many were dropped.
template <class Sample>
int DropStale(std::vector<Sample>& samples, double max_age_s) {
  const auto stale = [&](const Sample& s) { return s.receipt_s - s.stamp_s > max_age_s; };
  const auto before = samples.size();
  samples.erase(std::remove_if(samples.begin(), samples.end(), stale), samples.end());
  return static_cast<int>(before - samples.size());
}

struct TopicCheck {
  std::vector<std::string>* reasons;
  const bag::Recording* recording;
  // The topic's usable messages; a reason when there are none (missing, all stamped 0, all stale).
  template <class Sample>
  bool Usable(const std::string& topic, const std::vector<Sample>* samples, int stale,
              double max_age_s) {
    if (!recording->topic_types.count(topic)) {
      std::string known;
      for (const auto& [name, type] : recording->topic_types)
        known += (known.empty() ? "" : ", ") + name;
      reasons->push_back(topic +
                         ": not in the bag (its topics: " + (known.empty() ? "none" : known) + ")");
      return false;
    }
    if (samples && !samples->empty()) return true;
    const auto zero = recording->zero_stamps.find(topic);
    std::string why = topic + ": no usable message";
    if (zero != recording->zero_stamps.end())
      why += "; " + std::to_string(zero->second) + " stamped 0 (CRTK's invalid)";
    if (stale > 0) {
      why += "; " + std::to_string(stale) + " older than " + Fixed(max_age_s, 2) +
             " s when recorded (header stamp against the bag's receipt time: are the clocks "
             "synchronised?)";
    }
    if (zero == recording->zero_stamps.end() && stale == 0)
      why += " (the topic is in the bag, silent)";
    reasons->push_back(why);
    return false;
  }
};

// Gaps longer than the timeout between `from_s` and `to_s`: the topic went silent.
template <class Sample>
void CheckSilence(const std::string& topic, const std::vector<Sample>& samples, double from_s,
                  double to_s, double timeout_s, double t0, std::vector<std::string>& reasons) {
  double previous = from_s;
  for (const Sample& s : samples) {
    if (s.stamp_s < from_s) continue;
    if (s.stamp_s > to_s) break;
    if (s.stamp_s - previous > timeout_s) {
      reasons.push_back(topic + ": silent for " + Fixed(s.stamp_s - previous, 1) + " s (from " +
                        Fixed(previous - t0) + " s to " + Fixed(s.stamp_s - t0) +
                        " s after the bag's first stamp; at most " + Fixed(timeout_s, 1) +
                        " s, timing.topic_timeout_s)");
      return;
    }
    previous = s.stamp_s;
  }
  if (to_s - previous > timeout_s) {
    reasons.push_back(topic + ": silent for the last " + Fixed(to_s - previous, 1) +
                      " s of the procedure (from " + Fixed(previous - t0) +
                      " s after the bag's first stamp)");
  }
}

const bag::StampedJoints* NearestJoints(const std::vector<bag::StampedJoints>& joints,
                                        double stamp_s) {
  const bag::StampedJoints* best = nullptr;
  for (const bag::StampedJoints& j : joints) {
    if (!best || std::abs(j.stamp_s - stamp_s) < std::abs(best->stamp_s - stamp_s)) best = &j;
    if (j.stamp_s > stamp_s && best != &j) break;
  }
  return best;
}

// Why a topic's camera_info messages do not all state its first's calibration (its camera, R and
// P), or empty: the import takes one calibration for the whole recording, as a lab records one.
std::string WhyCalibrationChanges(const std::vector<bag::StampedCameraInfo>& infos, double t0) {
  const bag::StampedCameraInfo& first = infos.front();
  for (const bag::StampedCameraInfo& info : infos) {
    const CameraIntrinsics &a = first.intrinsics, &b = info.intrinsics;
    const bool same = a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy &&
                      a.cx == b.cx && a.cy == b.cy && a.distortion == b.distortion &&
                      first.R == info.R && first.P == info.P;
    if (!same) {
      return "the calibration changes during the recording (at " + Fixed(info.stamp_s - t0) +
             " s after the bag's first stamp): record one calibration per bag";
    }
  }
  return "";
}

vision::EyeCalibration EyeCalibrationOf(const bag::StampedCameraInfo& info, bool rectified) {
  return vision::EyeCalibrationOfCameraInfo(info.intrinsics, info.R, info.P, rectified);
}

// A stereo eye's image rectified as `record` rectifies it (rig/ros's live camera): rgb8 rows.
std::vector<std::uint8_t> RectifiedRgb8(const vision::StereoRectifier& rectifier,
                                        const bag::StampedImage& image, const std::string& topic,
                                        bool right) {
  std::vector<std::uint8_t> rgb = bag::Rgb8Of(image, topic);
  const cv::Mat raw(image.height, image.width, CV_8UC3, rgb.data());
  const cv::Mat out = right ? rectifier.RectifyRight(raw) : rectifier.RectifyLeft(raw);
  return std::vector<std::uint8_t>(out.datastart, out.dataend);
}

}  // namespace

ImportRefused::ImportRefused(std::vector<std::string> reasons)
    : std::runtime_error(JoinReasons(reasons)), reasons_(std::move(reasons)) {}

std::vector<StillWindow> FindStillWindows(const std::vector<bag::StampedPose>& poses,
                                          const rb::RosTiming& timing) {
  std::vector<StillWindow> windows;
  const int n = static_cast<int>(poses.size());
  if (n < 2) return windows;
  std::vector<double> intervals;
  for (int i = 1; i < n; ++i) intervals.push_back(poses[i].stamp_s - poses[i - 1].stamp_s);
  std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
  const double median_interval_s = intervals[intervals.size() / 2];
  int first = 0;
  while (first < n) {
    // Grow the run while each reading stays within the tolerances of the run's mean.
    Eigen::Vector3d sum = poses[first].X.translation();
    const Eigen::Matrix3d R_first = poses[first].X.linear();
    int end = first + 1;
    for (; end < n; ++end) {
      const Eigen::Vector3d mean = sum / (end - first);
      const double moved_m = (poses[end].X.translation() - mean).norm();
      const double turned_rad =
          Eigen::AngleAxisd(R_first.transpose() * poses[end].X.linear()).angle();
      if (moved_m > timing.still_position_m || turned_rad > timing.still_rotation_rad) break;
      sum += poses[end].X.translation();
    }
    // The growth compares each reading with the mean so far; against the run's final mean, the
    // first readings of a slow approach (or the last of a slow departure) may stray farther:
    // trim them, as `record`'s criterion is the spread about the window's own mean.
    while (end - first >= 2) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int i = first; i < end; ++i) mean += poses[i].X.translation();
      mean /= end - first;
      const double front_m = (poses[first].X.translation() - mean).norm();
      const double back_m = (poses[end - 1].X.translation() - mean).norm();
      if (std::max(front_m, back_m) <= timing.still_position_m) break;
      if (front_m >= back_m) {
        ++first;
      } else {
        --end;
      }
    }
    // Then the readings of the approach or departure that the tolerance lets through (a slow arm
    // moves well under 0.5 mm per reading) would bias the mean: trim end readings farther from
    // the mean than 5 times the run's median distance from it. For still readings with isotropic
    // noise sigma the median distance is about 1.5 sigma (Maxwell), so this cuts beyond about
    // 7.7 sigma: never a still reading, every moving one.
    while (end - first >= 4) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int i = first; i < end; ++i) mean += poses[i].X.translation();
      mean /= end - first;
      std::vector<double> distances;
      for (int i = first; i < end; ++i)
        distances.push_back((poses[i].X.translation() - mean).norm());
      std::vector<double> sorted = distances;
      std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
      const double limit_m = 5 * sorted[sorted.size() / 2];
      if (std::max(distances.front(), distances.back()) <= limit_m) break;
      if (distances.front() >= distances.back()) {
        ++first;
      } else {
        --end;
      }
    }
    const int count = end - first;
    // How long the tip was seen nowhere else: from the reading before the run (the tip was last
    // seen elsewhere then) to the run's last. `record` starts its window when it asks (after the
    // tip arrived, so after that reading) and ends it at the first reading 0.5 s later: a
    // publisher that stalls just after the tip arrived (sim-node renders a frame in its publishing
    // loop; a loaded robot computer) leaves record's window with readings over less than 0.5 s.
    // The run's first reading alone would miss such a touch; a stall at the run's end is no such
    // case (record's window ended at a reading).
    const double since_s =
        first > 0 ? poses[first].stamp_s - poses[first - 1].stamp_s : median_interval_s;
    const double span_s = poses[end - 1].stamp_s - poses[first].stamp_s + since_s;
    if (count >= timing.still_min_samples && span_s >= timing.still_window_s) {
      std::vector<Eigen::Isometry3d> readings;
      for (int i = first; i < end; ++i) readings.push_back(poses[i].X);
      const rb::StillWindow summary = rb::SummariseStillWindow(readings);
      if (summary.max_position_spread_m <= timing.still_position_m &&
          summary.max_rotation_spread_rad <= timing.still_rotation_rad) {
        StillWindow window;
        window.first = first;
        window.count = count;
        window.start_s = poses[first].stamp_s;
        window.end_s = poses[end - 1].stamp_s;
        window.complete_count = count;
        window.complete_s = window.end_s;
        for (int i = first; i < end; ++i) {
          if (poses[i].stamp_s >= poses[first].receipt_s + timing.still_window_s) {
            window.complete_count = i - first + 1;
            window.complete_s = poses[i].stamp_s;
            break;
          }
        }
        window.X_BTip_mean = summary.X_BTip_mean;
        window.max_position_spread_m = summary.max_position_spread_m;
        window.max_rotation_spread_rad = summary.max_rotation_spread_rad;
        windows.push_back(window);
      }
    }
    // The readings trimmed off the end start the next run (a departure may be the next approach).
    first = end;
  }
  return windows;
}

rig::TouchingRecord TouchingRecordOfBag(bag::BagReader& reader, const rb::RecordConfig& config,
                                        std::vector<std::string>* log,
                                        const std::vector<ProcedureEvent>* events,
                                        std::optional<RectifiedStereo>* stereo_pair) {
  const std::vector<ProcedureStep> steps = ProcedureSteps(config);
  std::map<std::string, double> event_s;  // step label: its stamp
  if (events) {
    if (std::vector<std::string> why = WhyEventsDoNotMatch(steps, *events); !why.empty())
      throw ImportRefused(why);
    for (const ProcedureEvent& e : *events) event_s[e.step] = e.stamp_s();
  }
  const rb::RosTiming& timing = config.timing;
  const rb::RosCameraConfig& camera = config.camera;
  bag::TopicSelection selection;
  std::map<std::string, std::string> cp_topic, js_topic;
  for (const rb::RosArmConfig& arm : config.arms) {
    cp_topic[arm.name] = JoinTopic(arm.prefix, arm.cp_topic);
    js_topic[arm.name] = JoinTopic(arm.prefix, "measured_js");
    selection.poses.push_back(cp_topic[arm.name]);
    selection.joints.push_back(js_topic[arm.name]);
  }
  // The ECM's move_jp commands, when the bag has them (a recording of a commanded procedure).
  const rb::RosArmConfig* ecm_config = nullptr;
  for (const rb::RosArmConfig& arm : config.arms) {
    if (arm.name == kEcm) ecm_config = &arm;
  }
  const std::string ecm_move_jp = JoinTopic(ecm_config ? ecm_config->prefix : "/ECM", "move_jp");
  selection.joints.push_back(ecm_move_jp);
  // A frame is two images: the RGB-D camera's colour and depth, or the stereo endoscope's two eyes
  // (each with its camera_info), as `record` reads them (rig/ros/ros_rig.h).
  const bool stereo = camera.stereo();
  const std::string first_topic = stereo ? camera.left_topic : camera.color_topic;
  const std::string second_topic = stereo ? camera.right_topic : camera.depth_topic;
  const std::string first_info_topic =
      stereo ? camera.left_camera_info_topic : camera.camera_info_topic;
  selection.images = {first_topic, second_topic};
  selection.camera_infos = {first_info_topic};
  if (stereo) selection.camera_infos.push_back(camera.right_camera_info_topic);
  bag::Recording recording = reader.Read(selection);

  std::vector<std::string> reasons;
  TopicCheck check{&reasons, &recording};
  auto find = [](auto& by_topic, const std::string& topic) {
    auto found = by_topic.find(topic);
    return found == by_topic.end() ? nullptr : &found->second;
  };
  std::map<std::string, int> stale;
  for (auto& [topic, samples] : recording.poses)
    stale[topic] = DropStale(samples, timing.arm_max_age_s);
  for (auto& [topic, samples] : recording.joints)
    stale[topic] = DropStale(samples, timing.arm_max_age_s);
  for (auto& [topic, samples] : recording.images)
    stale[topic] = DropStale(samples, timing.camera_max_age_s);
  for (const rb::RosArmConfig& arm : config.arms) {
    check.Usable(cp_topic[arm.name], find(recording.poses, cp_topic[arm.name]),
                 stale[cp_topic[arm.name]], timing.arm_max_age_s);
    check.Usable(js_topic[arm.name], find(recording.joints, js_topic[arm.name]),
                 stale[js_topic[arm.name]], timing.arm_max_age_s);
  }
  for (const std::string& topic : selection.images) {
    check.Usable(topic, find(recording.images, topic), stale[topic], timing.camera_max_age_s);
  }
  for (const std::string& topic : selection.camera_infos) {
    check.Usable(topic, find(recording.camera_infos, topic), 0, timing.camera_max_age_s);
  }
  if (!reasons.empty()) throw ImportRefused(reasons);

  double t0 = 1e300;
  for (const auto& [topic, samples] : recording.poses) t0 = std::min(t0, samples.front().stamp_s);
  auto say = [&](const std::string& line) {
    if (log) log->push_back(line);
  };
  auto at = [&](double stamp_s) { return Fixed(stamp_s - t0) + " s"; };
  say("times from the bag's first stamp, " + Fixed(t0, 6) + " s (UTC seconds since 1970)");
  for (const auto& [topic, count] : recording.zero_stamps) {
    say(topic + ": " + std::to_string(count) + " messages stamped 0 (CRTK's invalid) left out");
  }
  for (const auto& [topic, count] : stale) {
    if (count > 0)
      say(topic + ": " + std::to_string(count) + " messages too old when recorded left out");
  }

  // The procedure, arm by arm (the top of the header).
  const int dot_count = config.board.dot_count();
  const int targets = dot_count + 1;
  const int capture_count = 1 + static_cast<int>(config.ecm_further_jp.size());
  rig::TouchingRecord record;
  double after_s = -1e300;  // the previous arm's last touch ended here
  std::vector<StillWindow> capture_windows;
  double procedure_start_s = 0, procedure_end_s = 0;
  for (const rb::RosArmConfig& arm : config.arms) {
    const std::vector<bag::StampedPose>& poses = recording.poses.at(cp_topic[arm.name]);
    const std::vector<bag::StampedJoints>& joints = recording.joints.at(js_topic[arm.name]);
    std::vector<StillWindow> windows;
    const bool is_ecm = arm.name == kEcm;
    const int needed = targets + (is_ecm ? capture_count : 0);
    if (events) {
      // The window that holds each of this arm's steps' stamps, in the procedure's order.
      const std::vector<StillWindow> all = FindStillWindows(poses, timing);
      std::map<int, std::string> taken;  // window index: the step that took it
      for (const ProcedureStep& step : steps) {
        if (step.arm != arm.name) continue;
        const std::string label = step.Label();
        const double t = event_s.at(label);
        int found = -1, nearest = -1;
        double nearest_s = 1e300;
        for (int k = 0; k < static_cast<int>(all.size()); ++k) {
          const StillWindow& w = all[static_cast<size_t>(k)];
          if (w.start_s <= t && t <= w.end_s) found = k;
          const double away_s = std::max(w.start_s - t, t - w.end_s);
          if (away_s < nearest_s) {
            nearest_s = away_s;
            nearest = k;
          }
        }
        if (found < 0) {
          std::ostringstream why;
          why << "event '" << label << "' (stamped " << at(t) << "): in no still window of "
              << cp_topic[arm.name];
          if (nearest >= 0) {
            const StillWindow& w = all[static_cast<size_t>(nearest)];
            why << " (the nearest: " << at(w.start_s) << " to " << at(w.end_s) << ", "
                << Fixed(nearest_s) << " s away)";
          }
          if (t < poses.front().stamp_s || t > poses.back().stamp_s) {
            why << "; the arm's readings span " << at(poses.front().stamp_s) << " to "
                << at(poses.back().stamp_s)
                << ": is the guide's clock the robot's (both synchronised)?";
          }
          reasons.push_back(why.str());
          continue;
        }
        if (const auto other = taken.find(found); other != taken.end()) {
          reasons.push_back(
              "events '" + other->second + "' and '" + label + "' in the same still window of " +
              cp_topic[arm.name] + " (" + at(all[static_cast<size_t>(found)].start_s) + " to " +
              at(all[static_cast<size_t>(found)].end_s) + "): the tip did not move between them");
          continue;
        }
        taken[found] = label;
        windows.push_back(all[static_cast<size_t>(found)]);
      }
      if (static_cast<int>(windows.size()) < needed) continue;  // the reasons say why
    } else {
      bool resting_skipped = false;
      for (const StillWindow& w : FindStillWindows(poses, timing)) {
        if (w.end_s <= after_s) continue;
        if (windows.empty() && !resting_skipped && (w.first == 0 || w.start_s <= after_s)) {
          resting_skipped = true;  // at rest from before this arm's turn, until it first moves
          continue;
        }
        windows.push_back(w);
      }
    }
    if (static_cast<int>(windows.size()) < needed) {
      std::ostringstream why;
      why << arm.name << ": " << windows.size() << " still windows on " << cp_topic[arm.name]
          << (after_s > -1e299 ? " after the previous arm's last touch (" + at(after_s) + ")" : "")
          << ", the procedure needs " << needed << " (" << targets << " touches: dots 1.."
          << dot_count << " and above"
          << (is_ecm ? ", then " + std::to_string(capture_count) + " capture poses" : "")
          << "): missing ";
      std::vector<std::string> missing;
      for (int i = static_cast<int>(windows.size()); i < needed; ++i) {
        missing.push_back(i < targets ? TargetLabel(i, dot_count)
                                      : "capture " + std::to_string(i - targets));
      }
      for (size_t i = 0; i < missing.size(); ++i) why << (i ? ", " : "") << missing[i];
      if (!is_ecm) why << " (the last window found may be the arm's rest after its touches)";
      why << " (a still window: at least " << timing.still_min_samples << " readings over "
          << timing.still_window_s << " s within " << timing.still_position_m * kMmPerM
          << " mm and " << timing.still_rotation_rad * kDegPerRad << " deg; found:";
      for (const StillWindow& w : windows) why << " " << at(w.start_s) << "-" << at(w.end_s);
      why << ")";
      reasons.push_back(why.str());
      throw ImportRefused(reasons);
    }
    if (record.touches.empty()) procedure_start_s = windows.front().start_s;
    for (int i = 0; i < targets; ++i) {
      const StillWindow& w = windows[static_cast<size_t>(i)];
      rig::RecordedTouch touch;
      touch.arm = arm.name;
      touch.target = {i < dot_count ? i + 1 : 0};
      touch.measured_cp = {w.X_BTip_mean, w.end_s};
      if (const bag::StampedJoints* js = NearestJoints(joints, w.complete_s)) {
        touch.measured_js = {js->position, js->stamp_s};
      }
      record.touches.push_back(touch);
      say(arm.name + " " + touch.target.label() + ": still from " + at(w.start_s) + " to " +
          at(w.end_s) + " (" + std::to_string(w.count) + " readings, spread " +
          Fixed(w.max_position_spread_m * kMmPerM) + " mm)" +
          (events ? ", marked at " + at(event_s.at(arm.name + " " + touch.target.label())) : ""));
    }
    after_s = windows[static_cast<size_t>(targets - 1)].end_s;
    procedure_end_s = after_s;
    if (is_ecm) {
      capture_windows.assign(windows.begin() + targets, windows.begin() + needed);
      procedure_end_s = capture_windows.back().end_s;
    }
  }
  if (!reasons.empty()) throw ImportRefused(reasons);  // events in no window
  for (const rb::RosArmConfig& arm : config.arms) {
    CheckSilence(cp_topic[arm.name], recording.poses.at(cp_topic[arm.name]), procedure_start_s,
                 procedure_end_s, timing.topic_timeout_s, t0, reasons);
    CheckSilence(js_topic[arm.name], recording.joints.at(js_topic[arm.name]), procedure_start_s,
                 procedure_end_s, timing.topic_timeout_s, t0, reasons);
  }

  // The captures: the first pair of frames (colour and depth, or the two eyes) after the ECM has
  // been still for the window. The camera: the RGB-D camera's camera_info, or the stereo pair
  // rectified from each eye's (every camera_info of a topic must state its first's calibration).
  std::vector<bag::StampedImage>& firsts = recording.images.at(first_topic);
  std::vector<bag::StampedImage>& seconds = recording.images.at(second_topic);
  const std::string pair_name = stereo ? "left and right frame" : "colour and depth frame";
  for (const std::string& topic : selection.camera_infos) {
    if (const std::string why = WhyCalibrationChanges(recording.camera_infos.at(topic), t0);
        !why.empty())
      reasons.push_back(topic + ": " + why);
  }
  if (!reasons.empty()) throw ImportRefused(reasons);
  const bag::StampedCameraInfo& first_info = recording.camera_infos.at(first_info_topic).front();
  std::optional<vision::StereoRectifier> rectifier;
  if (stereo) {
    try {
      rectifier.emplace(
          EyeCalibrationOf(first_info, camera.rectified),
          EyeCalibrationOf(recording.camera_infos.at(camera.right_camera_info_topic).front(),
                           camera.rectified));
    } catch (const std::invalid_argument& e) {
      throw ImportRefused({camera.left_camera_info_topic + " and " +
                           camera.right_camera_info_topic + ": " + e.what()});
    }
    if (stereo_pair) *stereo_pair = rectifier->pair();
  }
  const CameraIntrinsics intrinsics = stereo ? rectifier->pair().left : first_info.intrinsics;
  const std::vector<bag::StampedPose>& ecm_poses = recording.poses.at(cp_topic[std::string(kEcm)]);
  const std::vector<bag::StampedJoints>& ecm_joints =
      recording.joints.at(js_topic[std::string(kEcm)]);
  // A commanded ECM (its move_jp in the bag) has arrived, as `record` counts it (rig/ros's
  // WaitArrived), at its first measured_js reading at the last command's goal (every joint within
  // the tolerances) stamped one command period or more after that command; its still window is
  // the readings stamped after that one, up to the first stamped still_window_s or more later
  // with still_min_samples readings (measured_cp). By the stamps alone, as record chooses them.
  if (const auto commands = recording.joints.find(ecm_move_jp);
      commands != recording.joints.end() && !commands->second.empty()) {
    const kinematics::ArmModel ecm_model = rb::NominalModelOf(
        std::string(kEcm), config.endoscope.value_or(kinematics::EndoscopeType::kStraight));
    auto at_goal = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& goal) {
      return rb::AtJointGoal(ecm_model, q, goal, timing.revolute_tolerance_rad,
                             timing.prismatic_tolerance_m);
    };
    // A motion's commands are a run less than still_window_s apart (one every command period):
    // record sends the next motion's only after the capture, a whole still window after the last
    // one arrived. The motion into a window is the last run that ended inside it or before it;
    // the next motion's first commands may already fall inside it, before the tip has moved
    // beyond the still tolerance.
    const std::vector<bag::StampedJoints>& all_commands = commands->second;
    for (StillWindow& w : capture_windows) {
      const bag::StampedJoints* last_command = nullptr;
      for (size_t k = 0; k < all_commands.size() && all_commands[k].stamp_s <= w.end_s; ++k) {
        const bool ends_run =
            k + 1 == all_commands.size() ||
            all_commands[k + 1].stamp_s - all_commands[k].stamp_s >= timing.still_window_s;
        if (ends_run) last_command = &all_commands[k];
      }
      if (!last_command) continue;
      const double not_before_s = last_command->stamp_s + 1 / timing.command_rate_hz;
      double arrived_s = -1;
      for (const bag::StampedJoints& js : ecm_joints) {
        if (js.stamp_s > w.end_s) break;
        if (js.stamp_s >= not_before_s && at_goal(js.position, last_command->position)) {
          arrived_s = js.stamp_s;
          break;
        }
      }
      if (arrived_s < 0) continue;  // not seen at the goal in this window: keep it whole
      int first = 0;
      while (first < static_cast<int>(ecm_poses.size()) &&
             ecm_poses[static_cast<size_t>(first)].stamp_s <= arrived_s)
        ++first;
      // The arrival may come before the still window's first reading: the joints within their
      // tolerances of the goal while the tip still settles beyond the still tolerance. record's
      // window starts at the arrival all the same (and would have refused a tip that moved).
      const int end = w.first + w.count;
      if (first + timing.still_min_samples > end) continue;  // too little left: keep it whole
      int complete = -1;
      for (int i = first; i < end; ++i) {
        if (ecm_poses[static_cast<size_t>(i)].stamp_s >= arrived_s + timing.still_window_s &&
            i - first + 1 >= timing.still_min_samples) {
          complete = i;
          break;
        }
      }
      if (complete < 0) continue;
      w.count = end - first;
      w.first = first;
      w.start_s = ecm_poses[static_cast<size_t>(first)].stamp_s;
      w.complete_count = complete - first + 1;
      w.complete_s = ecm_poses[static_cast<size_t>(complete)].stamp_s;
    }
    say(ecm_move_jp +
        ": the ECM's commands are in the bag: each capture's window counted from the ECM's "
        "arrival at its last command's goal");
  }
  std::vector<std::pair<bag::StampedImage*, bag::StampedImage*>> frames;
  for (size_t j = 0; j < capture_windows.size(); ++j) {
    const StillWindow& w = capture_windows[j];
    bag::StampedImage *first = nullptr, *second = nullptr;
    int in_window = 0;
    for (bag::StampedImage& c : firsts) {
      if (c.stamp_s < w.complete_s) continue;
      if (c.stamp_s > w.end_s) break;
      ++in_window;
      for (bag::StampedImage& d : seconds) {
        if (d.stamp_s >= w.complete_s && d.stamp_s <= w.end_s &&
            std::abs(d.stamp_s - c.stamp_s) <= camera.sync_tolerance_s) {
          second = &d;
          break;
        }
      }
      if (second) {
        first = &c;
        break;
      }
    }
    if (!first) {
      std::ostringstream why;
      why << "capture " << j << " (the ECM still from " << at(w.start_s) << " to " << at(w.end_s)
          << "): no " << pair_name << " stamped within " << camera.sync_tolerance_s * 1e3
          << " ms of each other after the ECM had been still for " << timing.still_window_s
          << " s (" << in_window << " frames on " << first_topic << " in that time"
          << (stale[first_topic] + stale[second_topic] > 0
                  ? "; frames too old when recorded were left out"
                  : "")
          << ")";
      reasons.push_back(why.str());
      continue;
    }
    // The images' size: the camera_info's (a stereo pair's raw eyes: the left camera_info's, as
    // the rectification's maps have it), the depth the colour's.
    const int width = stereo ? first_info.intrinsics.width : intrinsics.width;
    const int height = stereo ? first_info.intrinsics.height : intrinsics.height;
    if (first->width != width || first->height != height || second->width != width ||
        second->height != height) {
      reasons.push_back(
          "capture " + std::to_string(j) + ": " + (stereo ? "left " : "colour ") +
          std::to_string(first->width) + " x " + std::to_string(first->height) +
          (stereo ? ", right " : ", depth ") + std::to_string(second->width) + " x " +
          std::to_string(second->height) + " and " + first_info_topic + " " +
          std::to_string(width) + " x " + std::to_string(height) + " differ" +
          (stereo ? "" : ": the depth must be aligned to colour (" + camera.depth_topic + ")"));
      continue;
    }
    frames.emplace_back(first, second);
  }
  if (!reasons.empty()) throw ImportRefused(reasons);
  std::vector<bag::StampedImage*> wanted_firsts, wanted_seconds;
  for (auto& [c, d] : frames) {
    wanted_firsts.push_back(c);
    wanted_seconds.push_back(d);
  }
  reader.FetchImages(first_topic, wanted_firsts);
  reader.FetchImages(second_topic, wanted_seconds);
  for (size_t j = 0; j < capture_windows.size(); ++j) {
    const StillWindow& w = capture_windows[j];
    // The ECM's pose as `record` averages it: over the first still_window_s after it arrived.
    std::vector<Eigen::Isometry3d> readings;
    for (int i = w.first; i < w.first + w.complete_count; ++i)
      readings.push_back(ecm_poses[static_cast<size_t>(i)].X);
    rig::RecordedCapture capture;
    capture.id = static_cast<int>(j);
    capture.ecm_measured_cp = {rb::SummariseStillWindow(readings).X_BTip_mean, w.complete_s};
    if (const bag::StampedJoints* js = NearestJoints(ecm_joints, w.complete_s)) {
      capture.ecm_measured_js = {js->position, js->stamp_s};
    }
    capture.frame.camera = intrinsics;
    if (stereo) {
      capture.frame.rgb = RectifiedRgb8(*rectifier, *frames[j].first, first_topic, false);
      capture.frame.right_rgb = RectifiedRgb8(*rectifier, *frames[j].second, second_topic, true);
    } else {
      capture.frame.rgb = bag::Rgb8Of(*frames[j].first, first_topic);
      capture.frame.depth_mm = bag::DepthMmOf(*frames[j].second, second_topic);
    }
    capture.frame.timestamp_s = frames[j].first->stamp_s;
    frames[j].first->data.clear();
    frames[j].second->data.clear();
    record.captures.push_back(std::move(capture));
    say("capture " + std::to_string(j) + ": the ECM still from " + at(w.start_s) + " to " +
        at(w.end_s) + ", frame stamped " + at(frames[j].first->stamp_s) +
        (events
             ? ", marked at " + at(event_s.at(std::string(kEcm) + " capture " + std::to_string(j)))
             : ""));
  }
  return record;
}

dataset::Dataset ImportBags(const std::vector<std::filesystem::path>& files,
                            const rb::RecordConfig& config, const std::string& config_file,
                            const std::filesystem::path& image_dir, std::vector<std::string>* log,
                            const std::vector<ProcedureEvent>* events,
                            const std::string& events_file) {
  if (!config.endoscope) {
    throw std::invalid_argument(
        "the endoscope type is not in the import configuration: add 'endoscope: straight' (or "
        "30_up, 30_down, as "
        "the dVRK console was configured when the bag was recorded) to " +
        (config_file.empty() ? std::string("a --config file") : config_file));
  }
  const std::unique_ptr<bag::BagReader> reader = bag::OpenBags(files);
  std::optional<RectifiedStereo> stereo_pair;
  const rig::TouchingRecord record =
      TouchingRecordOfBag(*reader, config, log, events, &stereo_pair);

  dataset::Provenance provenance = {
      {"generator", "rigidcal import"},
      {"version", Version()},
      {"source_revision", SourceRevision()},
      {"date_utc", UtcNow()},
      {"config_file", config_file.empty() ? "(defaults: rig/ros/record.yaml)" : config_file}};
  provenance.emplace_back("touches_from",
                          events ? "the events marked in " + events_file + " (rigidcal guide)"
                                 : "the still windows in the procedure's order");
  for (size_t i = 0; i < files.size(); ++i) {
    provenance.emplace_back("bag." + std::to_string(i),
                            std::filesystem::absolute(files[i]).string());
  }
  for (const rb::RosArmConfig& arm : config.arms) {
    provenance.emplace_back("topic." + JoinTopic(arm.prefix, arm.cp_topic),
                            "measured_cp of " + arm.name);
    provenance.emplace_back("topic." + JoinTopic(arm.prefix, "measured_js"),
                            "measured_js of " + arm.name);
  }
  DatasetHeader data =
      RecordingHeader(config, record.captures.at(0).frame.camera, std::move(provenance));
  if (stereo_pair) data.camera_right = dataset::StereoRightOf(*stereo_pair);
  return DatasetOfRecord(record, data, image_dir);
}

}  // namespace rigidcal::scenarios
