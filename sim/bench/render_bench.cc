// Render throughput of the simulated D435 (../shared/facts.md: about 15-20 frames per second at
// 1280 x 720 on 2 cores with llvmpipe), next to a bare MuJoCo loop of the same scene in the same
// run:
//   bare:    mjv_updateScene + mjr_render + mjr_readPixels
//   ours:    the same, plus row flip, depth linearisation, the D435 noise model and the conversion
//   to
//            uint16 millimetres (Simulator's camera().capture())
//   rigidcal_render_bench [FRAMES] [WIDTH HEIGHT]
// Prints one line per loop; not a test.
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <vector>

#include "sim/config.h"
#include "sim/mjcf.h"
#include "sim/renderer.h"
#include "sim/simulator.h"

namespace {

template <typename F>
double FramesPerSecond(int frames, F&& render) {
  render();  // warm up: textures uploaded, caches filled
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) render();
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  return frames / elapsed.count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rigidcal::sim;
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
  Renderer bare(model, context, config.camera.width, config.camera.height);
  std::vector<std::uint8_t> rgb(static_cast<size_t>(config.camera.width) * config.camera.height *
                                3);
  std::vector<float> depth(static_cast<size_t>(config.camera.width) * config.camera.height);
  const double bare_fps =
      FramesPerSecond(frames, [&] { bare.RenderRaw(*data, camera_id, rgb.data(), depth.data()); });
  const double ours_fps = FramesPerSecond(frames, [&] { (void)simulator.camera().capture(); });
  std::cout << "renderer: " << context->description() << "\n"
            << "resolution: " << config.camera.width << " x " << config.camera.height << ", "
            << frames << " frames each\n"
            << "bare MuJoCo (update + render + read): " << bare_fps << " fps, " << 1e3 / bare_fps
            << " ms/frame\n"
            << "rigidcal capture (+ flip, linearise, noise, uint16 mm): " << ours_fps << " fps, "
            << 1e3 / ours_fps << " ms/frame\n";
  return 0;
}
