// The import's still windows and its refusals on a synthetic recording of the procedure: the
// streams a dVRK and a RealSense publish (arms at 100 Hz with a few micrometres of reading noise,
// frames at 2 Hz), built here with known dwell times and positions. The real format end to end is
// tests/ros_bag_import.sh (rosbag record against rigidcal sim-node).
#include "scenarios/import_bag.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <random>

#include "vision/stereo_rectification.h"

namespace rigidcal::scenarios {
namespace {

namespace rb = rig::ros_backend;

constexpr double kArmPeriodS = 0.01;
constexpr double kCameraPeriodS = 0.5;
// The dVRK's reading noise at the tip: about one encoder count, 2 micrometres (the ROS end-to-end
// test's figure); far inside the 0.5 mm still tolerance.
constexpr double kNoiseM = 2e-6;

// One arm's dwells (where the tip rests, from when to when); between dwells it moves in a
// straight line at constant speed (a jump when two dwells touch).
struct Dwell {
  Eigen::Vector3d p;
  double from_s, to_s;
};

class SyntheticBag : public bag::BagReader {
 public:
  bag::Recording recording;
  bag::Recording Read(const bag::TopicSelection&) override { return recording; }
  void FetchImages(const std::string& topic,
                   const std::vector<bag::StampedImage*>& images) override {
    for (bag::StampedImage* image : images) {
      image->data.assign(static_cast<size_t>(image->step) * image->height,
                         topic.find("depth") != std::string::npos ? 1 : 7);
    }
  }
};

class ImportBagTest : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = rb::DefaultRecordConfig();
    config_.endoscope = kinematics::EndoscopeType::kStraight;
    // PSM1 rests 1 s, touches 9 targets 0.6 s each (jumps, as the simulated hands place a tip),
    // then parks (a 2 s motion); PSM2 likewise after it; the ECM then touches and moves through
    // 5 capture poses, 1 s motions and 1.2 s dwells.
    double t = 1;
    for (const std::string arm : {"PSM1", "PSM2", "ECM"}) {
      std::vector<Dwell>& dwells = dwells_[arm];
      dwells.push_back({Eigen::Vector3d(0, 0, -0.1), 0, t});
      for (int i = 0; i < 9; ++i) {
        dwells.push_back(
            {Eigen::Vector3d(0.05 * std::cos(i), 0.05 * std::sin(i), -0.15 + 0.03 * (i == 8)), t,
             t + 0.6});
        t += 0.6;
      }
      const double park_start = t;
      t += 2;
      dwells.push_back({Eigen::Vector3d(0.1, 0.1, -0.05), t, 1e9});
      if (arm == "ECM") {
        dwells.pop_back();
        for (int j = 0; j < 5; ++j) {
          t = park_start + 1 + 2.2 * j;
          dwells.push_back({Eigen::Vector3d(0.01 * j, -0.01 * j, -0.12), t, t + 1.2});
        }
        t += 1.2;
      }
    }
    end_s_ = t + 1;
  }

