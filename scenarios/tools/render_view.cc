// Renders the simulated cell's calibration view (scenarios/simulate.h, RenderCalibrationView) and, for
// the documentation, a false-colour depth image. A developer's tool; the command line's is
// `rigidcal render`.
//   rigidcal_render_view OUT_DIR [SEED] [CONFIG|-] [DOCS_DIR]
// With DOCS_DIR, also half-size cell_color.png and cell_depth.png there (docs/images/).
#include <cstdlib>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "scenarios/simulate.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: rigidcal_render_view OUT_DIR [SEED] [CONFIG]\n";
    return 2;
  }
  const std::filesystem::path out = argv[1];
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  const rigidcal::sim::SimulationConfig config = argc > 3 && std::string(argv[3]) != "-"
                                                     ? rigidcal::sim::LoadSimulationConfig(argv[3])
                                                     : rigidcal::sim::DefaultSimulationConfig();
  rigidcal::scenarios::RenderCalibrationView(config, seed, out);
  // False colour: 0.2 .. 0.6 m over the colour map, black where no data.
  const cv::Mat depth = cv::imread((out / "depth.png").string(), cv::IMREAD_UNCHANGED);
  cv::Mat scaled;
  depth.convertTo(scaled, CV_8U, 255.0 / 400.0, -200.0 * 255.0 / 400.0);
  cv::Mat colour;
  cv::applyColorMap(scaled, colour, cv::COLORMAP_TURBO);
  colour.setTo(cv::Scalar(0, 0, 0), depth == 0);
  cv::imwrite((out / "depth_false_colour.png").string(), colour);
  if (argc > 4) {
    const std::filesystem::path docs = argv[4];
    std::filesystem::create_directories(docs);
    cv::Mat color = cv::imread((out / "color.png").string()), small;
    cv::resize(color, small, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
    cv::imwrite((docs / "cell_color.png").string(), small);
    cv::resize(colour, small, cv::Size(), 0.5, 0.5, cv::INTER_NEAREST);
    cv::imwrite((docs / "cell_depth.png").string(), small);
  }
  std::cout << "wrote " << out.string() << "\n";
  return 0;
}
