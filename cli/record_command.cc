// `rigidcal record --backend ros`: the touching procedure (rig/touching.h) on a real dVRK through
// the ROS 1 backend (rig/ros/ros_rig.h), written as a dataset in the documented format
// (docs/dataset-format.md), so that calibrate, evaluate and export work on it unchanged. The
// dataset is written atomically at the end: a failure or an interrupt part-way leaves nothing at
// --out.
#include <filesystem>
#include <iostream>

#include "cli/commands.h"

#ifdef RIGIDCAL_WITH_ROS
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <numbers>
#include <sstream>

#include "calib/units.h"
#include "calib/version.h"
#include "dataset/dataset.h"
#include "dataset/files.h"
#include "dataset/stereo_camera.h"
#include "kinematics/dvrk_kinematics.h"
#include "rig/charuco_poses.h"
#include "rig/ros/record_config.h"
#include "rig/ros/ros_node.h"
#include "rig/ros/ros_rig.h"
#include "rig/ros/safety.h"
#include "rig/touching.h"
#include "scenarios/record_dataset.h"
#include "scenarios/recording_header.h"
#endif

namespace rigidcal::cli {

#ifdef RIGIDCAL_WITH_ROS
namespace {

namespace rb = rig::ros_backend;

std::atomic<bool> g_interrupt{false};

void OnSigint(int) { g_interrupt.store(true); }

// SIGINT sets the flag that every wait and every motion step polls. Installed without SA_RESTART,
// so that a person's prompt (a blocking read of stdin) is interrupted too.
void InstallSigintHandler() {
  struct sigaction action = {};
  action.sa_handler = OnSigint;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
}

// What the person is asked, on stdout; their Enter on stdin.
void AskPerson(const std::string& request) {
  std::cout << request << std::flush;
  std::string line;
  if (!std::getline(std::cin, line)) {
    if (g_interrupt.load())
      throw rb::Interrupted("interrupted (Ctrl-C) while waiting for the person");
    throw std::runtime_error("stdin closed while waiting for the person to confirm: " + request);
  }
}

struct RecordOptions {
  std::string backend, out, config;
  bool automatic = false, dry_run = false;
  dataset::OutputOptions writing;
};

dataset::Dataset MakeDataset(const rb::RecordConfig& config, const RecordOptions& options,
                             const rig::TouchingRecord& record, const rb::RosRig& rig,
                             const std::filesystem::path& image_dir) {
  dataset::Provenance provenance = {
      {"generator", "rigidcal record"},
      {"version", Version()},
      {"source_revision", SourceRevision()},
      {"backend", "ros"},
      {"mode", options.automatic ? "auto (simulation-only operator hook)" : "interactive"},
      {"date_utc", scenarios::UtcNow()},
      {"ros_master_uri", rb::RosMasterUri()},
      {"config_file", options.config.empty() ? "(defaults: rig/ros/record.yaml)" : options.config}};
  for (const auto& [topic, type] : rig.TopicsInUse())
    provenance.emplace_back("topic." + topic, type);
  scenarios::DatasetHeader data =
      scenarios::RecordingHeader(config, record.captures.at(0).frame.camera, std::move(provenance));
  if (const std::optional<RectifiedStereo> pair = rig.StereoPair()) {
    // The stereo endoscope's right eye (dataset/stereo_camera.h), the baseline from the right
    // camera_info's Tx.
    data.camera_right = dataset::StereoRightOf(*pair);
  }
  const rb::RosCharucoConfig& charuco = config.charuco;
  if (charuco.captures > 0) {
    // What the session's poses were planned from (rig/charuco_poses.h), as configured.
    const auto xyz_rpy = [](const Eigen::Isometry3d& X) {
      const Eigen::Vector3d p = X.translation();
      const Eigen::Vector3d ypr = X.linear().eulerAngles(2, 1, 0) * kDegPerRad;
      return "p_m " + dataset::FormatNumber(p.x()) + " " + dataset::FormatNumber(p.y()) + " " +
             dataset::FormatNumber(p.z()) + "; rpy_deg " + dataset::FormatNumber(ypr[2]) + " " +
             dataset::FormatNumber(ypr[1]) + " " + dataset::FormatNumber(ypr[0]);
    };
    data.provenance.emplace_back("config.charuco.captures", std::to_string(charuco.captures));
    data.provenance.emplace_back("config.charuco.X_BkT", xyz_rpy(*charuco.X_BkT));
    data.provenance.emplace_back("config.charuco.X_K0C", xyz_rpy(*charuco.X_K0C));
    data.provenance.emplace_back("charuco.pose_rule", "rig/charuco_poses.h");
  }
  return scenarios::DatasetOfRecord(record, data, image_dir);
}

// The ChArUco session's ECM poses (rig/charuco_poses.h's rule on the nominal ECM of the configured
// endoscope, the calibration pose, the mount's design, where the target lies, the camera_info's
// intrinsics, the ECM's envelope), each checked against the envelope: planned before anyone
// touches a dot, so that a target out of view or a pose outside the envelope is refused with
// nothing moved and nothing written. None when the configuration asks for no session.
std::vector<Eigen::VectorXd> PlanSession(const rb::RecordConfig& config, rig::Rig& rig) {
  const rb::RosCharucoConfig& charuco = config.charuco;
  if (charuco.captures == 0) return {};
  const rb::ArmEnvelope& envelope = config.envelope.at("ECM");
  rig::CharucoPoseRule rule;
  rule.count = charuco.captures;
  rule.joint_lower = envelope.joint_lower.head<4>();
  rule.joint_upper = envelope.joint_upper.head<4>();
  rule.p_BkK_min = envelope.p_BTip_min;
  rule.p_BkK_max = envelope.p_BTip_max;
  const rig::CharucoPosePlan plan =
      rig::PlanCharucoPoses(rb::NominalModelOf("ECM", *config.endoscope), config.ecm_calibration_jp,
                            rb::CameraMountInEcmTip(config), *charuco.X_BkT, charuco.target,
                            rig.camera().intrinsics(), rule);
  if (!plan.reason.empty()) {
    throw std::invalid_argument(
        "the ChArUco session: " + std::to_string(charuco.captures) +
        " poses cannot be chosen with the target in view: " + plan.reason +
        (plan.candidates > 0
             ? " (" + std::to_string(plan.candidates) + " poses inside the envelope, " +
                   std::to_string(plan.visible) + " seeing the target)"
             : std::string()) +
        ". Is the target where charuco.p_BkT_m / rpy_BkT_deg say, the mount "
        "as charuco.p_K0C_m / rpy_K0C_deg? Fewer charuco.captures? Nothing was moved or written");
  }
  // The same check every commanded motion gets (rig/ros/safety.h), before any is commanded.
  const kinematics::ArmModel ecm = rb::NominalModelOf("ECM");
  for (size_t j = 0; j < plan.q.size(); ++j) {
    if (const std::string why = rb::WhyOutside(ecm, envelope, plan.q[j]); !why.empty()) {
      throw rb::MotionRefused("the ChArUco session's pose " + std::to_string(j) +
                              " is outside the ECM's envelope: " + why +
                              "; nothing was moved or written");
    }
  }
  std::ostringstream message;
  message.precision(3);
  message << "the ChArUco session: " << plan.q.size() << " ECM poses planned (of " << plan.visible
          << " seeing the target; camera orientations at least "
          << plan.min_pairwise_angle_rad * kDegPerRad << " deg apart)";
  std::cout << message.str() << std::endl;
  return plan.q;
}

// The session, after the touching procedure (the PSMs are parked or out of view): the target
// laid (by the person, or the simulator's hook with --auto), then at each pose the ECM moved
// (commanded inside the envelope, or by the person), its measured_cp over the still window and
// one fresh frame; the target taken away after.
std::vector<scenarios::CharucoFrame> RunCharucoSession(const std::vector<Eigen::VectorXd>& poses,
                                                       rig::Rig& rig,
                                                       rb::SimHookOperator* sim_hook) {
  std::vector<scenarios::CharucoFrame> session;
  if (poses.empty()) return session;
  if (sim_hook) {
    sim_hook->PlaceCharucoTarget(true);
  } else {
    AskPerson(
        "ChArUco session: lay the ChArUco target flat where the configuration says "
        "(charuco.p_BkT_m), "
        "printed side up, whole in the camera's view, the arms out of it; press Enter ");
  }
  rig::Arm& ecm = rig.arm("ECM");
  for (size_t j = 0; j < poses.size(); ++j) {
    std::cout << "ChArUco capture " << j + 1 << " of " << poses.size() << std::endl;
    ecm.move_jp(poses[j]);
    scenarios::CharucoFrame frame;
    frame.X_BkK = ecm.measured_cp().X_BTip;  // the still window
    frame.frame = rig.camera().capture();    // newer than the still window
    session.push_back(std::move(frame));
  }
  if (sim_hook) {
    sim_hook->PlaceCharucoTarget(false);
  } else {
    std::cout << "ChArUco session done: the target may be taken away" << std::endl;
  }
  return session;
}

// The endoscope type from the configuration, or from the person; never assumed: it sets the ECM
// tip frame of every capture and the adapter.
kinematics::EndoscopeType ResolveEndoscope(const rb::RecordConfig& config,
                                           const RecordOptions& options) {
  if (config.endoscope) return *config.endoscope;
  if (options.automatic || !::isatty(STDIN_FILENO)) {
    throw std::invalid_argument(
        "the endoscope type is not in the recording configuration and nobody can be asked (" +
        std::string(options.automatic ? "--auto" : "stdin is not a terminal") +
        "): add 'endoscope: straight' (or 30_up, 30_down, as the dVRK console is configured) to " +
        (options.config.empty() ? std::string("a --config file") : options.config));
  }
  while (true) {
    std::cout << "Which endoscope is on the ECM, as the dVRK console is configured? straight, "
                 "30_up or 30_down: "
              << std::flush;
    std::string line;
    if (!std::getline(std::cin, line))
      throw std::runtime_error("stdin closed while asking for the endoscope type");
    line.erase(0, line.find_first_not_of(" \t"));
    line.erase(line.find_last_not_of(" \t\r") + 1);
    if (const auto type = kinematics::EndoscopeTypeFromName(line)) return *type;
    std::cout << "'" << line << "' is none of them.\n";
  }
}

void Record(const RecordOptions& options) {
  rb::RecordConfig config =
      options.config.empty() ? rb::DefaultRecordConfig() : rb::LoadRecordConfig(options.config);
  config.endoscope = ResolveEndoscope(config, options);
  if (const std::string why = rb::WhyRecordConfigInvalid(config); !why.empty()) {
    throw std::invalid_argument("the recording configuration: " + why);
  }
  // Before a person spends half an hour touching dots: the output folder must be writable.
  if (!options.dry_run) {
    dataset::OutputPlan(options.writing).Reads(options.config).WritesFolder(options.out).Check();
  }
  InstallSigintHandler();
  rb::InitRos("rigidcal_record", /*anonymous=*/true);
  struct RosShutdown {
    ~RosShutdown() { rb::ShutdownRos(); }
  } shutdown_at_exit;

  rb::RosRigOptions rig_options;
  for (const rb::RosArmConfig& arm : config.arms) {
    const bool is_ecm = arm.name == "ECM";
    rig_options.commanded[arm.name] =
        options.automatic || (is_ecm ? config.command_ecm : config.command_park);
  }
  rig_options.dry_run = options.dry_run;
  rig_options.interrupt = &g_interrupt;
  rig_options.ask_person =
      options.automatic ? std::function<void(const std::string&)>() : AskPerson;
  rig_options.log = &std::cout;
  std::cout << "connecting to the ROS master at " << rb::RosMasterUri() << std::endl;
  rb::RosRig rig(config, rig_options);
  // The touches are what the pose topic reports, relative to the RCM (local/measured_cp, the
  // default). Read from measured_cp with a base frame set in the dVRK configuration, or with another
  // endoscope type than the console's, the result would compose with it: say so.
  for (const rb::RosArmConfig& arm_config : config.arms) {
    rig::Arm& arm = rig.arm(arm_config.name);
    Eigen::Isometry3d X_reported;
    try {
      X_reported = arm.measured_cp().X_BTip;
    } catch (const rb::ArmMovingError&) {
      continue;  // someone is moving it: no check now, the touches check stillness themselves
    }
    const Eigen::Isometry3d X_nominal = kinematics::ForwardKinematics(
        rb::NominalModelOf(arm.name(), *config.endoscope), arm.measured_js().position);
    const double offset_m = (X_reported.translation() - X_nominal.translation()).norm();
    if (offset_m > 0.01) {
      std::cout << "warning: " << arm.name() << "'s " << arm_config.cp_topic << " is "
                << offset_m * 1e3 << " mm from the nominal kinematics of its measured_js: "
                << (arm_config.cp_topic == "measured_cp"
                        ? "is a base frame set in the dVRK configuration (read local/measured_cp, "
                          "cp_topic)"
                        : "is another instrument fitted")
                << "?\n";
    }
    // The 30 degree scopes turn the ECM tip by 30 degrees: 10 is far above the joints' noise.
    const double turn_deg =
        Eigen::AngleAxisd(X_nominal.linear().transpose() * X_reported.linear()).angle() * 180 /
        std::numbers::pi;
    if (arm.name() == "ECM" && turn_deg > 10) {
      std::cout << "warning: the ECM's tip is turned " << turn_deg
                << " degrees from the nominal kinematics with the "
                << kinematics::EndoscopeTypeName(*config.endoscope)
                << " endoscope: is the dVRK console configured for another endoscope type?\n";
    }
  }
  const std::vector<Eigen::VectorXd> session_poses = PlanSession(config, rig);
  std::unique_ptr<rig::Operator> touch_operator;
  rb::SimHookOperator* sim_hook = nullptr;
  if (options.automatic) {
    auto hook = std::make_unique<rb::SimHookOperator>(config, &g_interrupt);
    sim_hook = hook.get();
    touch_operator = std::move(hook);
  } else {
    touch_operator = std::make_unique<rb::InteractiveOperator>(AskPerson, std::cout);
  }
  rig::TouchingPlan plan;
  plan.arms.clear();
  for (const rb::RosArmConfig& arm : config.arms) plan.arms.push_back(arm.name);
  plan.dot_count = config.board.dot_count();
  for (const auto& [arm, q] : config.park_jp) {
    if (std::find(plan.arms.begin(), plan.arms.end(), arm) != plan.arms.end())
      plan.park_jp[arm] = q;
  }
  plan.ecm_calibration_jp = config.ecm_calibration_jp;
  plan.ecm_further_jp = config.ecm_further_jp;

  const auto started = std::chrono::steady_clock::now();
  rig::TouchingRecord record;
  std::vector<scenarios::CharucoFrame> session;
  try {
    record = rig::RunTouchingProcedure(rig, *touch_operator, plan);
    session = RunCharucoSession(session_poses, rig, sim_hook);
  } catch (const rb::Interrupted&) {
    rig.HoldAll();
    throw;
  }
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (options.dry_run) {
    std::cout << "dry run: " << record.touches.size() << " touches, " << record.captures.size()
              << " captures and " << session.size() << " ChArUco captures gone through in "
              << elapsed_s << " s; no motion was commanded and no dataset written\n";
    return;
  }
  const std::filesystem::path out(options.out);
  dataset::StagedFolder staged(out, options.writing);
  dataset::Dataset dataset = MakeDataset(config, options, record, rig, staged.path());
  scenarios::AddCharucoSession(config.charuco.target, session, staged.path(), &dataset);
  dataset::WriteDatasetFiles(dataset, staged.path());
  staged.Commit();
  std::cout << "recorded " << record.touches.size() << " touches and " << record.captures.size()
            << " captures";
  if (!session.empty()) std::cout << " and " << session.size() << " ChArUco captures";
  std::cout << " in " << elapsed_s << " s; wrote " << out.string() << "\n";
}

}  // namespace
#endif

void AddRecordCommand(CLI::App& app) {
#ifdef RIGIDCAL_WITH_ROS
  auto options = std::make_shared<RecordOptions>();
#else
  struct RecordOptions {
    std::string backend, out, config;
    bool automatic = false, dry_run = false;
    dataset::OutputOptions writing;
  };
  auto options = std::make_shared<RecordOptions>();
#endif
  CLI::App* command = app.add_subcommand(
      "record",
      "Record a calibration dataset on a real dVRK (PSM1, PSM2, ECM and a RealSense, or the da "
      "Vinci\n"
      "stereo endoscope: camera.type stereo) over ROS 1: says which arm and dot to touch, "
      "averages\n"
      "the arm's pose over a still window, then captures at the calibration pose and the ECM "
      "poses\n"
      "for AX = XB. README.md, \"Calibrating a real dVRK\".");
  command->add_option("--backend", options->backend, "the hardware backend: ros")
      ->required()
      ->check(CLI::IsMember({"ros"}));
  command
      ->add_option("--out", options->out, "output dataset folder (written atomically at the end)")
      ->required();
  command->add_option("--config", options->config,
                      "recording configuration (default: rig/ros/record.yaml's values)");
  command->add_flag(
      "--auto", options->automatic,
      "SIMULATION ONLY (rigidcal sim-node): the node's simulated operator places the tips and\n"
      "the tool commands the ECM and the parking, inside the envelope");
  command->add_flag("--dry-run", options->dry_run,
                    "print every motion the tool would command, command none, write nothing");
  AddOutputFlags(command, &options->writing);
  command->callback([options] {
#ifdef RIGIDCAL_WITH_ROS
    Record(*options);
#else
    (void)options;
    throw std::runtime_error(
        "this rigidcal was built without the ROS 1 backend (RIGIDCAL_WITH_ROS; scripts/setup.sh "
        "installs ROS and the build then enables it)");
#endif
  });
}

}  // namespace rigidcal::cli