  // The streams of the dwells: every arm reading and every frame.
  void Build() {
    std::mt19937 random(17);
    std::normal_distribution<double> noise(0, kNoiseM);
    for (const auto& [arm, dwells] : dwells_) {
      const std::string cp = "/" + arm + "/local/measured_cp", js = "/" + arm + "/measured_js";
      bag_.recording.topic_types[cp] = "geometry_msgs/PoseStamped";
      bag_.recording.topic_types[js] = "sensor_msgs/JointState";
      for (double t = 0; t < end_s_; t += kArmPeriodS) {
        const double stamp = 1000 + t;
        Eigen::Vector3d p = dwells.back().p;
        for (size_t k = 0; k < dwells.size(); ++k) {
          if (t < dwells[k].from_s) {  // moving from dwell k-1 to dwell k
            const Dwell& a = dwells[k - 1];
            const double s = (t - a.to_s) / (dwells[k].from_s - a.to_s);
            p = a.p + s * (dwells[k].p - a.p);
            break;
          }
          if (t <= dwells[k].to_s) {
            p = dwells[k].p;
            break;
          }
        }
        bag::StampedPose pose{stamp, stamp + 0.001, Eigen::Isometry3d::Identity()};
        pose.X.translation() = p + Eigen::Vector3d(noise(random), noise(random), noise(random));
        bag_.recording.poses[cp].push_back(pose);
        bag_.recording.joints[js].push_back(
            {stamp, stamp + 0.001, Eigen::VectorXd::Zero(arm == "ECM" ? 4 : 6)});
      }
    }
    // The camera's two streams: the RGB-D camera's colour and depth, or the stereo endoscope's
    // two eyes (config_.camera.type stereo), each eye with its camera_info.
    const bool stereo = config_.camera.stereo();
    const std::string first = stereo ? config_.camera.left_topic : config_.camera.color_topic;
    const std::string second = stereo ? config_.camera.right_topic : config_.camera.depth_topic;
    bag_.recording.topic_types[first] = bag_.recording.topic_types[second] = "sensor_msgs/Image";
    int ordinal = 0;
    // Frames every 0.5 s at 0.253 s past the arm readings' grid: never within a reading interval of
    // a window's completion (the dwells start on whole 0.1 s), so the expected frame is clear.
    for (double t = 0.253; t < end_s_; t += kCameraPeriodS, ++ordinal) {
      bag::StampedImage c{1000 + t, 1000 + t + 0.1, 4, 3, "rgb8", false, 12, {}, ordinal};
      bag::StampedImage d{1000 + t, 1000 + t + 0.1, 4, 3, "16UC1", false, 8, {}, ordinal};
      if (stereo) d = c;
      bag_.recording.images[first].push_back(c);
      bag_.recording.images[second].push_back(d);
    }
    CameraIntrinsics camera;
    camera.width = 4;
    camera.height = 3;
    camera.fx = camera.fy = 3;
    camera.cx = 2;
    camera.cy = 1.5;
    if (!stereo) {
      bag_.recording.topic_types[config_.camera.camera_info_topic] = "sensor_msgs/CameraInfo";
      bag_.recording.camera_infos[config_.camera.camera_info_topic].push_back({1000, 1000, camera});
      return;
    }
    // A rectified pair's camera_info (as sim-node publishes it): K = P's 3 x 3 part, R = I, and
    // the right eye's P[0][3] = Tx = -fx B, B = 4.3 mm.
    for (const bool right : {false, true}) {
      bag::StampedCameraInfo info{1000, 1000, camera};
      info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
      info.P = {3, 0, 2, right ? -3 * kBaselineM : 0, 0, 3, 1.5, 0, 0, 0, 1, 0};
      const std::string& topic =
          right ? config_.camera.right_camera_info_topic : config_.camera.left_camera_info_topic;
      bag_.recording.topic_types[topic] = "sensor_msgs/CameraInfo";
      bag_.recording.camera_infos[topic].push_back(info);
    }
  }

  static constexpr double kBaselineM = 0.0043;

  std::vector<std::string> Refusal() {
    try {
      TouchingRecordOfBag(bag_, config_);
    } catch (const ImportRefused& e) {
      return e.reasons();
    }
    ADD_FAILURE() << "the bag was imported";
    return {};
  }

  static bool Mentions(const std::vector<std::string>& reasons, const std::string& text) {
    for (const std::string& r : reasons) {
      if (r.find(text) != std::string::npos) return true;
    }
    return false;
  }

  rb::RecordConfig config_;
  std::map<std::string, std::vector<Dwell>> dwells_;
  double end_s_ = 0;
  SyntheticBag bag_;
};

