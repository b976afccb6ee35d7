// Speed of each stage, each next to its limit in the same run (docs/performance.md):
//   the calibration core: plane fit, board frames, Tsai-Lenz, OpenCV's solvers;
//   depth image to points (a double matrix, and an organised float32 cloud), against a plain copy
//   of the same bytes;
//   ArUco detection and the whole camera pipeline on one 1280 x 720 RGB-D pair;
//   one rendered capture, against the bare MuJoCo render-and-read loop of the same scene;
//   one full trial (simulate + calibrate), on the rendered cell and on the analytic stand-in;
//   one sweep trial of the fast mode, with and without the quick benchmarks;
//   a sweep's trial throughput through sweep::RunSweep with 1 and 2 threads (items/s = trials/s).
#include <benchmark/benchmark.h>

#include <cstring>
#include <filesystem>
#include <numbers>
#include <random>

#include "bench/bench.h"
#include "calib/board_frame.h"
#include "calib/hand_eye.h"
#include "calib/opencv/opencv_hand_eye.h"
#include "calib/plane_fit.h"
#include "calib/test/testing.h"
#include "dataset/dataset.h"
#include "scenarios/calibrate.h"
#include "scenarios/simulate.h"
#include "scenarios/synthetic_cell.h"
#include "sim/config.h"
#include "sim/mjcf.h"
#include "sim/renderer.h"
#include "sim/simulator.h"
#include "sweep/run.h"
#include "sweep/sweep_config.h"
#include "vision/aruco_detection.h"
#include "vision/camera_pipeline.h"
#include "vision/depth_points.h"
#include "vision/test/synthetic_rgbd.h"

