#include "report/chart.h"

#include <gtest/gtest.h>

namespace rigidcal::report::chart {
namespace {

TEST(NiceTicks, RoundStepsCoveringTheRange) {
  const std::vector<double> ticks = NiceTicks(0, 7.3, 6);
  ASSERT_GE(ticks.size(), 4u);
  EXPECT_DOUBLE_EQ(ticks.front(), 0);
  EXPECT_DOUBLE_EQ(ticks[1], 2);
  EXPECT_LE(ticks.back(), 7.3);
  EXPECT_EQ(TickLabel(0.25, 0.05), "0.25");
  EXPECT_EQ(TickLabel(20, 5), "20");
}

TEST(Chart, DrawsIntoTheRequestedSize) {
  Series s;
  s.label = "a";
  s.x = {1, 2, 3};
  s.y = {0.1, 0.3, NAN};
  s.y_low = {0.05, 0.2, NAN};
  s.y_high = {0.2, 0.4, NAN};
  Axes axes;
  axes.title = "t";
  const cv::Mat image = Chart(axes, {s}, cv::Size(800, 500));
  EXPECT_EQ(image.cols, 800);
  EXPECT_EQ(image.rows, 500);
  EXPECT_EQ(image.type(), CV_8UC3);
  const cv::Mat tiled = Tile({image, image, image}, 2);
  EXPECT_EQ(tiled.cols, 1600);
  EXPECT_EQ(tiled.rows, 1000);
}

TEST(Viridis, EndsAndMissingValues) {
  EXPECT_EQ(Viridis(0), cv::Scalar(84, 1, 68));  // BGR of (68, 1, 84)
  EXPECT_EQ(Viridis(1), cv::Scalar(37, 231, 253));
  EXPECT_EQ(Viridis(NAN), cv::Scalar(220, 220, 220));
}

}  // namespace
}  // namespace rigidcal::report::chart