TEST_F(ImportBagTest, FindsEveryDwellAsAStillWindow) {
  Build();
  const auto windows =
      FindStillWindows(bag_.recording.poses.at("/PSM1/local/measured_cp"), config_.timing);
  // The rest, 9 touches, the parked rest.
  ASSERT_EQ(windows.size(), 11u);
  for (int i = 1; i <= 9; ++i) {
    const Dwell& dwell = dwells_["PSM1"][static_cast<size_t>(i)];
    // Start and end within one reading of the dwell's (a reading on the boundary belongs to either).
    EXPECT_NEAR(windows[static_cast<size_t>(i)].start_s - 1000, dwell.from_s, kArmPeriodS + 1e-9);
    EXPECT_NEAR(windows[static_cast<size_t>(i)].end_s - 1000, dwell.to_s, kArmPeriodS + 1e-9);
    // The mean of ~60 readings of 2 um noise: within 2 um (over 5 sigma of the mean's 0.26 um
    // per axis).
    EXPECT_LT((windows[static_cast<size_t>(i)].X_BTip_mean.translation() - dwell.p).norm(), 2e-6);
    EXPECT_NEAR(
        windows[static_cast<size_t>(i)].complete_s - windows[static_cast<size_t>(i)].start_s,
        config_.timing.still_window_s, kArmPeriodS + 1e-9);
  }
}

TEST_F(ImportBagTest, ADwellShorterThanTheStillWindowIsNone) {
  Build();
  config_.timing.still_window_s = 0.7;  // the touches dwell 0.6 s
  const auto windows =
      FindStillWindows(bag_.recording.poses.at("/PSM1/local/measured_cp"), config_.timing);
  EXPECT_EQ(windows.size(), 2u);  // the rest and the parked rest
}

// A publisher that stalls just after the tip arrived (sim-node renders a frame in its publishing
// loop; the CI run where an import missed a touch had 63 ms of no reading there): `record` started
// its window when it asked, inside the stall, and ended it 0.5 s later at a reading, so its window
// holds readings over less than 0.5 s. The import credits the stall, the time since the tip was
// last seen elsewhere; a stall at a dwell's end it does not (record's window ended at a reading).
TEST_F(ImportBagTest, AStallOfThePublisherAsTheTipArrivesIsCreditedNotOneAsItLeaves) {
  Build();
  config_.timing.still_window_s = 0.55;  // the touches dwell 0.6 s
  std::vector<bag::StampedPose> poses = bag_.recording.poses.at("/PSM1/local/measured_cp");
  const Dwell& third = dwells_["PSM1"][3];
  auto stall = [&](double from_s, double to_s) {
    std::vector<bag::StampedPose> kept;
    for (const bag::StampedPose& p : poses) {
      if (p.stamp_s - 1000 < from_s || p.stamp_s - 1000 >= to_s) kept.push_back(p);
    }
    return kept;
  };
  // 90 ms with no reading from the tip's arrival: the readings span 0.51 s, the dwell 0.6 s.
  const auto arrival = FindStillWindows(stall(third.from_s, third.from_s + 0.09), config_.timing);
  ASSERT_EQ(arrival.size(), 11u);
  EXPECT_NEAR(arrival[3].start_s - 1000, third.from_s + 0.09, kArmPeriodS + 1e-9);
  // The same stall before the tip leaves: the readings the tip was seen at span 0.51 s.
  const auto departure = FindStillWindows(stall(third.to_s - 0.09, third.to_s), config_.timing);
  EXPECT_EQ(departure.size(), 10u);
}

TEST_F(ImportBagTest, TakesTheTouchesInTheProceduresOrderAndTheFirstFrameAfterTheStillWindow) {
  Build();
  std::vector<std::string> log;
  const rig::TouchingRecord record = TouchingRecordOfBag(bag_, config_, &log);
  ASSERT_EQ(record.touches.size(), 27u);
  for (size_t k = 0; k < 27; ++k) {
    const std::string arm = k < 9 ? "PSM1" : k < 18 ? "PSM2" : "ECM";
    EXPECT_EQ(record.touches[k].arm, arm);
    EXPECT_EQ(record.touches[k].target.dot, k % 9 == 8 ? 0 : static_cast<int>(k % 9) + 1);
    EXPECT_LT(
        (record.touches[k].measured_cp.X_BTip.translation() - dwells_[arm][k % 9 + 1].p).norm(),
        2e-6);
  }
  ASSERT_EQ(record.captures.size(), 5u);
  for (size_t j = 0; j < 5; ++j) {
    const Dwell& dwell = dwells_["ECM"][10 + j];
    // The first frame stamped after the ECM has been still for 0.5 s (the reading after that).
    const double after_s = dwell.from_s + config_.timing.still_window_s + kArmPeriodS;
    const double expected_s =
        0.253 + kCameraPeriodS * std::ceil((after_s - 0.253) / kCameraPeriodS);
    EXPECT_NEAR(record.captures[j].frame.timestamp_s - 1000, expected_s, 1e-6) << "capture " << j;
    EXPECT_LT((record.captures[j].ecm_measured_cp.X_BTip.translation() - dwell.p).norm(), 3e-6);
    EXPECT_EQ(record.captures[j].frame.rgb.size(), 36u);
    EXPECT_EQ(record.captures[j].frame.depth_mm.size(), 12u);
  }
  EXPECT_EQ(log.size(), 33u);  // the bag's first stamp, a line per touch and per capture
}

