#pragma once
// A small charting kit on OpenCV's drawing functions, for the benchmark figures: axes with "nice"
// ticks, labels, a legend, error bars; a colour scale; tiling panels; atomic PNG writes. Images
// are BGR (OpenCV's order), white background.

#include <filesystem>
#include <limits>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

namespace rigidcal::report::chart {

/// A qualitative palette (BGR), distinguishable for up to 10 series.
cv::Scalar SeriesColour(int index);
/// The viridis colour map at t in [0, 1] (BGR).
cv::Scalar Viridis(double t);

/// Ticks for [low, high]: about `count` round values (1, 2, 5 times a power of ten).
std::vector<double> NiceTicks(double low, double high, int count = 6);
/// A tick's text: no more decimals than the step needs.
std::string TickLabel(double value, double step);

void Text(cv::Mat& image, const std::string& text, cv::Point origin, double scale = 0.5,
          const cv::Scalar& colour = cv::Scalar(0, 0, 0), int thickness = 1);
/// Text centred horizontally on `centre_x`.
void CentredText(cv::Mat& image, const std::string& text, int centre_x, int baseline_y,
                 double scale = 0.5, const cv::Scalar& colour = cv::Scalar(0, 0, 0),
                 int thickness = 1);
/// Text turned by 90 degrees (reading upwards), centred on `centre` (for a y-axis label).
void VerticalText(cv::Mat& image, const std::string& text, cv::Point centre, double scale = 0.5);

struct Series {
  std::string label;
  std::vector<double> x, y;
  std::vector<double> y_low, y_high;  ///< Optional error bars (same size as y).
  cv::Scalar colour = cv::Scalar(0, 0, 0);
  bool line = true;
  bool dashed = false;  ///< The line drawn in dashes (a prediction beside the measurements).
  bool markers = false;
};

struct Axes {
  std::string title, x_label, y_label;
  double x_min = std::numeric_limits<double>::quiet_NaN(), x_max = x_min;
  double y_min = x_min, y_max = x_min;  ///< NaN: from the data (y_min 0 when all data >= 0).
  /// Custom x ticks (value, text); empty: nice ticks.
  std::vector<std::pair<double, std::string>> x_ticks;
};

/// A line/scatter chart with its legend on the right.
cv::Mat Chart(const Axes& axes, const std::vector<Series>& series, cv::Size size = {1100, 620});

/// A horizontal stacked bar chart: one bar per category (a row, labelled on the left), made of one
/// segment per stack (a colour, named in the legend on the right). `values[c][s]` is category c's
/// segment of stack s (>= 0; NaN or 0: none). `marks[c]` (optional, NaN: none) draws a black tick
/// across bar c at that value, with the interval `mark_low`..`mark_high` as a line beside it.
struct Bars {
  std::string title, x_label;
  std::vector<std::string> categories, stacks;
  std::vector<std::vector<double>> values;
  std::vector<double> marks, mark_low, mark_high;
  std::string mark_label;          ///< The legend's word for the tick.
  std::vector<std::string> notes;  ///< Optional: a text right of each bar (its total, say).
};
cv::Mat StackedBars(const Bars& bars, int width = 1300);

/// Panels tiled row by row, `columns` wide, on white; all panels take the first one's size.
cv::Mat Tile(const std::vector<cv::Mat>& panels, int columns);

/// A title band above an image.
cv::Mat WithTitle(const cv::Mat& image, const std::string& title, double scale = 0.7);

/// Writes a BGR image as PNG atomically (dataset::WriteFileAtomically). Throws std::runtime_error.
void WritePng(const std::filesystem::path& file, const cv::Mat& bgr);

}  // namespace rigidcal::report::chart
