// `rigidcal sim-node`: the simulated cell as a ROS node (scenarios/ros/sim_node.h), publishing what a
// dVRK and a RealSense (or the stereo endoscope) publish and executing move commands in the
// simulator.
#include <iostream>

#include "cli/commands.h"

#ifdef RIGIDCAL_WITH_ROS

#include <atomic>
#include <csignal>

#include "dataset/dataset.h"
#include "dataset/files.h"
#include "rig/ros/ros_node.h"
#include "scenarios/ros/sim_node.h"
#include "scenarios/simulate.h"
#include "sim/config.h"
#include "sim/simulator.h"
#endif

namespace rigidcal::cli {

#ifdef RIGIDCAL_WITH_ROS
namespace {
std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop.store(true); }
}  // namespace
#endif

void AddSimNodeCommand(CLI::App& app) {
  struct Options {
    std::string config, truth_out, cp_type = "PoseStamped";
    std::uint64_t seed = 1;
    double rate_hz = 100, camera_rate_hz = 2, stop_after_s = 0;
    dataset::OutputOptions writing;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "sim-node",
      "Run the simulated cell as a ROS node: /PSM1, /PSM2, /ECM measured_cp, measured_js, "
      "operating_state\n"
      "(move_jp, move_cp executed), the RealSense topics under /camera (a stereo endoscope cell:\n"
      "the eyes under /jhu_daVinci, as dvrk_video), and the simulation-only\n"
      "operator hooks /rigidcal_sim/place_tip and place_charuco. Needs a ROS master "
      "(ROS_MASTER_URI).");
  command->add_option("--config", options->config,
                      "simulation configuration (default: models/cell.yaml's values)");
  AddSeedOption(command, &options->seed, "random seed of the cell");
  command->add_option("--rate", options->rate_hz, "arm topics' rate, Hz")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--camera-rate", options->camera_rate_hz, "rendered frames per second")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option(
      "--truth-out", options->truth_out,
      "write the cell's truth here (truth.yaml format): at start with X_WC at the configured "
      "calibration pose, again when the ECM first arrives there with X_WC where it truly stopped");
  command
      ->add_option("--cp-type", options->cp_type,
                   "measured_cp as PoseStamped (dVRK >= 2.2) or TransformStamped")
      ->capture_default_str()
      ->check(CLI::IsMember({"PoseStamped", "TransformStamped"}));
  command->add_option("--stop-after", options->stop_after_s,
                      "stop after this many seconds (0: run until Ctrl-C)");
  AddOutputFlags(command, &options->writing);
  command->callback([options] {
#ifdef RIGIDCAL_WITH_ROS
    const sim::SimulationConfig config = options->config.empty()
                                             ? sim::DefaultSimulationConfig()
                                             : sim::LoadSimulationConfig(options->config);
    if (!options->truth_out.empty()) {
      dataset::OutputPlan(options->writing)
          .Reads(options->config)
          .WritesFile(options->truth_out)
          .Check();
    }
    sim::Simulator simulator(config, options->seed);
    if (!options->truth_out.empty()) {
      dataset::WriteFileAtomically(options->truth_out,
                                   dataset::TruthYamlText(scenarios::TruthOf(
                                       simulator, config.procedure.ecm_calibration_jp)));
      std::cout << "wrote the truth to " << options->truth_out << std::endl;
    }
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    rig::ros_backend::InitRos("rigidcal_sim_node", /*anonymous=*/false);
    scenarios::SimNodeOptions node_options;
    node_options.arm_rate_hz = options->rate_hz;
    node_options.camera_rate_hz = options->camera_rate_hz;
    node_options.cp_type = options->cp_type;
    node_options.stop_after_s = options->stop_after_s;
    if (!options->truth_out.empty()) {
      // Under backlash or servo error the ECM stops off the calibration pose by the path it took:
      // capture 0's camera is where it truly stopped, so the truth is written again from there.
      node_options.on_ecm_at_calibration_pose = [&simulator, options](const Eigen::VectorXd& q) {
        dataset::WriteFileAtomically(options->truth_out,
                                     dataset::TruthYamlText(scenarios::TruthOf(simulator, q)));
        std::cout << "the ECM arrived at the calibration pose: wrote the truth again, X_WC at its "
                     "true joints there (the first capture's camera)"
                  << std::endl;
      };
    }
    try {
      scenarios::RunSimNode(simulator, node_options, g_stop, std::cout);
    } catch (...) {
      rig::ros_backend::ShutdownRos();
      throw;
    }
    rig::ros_backend::ShutdownRos();
#else
    (void)options;
    throw std::runtime_error(
        "this rigidcal was built without the ROS 1 backend (RIGIDCAL_WITH_ROS; scripts/setup.sh "
        "installs ROS and the build then enables it)");
#endif
  });
}

}  // namespace rigidcal::cli