// With the ECM's move_jp in the bag, each capture is record's by the stamps alone (rig/ros's
// WaitArrived, measured_cp, capture_after): the window starts after the first measured_js reading
// at the last command's goal one command period after it (not at the first still reading), is
// complete at the first reading 0.5 s after that, and the frame is the first stamped at or after
// that reading's stamp, however late the recorder received it. Each capture gets two frames of
// its own: one stamped exactly at the completing reading (taken), one just before (not). The next
// motion's first command falls inside the window, as it does when record sends it.
TEST_F(ImportBagTest, WithTheEcmsCommandsTakesRecordsWindowAndFrameByTheirStamps) {
  Build();
  const std::string commands = "/ECM/move_jp", js = "/ECM/measured_js";
  bag_.recording.topic_types[commands] = "sensor_msgs/JointState";
  std::vector<bag::StampedJoints>& ecm_js = bag_.recording.joints[js];
  std::vector<bag::StampedPose>& ecm_cp = bag_.recording.poses["/ECM/local/measured_cp"];
  const Eigen::Vector4d goal(0.1, -0.1, 0.05, 0.2);
  std::vector<double> expected_frame_s;
  for (size_t j = 0; j < 5; ++j) {
    const Dwell& dwell = dwells_["ECM"][10 + j];
    // The last command 0.135 s into the dwell (the commanded motion's steps stamped before it);
    // the arm reads its goal from 0.2 s into the dwell, off it by 2 mrad before.
    const double last_command_s = 1000 + dwell.from_s + 0.135;
    for (int k = 10; k >= 0; --k) {
      bag_.recording.joints[commands].push_back(
          {last_command_s - k * 0.02, last_command_s - k * 0.02 + 0.001, goal});
    }
    // The next motion's first command 10 ms before the tip leaves (still inside this window).
    for (int k = 0; j < 4 && k < 5; ++k) {
      const double at_s = 1000 + dwell.to_s - 0.01 + k * 0.02;
      bag_.recording.joints[commands].push_back({at_s, at_s + 0.001, goal * 1.01});
    }
    double arrived_s = 0;
    for (bag::StampedJoints& reading : ecm_js) {
      if (reading.stamp_s < 1000 + dwell.from_s || reading.stamp_s > 1000 + dwell.to_s) continue;
      const bool at_goal = reading.stamp_s >= 1000 + dwell.from_s + 0.2 - 1e-9;
      reading.position = goal + Eigen::Vector4d::Constant(at_goal ? 0 : 2e-3);
      if (at_goal && arrived_s == 0) arrived_s = reading.stamp_s;
    }
    ASSERT_GT(arrived_s, 0);
    // The completing reading, received 40 ms late (a loaded recorder).
    int count = 0;
    for (bag::StampedPose& reading : ecm_cp) {
      if (reading.stamp_s <= arrived_s) continue;
      if (++count >= 5 && reading.stamp_s >= arrived_s + config_.timing.still_window_s) {
        reading.receipt_s = reading.stamp_s + 0.04;
        expected_frame_s.push_back(reading.stamp_s);
        break;
      }
    }
    ASSERT_EQ(expected_frame_s.size(), j + 1);
  }
  std::sort(bag_.recording.joints[commands].begin(), bag_.recording.joints[commands].end(),
            [](const auto& a, const auto& b) { return a.stamp_s < b.stamp_s; });
  for (const std::string& topic : {config_.camera.color_topic, config_.camera.depth_topic}) {
    std::vector<bag::StampedImage>& images = bag_.recording.images[topic];
    const bag::StampedImage model = images.front();
    for (const double stamp_s : expected_frame_s) {
      for (const double at_s : {stamp_s - 1e-4, stamp_s}) {
        bag::StampedImage image = model;
        image.stamp_s = at_s;
        image.receipt_s = at_s + 0.1;
        images.push_back(image);
      }
    }
    std::sort(images.begin(), images.end(),
              [](const auto& a, const auto& b) { return a.stamp_s < b.stamp_s; });
  }
  const rig::TouchingRecord record = TouchingRecordOfBag(bag_, config_);
  ASSERT_EQ(record.captures.size(), 5u);
  for (size_t j = 0; j < 5; ++j) {
    EXPECT_EQ(record.captures[j].ecm_measured_cp.timestamp_s, expected_frame_s[j])
        << "capture " << j;
    EXPECT_EQ(record.captures[j].frame.timestamp_s, expected_frame_s[j]) << "capture " << j;
  }
}