namespace rigidcal {
namespace {

BoardPoints NoisyTouches(std::mt19937& rng) {
  const Board board;
  const Eigen::Isometry3d X_BW = testing::RandomTransform(rng, 0.2);
  std::normal_distribution<double> noise(0.0, 0.5e-3);
  BoardPoints points{X_BW * board.DotsInBoard(), X_BW * Eigen::Vector3d(0, 0, 0.03)};
  for (int i = 0; i < points.p_FD.cols(); ++i)
    points.p_FD.col(i) += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  return points;
}

void BM_FitPlane8Dots(benchmark::State& state) {
  std::mt19937 rng(1);
  const BoardPoints points = NoisyTouches(rng);
  for (auto _ : state) benchmark::DoNotOptimize(FitPlane(points.p_FD));
}
BENCHMARK(BM_FitPlane8Dots);

void BM_BoardFrameByDotOne(benchmark::State& state) {
  std::mt19937 rng(1);
  const BoardPoints points = NoisyTouches(rng);
  const Board board;
  for (auto _ : state) benchmark::DoNotOptimize(EstimateBoardFrameByDotOne(points, board));
}
BENCHMARK(BM_BoardFrameByDotOne);

void BM_BoardFrameByProcrustes(benchmark::State& state) {
  std::mt19937 rng(1);
  const BoardPoints points = NoisyTouches(rng);
  const Board board;
  for (auto _ : state) benchmark::DoNotOptimize(EstimateBoardFrameByProcrustes(points, board));
}
BENCHMARK(BM_BoardFrameByProcrustes);

HandEyeMotions FiveCaptures() {
  std::mt19937 rng(2);
  return testing::MakeHandEyeMotions(rng, 5, testing::RandomTransform(rng, 0.1),
                                     testing::RandomTransform(rng, 0.3),
                                     15 * std::numbers::pi / 180);
}

void BM_TsaiLenz5Captures(benchmark::State& state) {
  const HandEyeMotions motions = FiveCaptures();
  for (auto _ : state) benchmark::DoNotOptimize(SolveHandEyeTsaiLenz(motions));
}
BENCHMARK(BM_TsaiLenz5Captures);

// OpenCV's solver plus the project's residual check (which runs its own Tsai-Lenz once more).
void BM_OpenCvHandEye5Captures(benchmark::State& state) {
  const HandEyeMotions motions = FiveCaptures();
  const OpenCvHandEyeMethod method = AllOpenCvHandEyeMethods()[static_cast<size_t>(state.range(0))];
  state.SetLabel(std::string(OpenCvHandEyeKey(method)));
  for (auto _ : state) benchmark::DoNotOptimize(SolveHandEyeOpenCv(motions, method));
}
BENCHMARK(BM_OpenCvHandEye5Captures)->DenseRange(0, 6);

// One synthetic RGB-D pair of the board seen from 0.37 m (the stand-in renderer of vision/test).
const vision::RgbdImages& BoardFrame() {
  static const vision::RgbdImages frame =
      vision::testing::RenderBoard(Board{}, vision::testing::D435ColourCamera(),
                                   vision::testing::CameraLookingAtBoard(0.37, 0.2, 0.5, 0.3));
  return frame;
}

void BM_DepthToPoints1280x720(benchmark::State& state) {
  const CameraIntrinsics camera = vision::testing::D435ColourCamera();
  const cv::Mat& depth = BoardFrame().depth_mm;  // made outside the timed loop
  for (auto _ : state) benchmark::DoNotOptimize(vision::DepthToPoints(depth, camera));
  state.SetBytesProcessed(state.iterations() *
                          static_cast<int64_t>(BoardFrame().depth_mm.total() * 2));
}
BENCHMARK(BM_DepthToPoints1280x720)->Unit(benchmark::kMillisecond);

// The same points as an organised float32 cloud (vision/depth_points.h: z per pixel, rays per row
// and column), into buffers kept from one image to the next as a consumer keeps them.
void BM_DepthToOrganisedPoints1280x720(benchmark::State& state) {
  const CameraIntrinsics camera = vision::testing::D435ColourCamera();
  const cv::Mat& depth = BoardFrame().depth_mm;
  vision::OrganisedPoints points;
  for (auto _ : state) {
    vision::DepthToOrganisedPoints(depth, camera, points);
    benchmark::DoNotOptimize(points.z_m.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(depth.total() * 2));
}
BENCHMARK(BM_DepthToOrganisedPoints1280x720)->Unit(benchmark::kMillisecond);

// The limit for depth-to-points: a plain copy of the same 1.8 MB.
void BM_MemcpyDepthBytes(benchmark::State& state) {
  const cv::Mat& depth = BoardFrame().depth_mm;
  std::vector<std::uint8_t> copy(depth.total() * 2);
  for (auto _ : state) {
    std::memcpy(copy.data(), depth.data, copy.size());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(copy.size()));
}
BENCHMARK(BM_MemcpyDepthBytes)->Unit(benchmark::kMillisecond);

void BM_DetectMarker1280x720(benchmark::State& state) {
  const CameraIntrinsics camera = vision::testing::D435ColourCamera();
  const cv::Mat& color = BoardFrame().color_rgb8;
  for (auto _ : state) benchmark::DoNotOptimize(vision::DetectMarker(color, camera, Board{}));
}
BENCHMARK(BM_DetectMarker1280x720)->Unit(benchmark::kMillisecond);

void BM_CameraPipeline1280x720(benchmark::State& state) {
  const CameraIntrinsics camera = vision::testing::D435ColourCamera();
  const vision::RgbdImages& frame = BoardFrame();
  for (auto _ : state)
    benchmark::DoNotOptimize(vision::EstimateCameraFromRgbd(frame, camera, Board{}));
}
BENCHMARK(BM_CameraPipeline1280x720)->Unit(benchmark::kMillisecond);

// One capture of the simulated D435 (render, read, linearise, noise, uint16 mm) ...
void BM_SimulatedCapture(benchmark::State& state) {
  sim::Simulator simulator(sim::DefaultSimulationConfig(), 1);
  simulator.camera().capture();  // the EGL context and textures, once
  for (auto _ : state) benchmark::DoNotOptimize(simulator.camera().capture());
}
BENCHMARK(BM_SimulatedCapture)->Unit(benchmark::kMillisecond)->UseRealTime();

// ... against its limit: the same scene and camera, mjv_updateScene + mjr_render + mjr_readPixels
// with nothing else (as speed/render_speed.cc).
void BM_BareMujocoRenderAndRead(benchmark::State& state) {
  const sim::SimulationConfig config = sim::DefaultSimulationConfig();
  sim::Simulator simulator(config, 1);
  simulator.camera().capture();  // creates the EGL context
  const mjModel& model = simulator.model();
  const int camera_id = mj_name2id(&model, mjOBJ_CAMERA, sim::kCameraName);
  sim::DataPtr data = sim::MakeData(model);
  mju_copy(data->qpos, simulator.data().qpos, model.nq);
  mj_forward(&model, data.get());
  sim::Renderer bare(model, simulator.gl_context(), config.camera.width, config.camera.height);
  std::vector<std::uint8_t> rgb(static_cast<size_t>(config.camera.width) * config.camera.height *
                                3);
  std::vector<float> depth(static_cast<size_t>(config.camera.width) * config.camera.height);
  for (auto _ : state) bare.RenderRaw(*data, camera_id, rgb.data(), depth.data());
}
BENCHMARK(BM_BareMujocoRenderAndRead)->Unit(benchmark::kMillisecond)->UseRealTime();

// A whole trial on the rendered cell: simulate (touching, 5 captures, PNG files) and calibrate
// (every method, images through the pipeline).
void BM_FullTrialRendered(benchmark::State& state) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "rigidcal_benchmark_trial";
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const std::filesystem::path staging = folder.string() + ".staging";
    std::filesystem::remove_all(staging);
    dataset::WriteDataset(
        scenarios::SimulateDataset(sim::DefaultSimulationConfig(), seed++, staging), folder,
        staging);
    const dataset::Dataset data = dataset::ReadDataset(folder);
    benchmark::DoNotOptimize(
        scenarios::Calibrate(data, scenarios::MarkerPosesFromImages(data), {}));
    std::filesystem::remove_all(staging);
  }
  std::filesystem::remove_all(folder);
}
BENCHMARK(BM_FullTrialRendered)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// The same on the analytic stand-in (no rendering, no files): the fast mode's cost per trial.
void BM_FullTrialAnalytic(benchmark::State& state) {
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const dataset::Dataset data = scenarios::MakeSyntheticDataset({}, seed++);
    benchmark::DoNotOptimize(
        scenarios::Calibrate(data, scenarios::MarkerPosesFromCaptures(data), {}));
  }
}
BENCHMARK(BM_FullTrialAnalytic)->Unit(benchmark::kMillisecond);

