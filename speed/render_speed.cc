// Render throughput of the simulated D435 (../shared/facts.md: about 15-20 frames per second at
// 1280 x 720 on 2 cores with llvmpipe), next to a bare MuJoCo loop of the same scene in the same
// run:
//   one pass: mjv_updateScene + mjr_render + mjr_readPixels of the multisampled context, colour
//            and depth together (what the renderer did before its single-sampled depth pass)
//   bare:    Renderer::RenderRaw: the scene updated once, the colour pass and the depth pass each
//            rendered and read (sim/renderer.h)
//   ours:    the same, plus row flip, depth linearisation, the D435 noise model and the conversion
//            to uint16 millimetres (Simulator's camera().capture()), and then each of its steps
//            timed alone
//   rigidcal_render_speed [FRAMES] [WIDTH HEIGHT]
// With `stereo` first, the stereo endoscope of models/cell_endoscope.yaml instead (its
// configuration's size, 1280 x 1024 per eye):
//   bare:    Renderer::RenderRaw of both eyes
//   ours:    Simulator's camera().capture(): both eyes rendered, each warped (image_warp_px),
//            blurred (lens_blur_px) and given its colour noise (sim/stereo_camera.h), and then
//            each step timed alone for one eye
//   rigidcal_render_speed stereo [FRAMES]
// Prints one line per loop; not a test.
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

#include "sim/config.h"
#include "sim/mjcf.h"
#include "sim/renderer.h"
#include "sim/rgbd_noise.h"
#include "sim/simulator.h"
#include "sim/stereo_camera.h"