TEST_F(ImportBagTest, RefusesAMissingTopicNamingIt) {
  Build();
  bag_.recording.topic_types.erase("/PSM2/measured_js");
  bag_.recording.joints.erase("/PSM2/measured_js");
  const auto reasons = Refusal();
  EXPECT_TRUE(Mentions(reasons, "/PSM2/measured_js: not in the bag"))
      << ::testing::PrintToString(reasons);
}

// A stereo endoscope's recording (camera.type stereo): each capture has both eyes, rectified from
// their camera_info as `record` rectifies them, and the import gives the rectified pair (the
// dataset's camera.yaml and camera_right.yaml). Here the eyes are a rectified pair already (R = I,
// K = P), so the rectification leaves the bytes as they are.
TEST_F(ImportBagTest, AStereoRecordingGivesBothEyesAndThePair) {
  config_.camera.type = "stereo";
  Build();
  std::optional<RectifiedStereo> pair;
  const rig::TouchingRecord record = TouchingRecordOfBag(bag_, config_, nullptr, nullptr, &pair);
  ASSERT_TRUE(pair.has_value());
  EXPECT_DOUBLE_EQ(pair->left.fx, 3);
  EXPECT_DOUBLE_EQ(pair->right_cx_px, 2);
  EXPECT_NEAR(pair->baseline_m, kBaselineM, 1e-15);
  ASSERT_EQ(record.captures.size(), 5u);
  for (const rig::RecordedCapture& capture : record.captures) {
    EXPECT_EQ(capture.frame.camera.fx, 3);
    EXPECT_TRUE(capture.frame.depth_mm.empty());
    // SyntheticBag's pixels: 7 in every byte of an image topic without "depth" in its name.
    EXPECT_EQ(capture.frame.rgb, std::vector<std::uint8_t>(36, 7));
    EXPECT_EQ(capture.frame.right_rgb, std::vector<std::uint8_t>(36, 7));
  }
}

// Raw eyes (config.camera.rectified false, each camera_info's R turned): the eyes' images are
// remapped by their own rectification, here with the image's border (OpenCV's constant 0) coming
// into view on the turned side; the result is the rectifier's on the same calibration, byte for
// byte, and not the raw image.
TEST_F(ImportBagTest, AStereoRecordingsRawEyesAreRectifiedByTheirCameraInfo) {
  config_.camera.type = "stereo";
  Build();
  const double c = std::cos(0.3), s = std::sin(0.3);
  for (const std::string& topic :
       {config_.camera.left_camera_info_topic, config_.camera.right_camera_info_topic}) {
    bag_.recording.camera_infos.at(topic).front().R = {c, 0, s, 0, 1, 0, -s, 0, c};
  }
  const rig::TouchingRecord record = TouchingRecordOfBag(bag_, config_);
  const auto eye = [&](const std::string& topic) {
    const bag::StampedCameraInfo& info = bag_.recording.camera_infos.at(topic).front();
    return vision::EyeCalibrationOfCameraInfo(info.intrinsics, info.R, info.P, false);
  };
  const vision::StereoRectifier rectifier(eye(config_.camera.left_camera_info_topic),
                                          eye(config_.camera.right_camera_info_topic));
  std::vector<std::uint8_t> raw(36, 7);
  const cv::Mat left = rectifier.RectifyLeft(cv::Mat(3, 4, CV_8UC3, raw.data()));
  const cv::Mat right = rectifier.RectifyRight(cv::Mat(3, 4, CV_8UC3, raw.data()));
  const rig::RgbdFrame& frame = record.captures.at(0).frame;
  EXPECT_EQ(frame.rgb, std::vector<std::uint8_t>(left.datastart, left.dataend));
  EXPECT_EQ(frame.right_rgb, std::vector<std::uint8_t>(right.datastart, right.dataend));
  EXPECT_NE(frame.rgb, raw);
}