// The fast mode: one sweep trial through RunBench with the analytic sensor model, the
// same simulator and touching procedure as the rendered cell but nothing rendered: simulate +
// calibrate (every method) + evaluate; and the same with the quick benchmarks (grasping, dual-arm,
// spiral, moving ECM). Beside them the rendered mode's calibration trial through RunBench.
void BM_FastModeTrial(benchmark::State& state) {
  std::uint64_t seed = 1;
  for (auto _ : state) {
    bench::BenchOptions options =
        bench::DefaultBenchOptions(sim::DefaultSimulationConfig(), seed++, true);
    options.sensor = bench::SensorMode::kAnalytic;
    options.run_grasping = options.run_dual_arm = options.run_spiral = options.run_moving_ecm =
        false;
    benchmark::DoNotOptimize(bench::RunBench(options, {}));
  }
}
BENCHMARK(BM_FastModeTrial)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FastModeTrialQuickBenchmarks(benchmark::State& state) {
  std::uint64_t seed = 1;
  for (auto _ : state) {
    bench::BenchOptions options =
        bench::DefaultBenchOptions(sim::DefaultSimulationConfig(), seed++, true);
    options.sensor = bench::SensorMode::kAnalytic;
    benchmark::DoNotOptimize(bench::RunBench(options, {}));
  }
}
BENCHMARK(BM_FastModeTrialQuickBenchmarks)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderedModeTrial(benchmark::State& state) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "rigidcal_benchmark_rendered_trial";
  std::uint64_t seed = 1;
  for (auto _ : state) {
    bench::BenchOptions options =
        bench::DefaultBenchOptions(sim::DefaultSimulationConfig(), seed++, true);
    options.run_grasping = options.run_dual_arm = options.run_spiral = options.run_moving_ecm =
        false;
    benchmark::DoNotOptimize(bench::RunBench(options, folder));
    std::filesystem::remove_all(folder);
  }
}
BENCHMARK(BM_RenderedModeTrial)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// A sweep of 40 fast-mode trials (calibration only: 2 levels x 20 trials of touch_placement_mm),
// through the sweep's own thread pool and durable table, with state.range(0) threads: the
// throughput the sweeps get, against one thread in the same run.
void BM_SweepThroughput(benchmark::State& state) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "rigidcal_benchmark_sweep";
  sweep::SweepConfig config;
  config.cell = sim::DefaultSimulationConfig();
  config.trials = 20;
  config.sources = {{"touch_placement_mm", {0.25, 1.0}}};
  int trials = 0;
  for (auto _ : state) {
    std::filesystem::remove_all(folder);
    sweep::SweepOptions options;
    options.out_dir = folder;
    options.threads = static_cast<int>(state.range(0));
    trials += sweep::RunSweep(config, options).ran;
  }
  std::filesystem::remove_all(folder);
  state.SetItemsProcessed(trials);
}
BENCHMARK(BM_SweepThroughput)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace rigidcal

BENCHMARK_MAIN();