namespace {

// The process's CPU time over all its threads (llvmpipe rasterises in threads of its own).
double ProcessCpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double last_cpu_ms_per_frame = 0;  // of the last FramesPerSecond loop

template <typename F>
double FramesPerSecond(int frames, F&& render) {
  render();  // warm up: textures uploaded, caches filled
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = ProcessCpuSeconds();
  for (int i = 0; i < frames; ++i) render();
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  last_cpu_ms_per_frame = (ProcessCpuSeconds() - cpu_start) * 1e3 / frames;
  return frames / elapsed.count();
}

// The stereo endoscope's capture against the bare render of its two eyes (the header).
int StereoSpeed(int frames) {
  using namespace rigidcal::sim;
  const SimulationConfig config =
      LoadSimulationConfig(DefaultConfigPath().parent_path() / "cell_endoscope.yaml");
  Simulator simulator(config, 1);
  const mjModel& model = simulator.model();
  const int left_id = simulator.cell().camera_id(), right_id = simulator.cell().right_camera_id();
  DataPtr data = MakeData(model);
  mju_copy(data->qpos, simulator.data().qpos, model.nq);
  mj_forward(&model, data.get());
  const int width = config.camera.width, height = config.camera.height;
  Renderer bare(model, simulator.gl_context(), width, height);
  std::vector<std::uint8_t> rgb(static_cast<size_t>(width) * height * 3);
  std::vector<float> depth(static_cast<size_t>(width) * height);
  const double bare_fps = FramesPerSecond(frames, [&] {
    bare.RenderRaw(*data, left_id, rgb.data(), depth.data());
    bare.RenderRaw(*data, right_id, rgb.data(), depth.data());
  });
  const double bare_cpu_ms = last_cpu_ms_per_frame;
  const double ours_fps = FramesPerSecond(frames, [&] { (void)simulator.camera().capture(); });
  const double ours_cpu_ms = last_cpu_ms_per_frame;
  // One eye's steps alone (a capture does each twice).
  const NoiseConfig& noise = config.noise;
  const int threads = PixelPassThreads();
  double stage_ms[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i <= frames; ++i) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    RenderedFrame frame = bare.Render(*data, left_id);
    const auto t1 = Clock::now();
    const WarpField field =
        ImageWarpField(width, height, noise.image_warp_px, static_cast<std::uint64_t>(i));
    const auto t2 = Clock::now();
    ApplyWarpField(field, frame, threads);
    const auto t3 = Clock::now();
    ApplyLensBlur(noise.lens_blur_px, frame);
    const auto t4 = Clock::now();
    ApplyColorNoise(noise, frame, static_cast<std::uint64_t>(i), threads);
    const auto t5 = Clock::now();
    if (i == 0) continue;  // the warm-up
    const Clock::time_point t[] = {t0, t1, t2, t3, t4, t5};
    for (int k = 0; k < 5; ++k) {
      stage_ms[k] += std::chrono::duration<double, std::milli>(t[k + 1] - t[k]).count() / frames;
    }
  }
  std::cout << "renderer: " << simulator.gl_context()->description() << "\n"
            << "stereo endoscope (models/cell_endoscope.yaml): " << width << " x " << height
            << " per eye, " << frames << " frames each; image_warp_px " << noise.image_warp_px
            << ", lens_blur_px " << noise.lens_blur_px << "\n"
            << "bare renderer, both eyes (update + colour pass + depth pass, twice): " << bare_fps
            << " fps, " << 1e3 / bare_fps << " ms/frame (CPU " << bare_cpu_ms << " ms/frame)\n"
            << "rigidcal stereo capture (+ flip, warp, blur, colour noise, both eyes): " << ours_fps
            << " fps, " << 1e3 / ours_fps << " ms/frame (CPU " << ours_cpu_ms << " ms/frame)\n"
            << "one eye's steps alone, ms: render + flip " << stage_ms[0] << ", warp field "
            << stage_ms[1] << ", warp resampling " << stage_ms[2] << ", blur " << stage_ms[3]
            << ", colour noise " << stage_ms[4] << " (" << threads << " threads)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rigidcal::sim;
  if (argc > 1 && std::string(argv[1]) == "stereo") {
    return StereoSpeed(argc > 2 ? std::atoi(argv[2]) : 10);
  }
  const int frames = argc > 1 ? std::atoi(argv[1]) : 20;
  SimulationConfig config = DefaultSimulationConfig();
  if (argc > 3) {
    config.camera.width = std::atoi(argv[2]);
    config.camera.height = std::atoi(argv[3]);
  }
  Simulator simulator(config, 1);
  std::shared_ptr<EglContext> context = simulator.gl_context();
  const mjModel& model = simulator.model();
  const int camera_id = mj_name2id(&model, mjOBJ_CAMERA, kCameraName);
  DataPtr data = MakeData(model);
  mju_copy(data->qpos, simulator.data().qpos, model.nq);
  mj_forward(&model, data.get());
  // One multisampled pass for colour and depth, MuJoCo's plain loop.
  mjvScene scene;
  mjvOption option;
  mjrContext gl;
  mjv_defaultScene(&scene);
  mjv_defaultOption(&option);
  mjr_defaultContext(&gl);
  context->MakeCurrent();
  mjv_makeScene(&model, &scene, 2000);
  mjr_makeContext(&model, &gl, mjFONTSCALE_100);
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FIXED;
  camera.fixedcamid = camera_id;
  Renderer bare(model, context, config.camera.width, config.camera.height);
  std::vector<std::uint8_t> rgb(static_cast<size_t>(config.camera.width) * config.camera.height *
                                3);
  std::vector<float> depth(static_cast<size_t>(config.camera.width) * config.camera.height);
  const double one_pass_fps = FramesPerSecond(frames, [&] {
    context->MakeCurrent();
    mjr_setBuffer(mjFB_OFFSCREEN, &gl);
    mjv_updateScene(&model, data.get(), &option, nullptr, &camera, mjCAT_ALL, &scene);
    const mjrRect viewport = {0, 0, config.camera.width, config.camera.height};
    mjr_render(viewport, &scene, &gl);
    mjr_readPixels(rgb.data(), depth.data(), viewport, &gl);
  });
  mjr_freeContext(&gl);
  mjv_freeScene(&scene);
  const double bare_fps =
      FramesPerSecond(frames, [&] { bare.RenderRaw(*data, camera_id, rgb.data(), depth.data()); });
  const double bare_cpu_ms = last_cpu_ms_per_frame;
  const double ours_fps = FramesPerSecond(frames, [&] { (void)simulator.camera().capture(); });
  const double ours_cpu_ms = last_cpu_ms_per_frame;
  // Where a capture's time goes: its steps, each timed alone in this thread (the capture makes the
  // draws in a second thread during the render).
  const rigidcal::CameraIntrinsics intrinsics = simulator.intrinsics();
  const int threads = PixelPassThreads();
  FrameDraws draws;
  double stage_ms[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i <= frames; ++i) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    DrawFrameNoise(config.noise, config.camera.width, config.camera.height,
                   static_cast<std::uint64_t>(2 * i), static_cast<std::uint64_t>(2 * i + 1), draws);
    const auto t1 = Clock::now();
    RenderedFrame frame = simulator.RenderExact();
    const auto t2 = Clock::now();
    ApplyDepthNoise(config.noise, intrinsics, frame, draws, threads);
    const auto t3 = Clock::now();
    ApplyColorNoise(config.noise, frame, draws, threads);
    const auto t4 = Clock::now();
    const std::vector<std::uint16_t> depth_mm = DepthToMillimetres(frame.depth_m);
    const auto t5 = Clock::now();
    if (i == 0) continue;  // the warm-up
    const Clock::time_point t[] = {t0, t1, t2, t3, t4, t5};
    for (int k = 0; k < 5; ++k) {
      stage_ms[k] += std::chrono::duration<double, std::milli>(t[k + 1] - t[k]).count() / frames;
    }
  }
  std::cout << "renderer: " << context->description() << "\n"
            << "resolution: " << config.camera.width << " x " << config.camera.height << ", "
            << frames << " frames each\n"
            << "one multisampled pass (update + render + read): " << one_pass_fps << " fps, "
            << 1e3 / one_pass_fps << " ms/frame\n"
            << "bare renderer (update + colour pass + depth pass): " << bare_fps << " fps, "
            << 1e3 / bare_fps << " ms/frame (CPU " << bare_cpu_ms << " ms/frame)\n"
            << "rigidcal capture (+ flip, linearise, noise, uint16 mm): " << ours_fps << " fps, "
            << 1e3 / ours_fps << " ms/frame (CPU " << ours_cpu_ms << " ms/frame)\n"
            << "its steps alone, ms/frame: the draws " << stage_ms[0]
            << " (in a second thread, during the render), render + flip + linearise " << stage_ms[1]
            << ", depth model " << stage_ms[2] << ", colour noise " << stage_ms[3] << ", uint16 mm "
            << stage_ms[4] << " (" << threads << " threads)\n";
  return 0;
}