// Refused, naming the topic: an eye's camera_info missing, a calibration that changes during the
// recording (the import takes one for the whole bag), and an eye without a stereo calibration.
TEST_F(ImportBagTest, RefusesAStereoRecordingsMissingOrChangingCalibration) {
  config_.camera.type = "stereo";
  Build();
  const std::string right_info = config_.camera.right_camera_info_topic;
  const auto infos = bag_.recording.camera_infos.at(right_info);
  bag_.recording.camera_infos.erase(right_info);
  bag_.recording.topic_types.erase(right_info);
  EXPECT_TRUE(Mentions(Refusal(), right_info + ": not in the bag"));

  bag_.recording.camera_infos[right_info] = infos;
  bag_.recording.topic_types[right_info] = "sensor_msgs/CameraInfo";
  bag::StampedCameraInfo recalibrated = infos.front();
  recalibrated.stamp_s = 1005;
  recalibrated.P[3] = -3 * 0.0045;
  bag_.recording.camera_infos[right_info].push_back(recalibrated);
  EXPECT_TRUE(Mentions(Refusal(), right_info + ": the calibration changes during the recording "
                                               "(at 5.000 s after the bag's first stamp)"))
      << ::testing::PrintToString(Refusal());

  bag_.recording.camera_infos[right_info] = infos;
  bag_.recording.camera_infos[right_info].front().P.fill(0);
  EXPECT_TRUE(Mentions(Refusal(), "no stereo calibration")) << ::testing::PrintToString(Refusal());
}

TEST_F(ImportBagTest, RefusesATopicWhoseMessagesAreAllStampedZero) {
  Build();
  bag_.recording.poses.erase("/ECM/local/measured_cp");
  bag_.recording.zero_stamps["/ECM/local/measured_cp"] = 1200;
  const auto reasons = Refusal();
  EXPECT_TRUE(Mentions(reasons, "/ECM/local/measured_cp: no usable message; 1200 stamped 0"))
      << ::testing::PrintToString(reasons);
}

TEST_F(ImportBagTest, RefusesStaleReadingsSayingToCheckTheClocks) {
  Build();
  for (auto& pose : bag_.recording.poses.at("/PSM1/local/measured_cp"))
    pose.stamp_s -= 2;  // a clock 2 s behind
  const auto reasons = Refusal();
  EXPECT_TRUE(Mentions(reasons, "/PSM1/local/measured_cp: no usable message"))
      << ::testing::PrintToString(reasons);
  EXPECT_TRUE(Mentions(reasons, "clocks synchronised")) << ::testing::PrintToString(reasons);
}

TEST_F(ImportBagTest, RefusesATopicSilentDuringTheProcedure) {
  Build();
  auto& js = bag_.recording.joints.at("/ECM/measured_js");
  js.erase(std::remove_if(js.begin(), js.end(),
                          [](const auto& s) { return s.stamp_s > 1005 && s.stamp_s < 1012; }),
           js.end());
  const auto reasons = Refusal();
  EXPECT_TRUE(Mentions(reasons, "/ECM/measured_js: silent for 7.0"))
      << ::testing::PrintToString(reasons);
}

TEST_F(ImportBagTest, RefusesFewerStillWindowsThanTouchesSayingWhichAreMissing) {
  // PSM2 never holds still on its last two targets: from dot 7 it drifts slowly (5 mm/s, 2.5 mm
  // over a still window) until after the bag's end, instead of the two dwells and the parking.
  std::vector<Dwell>& psm2 = dwells_["PSM2"];
  psm2.erase(psm2.begin() + 8, psm2.begin() + 10);
  psm2.back().from_s = end_s_ + 10;
  Build();
  const auto reasons = Refusal();
  EXPECT_TRUE(Mentions(reasons, "PSM2: 7 still windows")) << ::testing::PrintToString(reasons);
  EXPECT_TRUE(Mentions(reasons, "missing dot 8, above")) << ::testing::PrintToString(reasons);
}

TEST_F(ImportBagTest, RefusesACaptureWithoutAFrameInItsWindowNamingIt) {
  Build();
  const Dwell& capture3 = dwells_["ECM"][13];
  auto& images = bag_.recording.images.at(config_.camera.color_topic);
  images.erase(std::remove_if(images.begin(), images.end(),
                              [&](const auto& s) {
                                return s.stamp_s - 1000 > capture3.from_s &&
                                       s.stamp_s - 1000 < capture3.to_s + 0.1;
                              }),
               images.end());
  const auto reasons = Refusal();
  ASSERT_EQ(reasons.size(), 1u) << ::testing::PrintToString(reasons);
  EXPECT_TRUE(Mentions(reasons, "capture 3 (the ECM still from")) << reasons[0];
}

// Events at each dwell's middle, as `rigidcal guide` marks them (a stamp per step, relative to the
// synthetic bag's clock, which starts at 1000 s).
std::vector<ProcedureEvent> EventsAtTheMiddleOf(
    const std::map<std::string, std::vector<Dwell>>& dwells, const rb::RecordConfig& config) {
  std::vector<ProcedureEvent> events;
  for (const ProcedureStep& step : ProcedureSteps(config)) {
    const std::vector<Dwell>& arm = dwells.at(step.arm);
    const Dwell& d = step.capture >= 0 ? arm[10 + static_cast<size_t>(step.capture)]
                                       : arm[step.dot > 0 ? static_cast<size_t>(step.dot) : 9];
    const double t = 1000 + 0.5 * (d.from_s + d.to_s);
    events.push_back({step.Label(), static_cast<std::int64_t>(t),
                      static_cast<std::uint32_t>(std::llround((t - std::floor(t)) * 1e9))});
  }
  return events;
}

TEST_F(ImportBagTest, WithEventsTakesTheWindowsThatHoldThem) {
  Build();
  const auto events = EventsAtTheMiddleOf(dwells_, config_);
  const rig::TouchingRecord automatic = TouchingRecordOfBag(bag_, config_);
  const rig::TouchingRecord marked = TouchingRecordOfBag(bag_, config_, nullptr, &events);
  ASSERT_EQ(marked.touches.size(), 27u);
  ASSERT_EQ(marked.captures.size(), 5u);
  // The same windows, so the same means and the same frames.
  for (size_t k = 0; k < 27; ++k) {
    EXPECT_EQ(marked.touches[k].measured_cp.X_BTip.matrix(),
              automatic.touches[k].measured_cp.X_BTip.matrix());
  }
  for (size_t j = 0; j < 5; ++j)
    EXPECT_EQ(marked.captures[j].frame.timestamp_s, automatic.captures[j].frame.timestamp_s);
}

TEST_F(ImportBagTest, WithEventsAPauseBetweenTouchesIsNotATouch) {
  // PSM1 pauses 1 s on its way from dot 4 to dot 5 (a hand resting): a still window that the
  // windows in order take as dot 5, shifting every later touch; the marked moments skip it.
  std::vector<Dwell>& psm1 = dwells_["PSM1"];
  const Eigen::Vector3d halfway = 0.5 * (psm1[4].p + psm1[5].p);
  for (size_t k = 5; k < psm1.size(); ++k) {
    psm1[k].from_s += 1.5;
    psm1[k].to_s += 1.5;
  }
  psm1.insert(psm1.begin() + 5, Dwell{halfway, psm1[4].to_s + 0.2, psm1[4].to_s + 1.2});
  const Dwell dot5 = psm1[6];
  psm1.erase(psm1.begin() + 5);  // the events are of the procedure's dwells only
  auto events = EventsAtTheMiddleOf(dwells_, config_);
  psm1.insert(psm1.begin() + 5, Dwell{halfway, dot5.from_s - 1.3, dot5.from_s - 0.3});
  Build();
  const rig::TouchingRecord automatic = TouchingRecordOfBag(bag_, config_);
  EXPECT_LT((automatic.touches[4].measured_cp.X_BTip.translation() - halfway).norm(), 2e-6)
      << "the pause was expected to be taken as dot 5 without events";
  const rig::TouchingRecord marked = TouchingRecordOfBag(bag_, config_, nullptr, &events);
  for (int dot = 1; dot <= 9; ++dot) {
    const Dwell& d = psm1[static_cast<size_t>(dot < 5 ? dot : dot + 1)];
    EXPECT_LT((marked.touches[static_cast<size_t>(dot - 1)].measured_cp.X_BTip.translation() - d.p)
                  .norm(),
              2e-6)
        << "PSM1 target " << dot;
  }
}

TEST_F(ImportBagTest, WithEventsRefusesEventsInNoWindowOrTwoInOneNamingThem) {
  Build();
  const auto refusal = [&](const std::vector<ProcedureEvent>& events) {
    try {
      TouchingRecordOfBag(bag_, config_, nullptr, &events);
    } catch (const ImportRefused& e) {
      return e.reasons();
    }
    ADD_FAILURE() << "imported";
    return std::vector<std::string>{};
  };
  // PSM2's dot 3 marked before its tip left dot 2 (Enter pressed early).
  auto events = EventsAtTheMiddleOf(dwells_, config_);
  events[11] = {"PSM2 dot 3", events[10].sec, events[10].nanosec + 1};
  auto reasons = refusal(events);
  EXPECT_TRUE(Mentions(reasons, "events 'PSM2 dot 2' and 'PSM2 dot 3' in the same still window"))
      << ::testing::PrintToString(reasons);
  // Capture 0 marked while the ECM was still moving to it (halfway through its 1 s motion).
  events = EventsAtTheMiddleOf(dwells_, config_);
  const double moving_s = 1000 + dwells_["ECM"][10].from_s - 0.5;
  events[27].sec = static_cast<std::int64_t>(moving_s);
  events[27].nanosec =
      static_cast<std::uint32_t>(std::llround((moving_s - std::floor(moving_s)) * 1e9));
  reasons = refusal(events);
  ASSERT_EQ(reasons.size(), 1u) << ::testing::PrintToString(reasons);
  EXPECT_TRUE(Mentions(reasons, "event 'ECM capture 0' (stamped "));
  EXPECT_TRUE(Mentions(reasons, "in no still window of /ECM/local/measured_cp (the nearest: "))
      << reasons[0];
  // The guide's clock eight hours ahead of the robot's from PSM2's dot 3 on.
  events = EventsAtTheMiddleOf(dwells_, config_);
  for (size_t k = 11; k < events.size(); ++k) events[k].sec += 8 * 3600;
  reasons = refusal(events);
  EXPECT_TRUE(Mentions(reasons, "event 'PSM2 dot 3' (stamped "))
      << ::testing::PrintToString(reasons);
  EXPECT_TRUE(Mentions(reasons, "is the guide's clock the robot's"))
      << ::testing::PrintToString(reasons);
}

TEST_F(ImportBagTest, WritesNothingWhenRefused) {
  const auto dir = std::filesystem::temp_directory_path() / "rigidcal_import_bag_test_missing";
  std::filesystem::remove_all(dir);
  EXPECT_THROW(ImportBags({dir / "none.bag"}, config_, "", dir / "images_here"), bag::BagError);
  EXPECT_FALSE(std::filesystem::exists(dir));
}

}  // namespace
}  // namespace rigidcal::scenarios
