#include "report/chart.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "dataset/files.h"

namespace rigidcal::report::chart {
namespace {

const cv::Scalar kBlack(0, 0, 0), kGrey(200, 200, 200), kDarkGrey(90, 90, 90);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

}  // namespace

cv::Scalar SeriesColour(int index) {
  // Tableau 10 and two more (black, olive-brown), BGR: the comparison has 12 methods, and a
  // colour that wrapped round would make two of them look alike.
  static const std::array<cv::Scalar, 12> palette = {
      cv::Scalar(180, 119, 31),  cv::Scalar(14, 127, 255),  cv::Scalar(44, 160, 44),
      cv::Scalar(40, 39, 214),   cv::Scalar(189, 103, 148), cv::Scalar(75, 86, 140),
      cv::Scalar(194, 119, 227), cv::Scalar(127, 127, 127), cv::Scalar(34, 189, 188),
      cv::Scalar(207, 190, 23),  cv::Scalar(0, 0, 0),       cv::Scalar(30, 80, 120)};
  return palette[static_cast<size_t>(std::abs(index)) % palette.size()];
}

cv::Scalar Viridis(double t) {
  // Samples of matplotlib's viridis (RGB), linearly interpolated.
  static const std::array<std::array<double, 3>, 9> rgb = {{{68, 1, 84},
                                                            {71, 44, 122},
                                                            {59, 81, 139},
                                                            {44, 113, 142},
                                                            {33, 144, 141},
                                                            {39, 173, 129},
                                                            {92, 200, 99},
                                                            {170, 220, 50},
                                                            {253, 231, 37}}};
  if (!std::isfinite(t)) return cv::Scalar(220, 220, 220);
  t = std::clamp(t, 0.0, 1.0) * (rgb.size() - 1);
  const size_t i = std::min(static_cast<size_t>(t), rgb.size() - 2);
  const double f = t - static_cast<double>(i);
  std::array<double, 3> c;
  for (int k = 0; k < 3; ++k) c[k] = rgb[i][k] * (1 - f) + rgb[i + 1][k] * f;
  return cv::Scalar(c[2], c[1], c[0]);
}

std::vector<double> NiceTicks(double low, double high, int count) {
  if (!(high > low)) high = low + 1;
  const double raw = (high - low) / std::max(count - 1, 1);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double factor : {1.0, 2.0, 5.0, 10.0}) {
    step = factor * power;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double v = std::ceil(low / step - 1e-9) * step; v <= high + 1e-9 * step; v += step) {
    ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  }
  return ticks;
}

std::string TickLabel(double value, double step) {
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", std::clamp(decimals, 0, 6), value);
  return text;
}

void Text(cv::Mat& image, const std::string& text, cv::Point origin, double scale,
          const cv::Scalar& colour, int thickness) {
  cv::putText(image, text, origin, kFont, scale, colour, thickness, cv::LINE_AA);
}

void CentredText(cv::Mat& image, const std::string& text, int centre_x, int baseline_y,
                 double scale, const cv::Scalar& colour, int thickness) {
  int base = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, thickness, &base);
  Text(image, text, cv::Point(centre_x - size.width / 2, baseline_y), scale, colour, thickness);
}

void VerticalText(cv::Mat& image, const std::string& text, cv::Point centre, double scale) {
  int base = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &base);
  cv::Mat strip(size.height + base + 4, size.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  Text(strip, text, cv::Point(2, size.height + 1), scale);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect target(centre.x - turned.cols / 2, centre.y - turned.rows / 2, turned.cols,
                        turned.rows);
  const cv::Rect clipped = target & cv::Rect(0, 0, image.cols, image.rows);
  if (clipped.area() == 0) return;
  turned(cv::Rect(clipped.x - target.x, clipped.y - target.y, clipped.width, clipped.height))
      .copyTo(image(clipped));
}

cv::Mat Chart(const Axes& axes, const std::vector<Series>& series, cv::Size size) {
  cv::Mat image(size, CV_8UC3, cv::Scalar(255, 255, 255));
  const int legend_width = 250;
  const cv::Rect plot(80, 50, size.width - 80 - legend_width - 20, size.height - 50 - 70);
  double x_min = axes.x_min, x_max = axes.x_max, y_min = axes.y_min, y_max = axes.y_max;
  double data_x_min = INFINITY, data_x_max = -INFINITY, data_y_min = INFINITY,
         data_y_max = -INFINITY;
  for (const Series& s : series) {
    for (size_t i = 0; i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      data_x_min = std::min(data_x_min, s.x[i]);
      data_x_max = std::max(data_x_max, s.x[i]);
      const double low = s.y_low.empty() ? s.y[i] : s.y_low[i];
      const double high = s.y_high.empty() ? s.y[i] : s.y_high[i];
      data_y_min = std::min(data_y_min, low);
      data_y_max = std::max(data_y_max, high);
    }
  }
  if (!std::isfinite(data_x_min)) data_x_min = 0, data_x_max = 1, data_y_min = 0, data_y_max = 1;
  if (std::isnan(x_min)) x_min = data_x_min;
  if (std::isnan(x_max)) x_max = data_x_max;
  if (std::isnan(y_min)) y_min = data_y_min >= 0 ? 0.0 : data_y_min;
  if (std::isnan(y_max)) y_max = data_y_max + 0.05 * (data_y_max - y_min);
  if (!(x_max > x_min)) x_max = x_min + 1;
  if (!(y_max > y_min)) y_max = y_min + 1;
  const auto px = [&](double x) {
    return plot.x + static_cast<int>(std::lround((x - x_min) / (x_max - x_min) * plot.width));
  };
  const auto py = [&](double y) {
    return plot.y + plot.height -
           static_cast<int>(std::lround((y - y_min) / (y_max - y_min) * plot.height));
  };
  // Grid and ticks.
  const std::vector<double> y_ticks = NiceTicks(y_min, y_max);
  const double y_step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1;
  for (double y : y_ticks) {
    cv::line(image, {plot.x, py(y)}, {plot.x + plot.width, py(y)}, kGrey, 1);
    const std::string label = TickLabel(y, y_step);
    int base = 0;
    const cv::Size text = cv::getTextSize(label, kFont, 0.45, 1, &base);
    Text(image, label, {plot.x - 8 - text.width, py(y) + 5}, 0.45);
  }
  std::vector<std::pair<double, std::string>> x_ticks = axes.x_ticks;
  if (x_ticks.empty()) {
    const std::vector<double> ticks = NiceTicks(x_min, x_max);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
    for (double x : ticks) x_ticks.emplace_back(x, TickLabel(x, step));
  }
  for (const auto& [x, label] : x_ticks) {
    cv::line(image, {px(x), plot.y + plot.height}, {px(x), plot.y + plot.height + 5}, kBlack, 1);
    CentredText(image, label, px(x), plot.y + plot.height + 22, 0.45);
  }
  cv::rectangle(image, plot, kBlack, 1);
  CentredText(image, axes.title, plot.x + plot.width / 2, 30, 0.65, kBlack, 1);
  CentredText(image, axes.x_label, plot.x + plot.width / 2, size.height - 18, 0.55);
  VerticalText(image, axes.y_label, {22, plot.y + plot.height / 2}, 0.55);
  // Data, clipped to the plot.
  cv::Mat area = image(plot);
  const auto draw_line = [&](const std::vector<cv::Point>& points, const Series& s) {
    if (!s.dashed) {
      cv::polylines(area, points, false, s.colour, 2, cv::LINE_AA);
      return;
    }
    // 10 px on, 6 px off, carried across the vertices.
    double phase = 0;
    for (size_t i = 1; i < points.size(); ++i) {
      const cv::Point2d a = points[i - 1], b = points[i];
      const double length = cv::norm(b - a);
      for (double t = 0; t < length;) {
        const double in_period = std::fmod(phase + t, 16.0);
        const double step = std::min(length - t, in_period < 10 ? 10 - in_period : 16 - in_period);
        if (in_period < 10 && length > 0) {
          cv::line(area, a + (b - a) * (t / length), a + (b - a) * ((t + step) / length), s.colour,
                   2, cv::LINE_AA);
        }
        t += step;
      }
      phase = std::fmod(phase + length, 16.0);
    }
  };
  const cv::Point shift(plot.x, plot.y);
  for (const Series& s : series) {
    std::vector<cv::Point> points;
    for (size_t i = 0; i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i])) {
        if (s.line && points.size() > 1) draw_line(points, s);
        points.clear();
        continue;
      }
      const cv::Point p(px(s.x[i]), py(s.y[i]));
      points.push_back(p - shift);
      if (!s.y_low.empty()) {
        const cv::Point low(px(s.x[i]), py(s.y_low[i])), high(px(s.x[i]), py(s.y_high[i]));
        cv::line(area, low - shift, high - shift, s.colour, 1, cv::LINE_AA);
        cv::line(area, low - shift + cv::Point(-4, 0), low - shift + cv::Point(4, 0), s.colour, 1);
        cv::line(area, high - shift + cv::Point(-4, 0), high - shift + cv::Point(4, 0), s.colour,
                 1);
      }
      if (s.markers) cv::circle(area, p - shift, 4, s.colour, cv::FILLED, cv::LINE_AA);
    }
    if (s.line && points.size() > 1) draw_line(points, s);
  }
  // Legend.
  int y = plot.y + 10;
  const int x = plot.x + plot.width + 20;
  for (const Series& s : series) {
    if (s.label.empty()) continue;
    if (s.line && !s.dashed) cv::line(image, {x, y}, {x + 26, y}, s.colour, 2, cv::LINE_AA);
    if (s.line && s.dashed) {
      cv::line(image, {x, y}, {x + 10, y}, s.colour, 2, cv::LINE_AA);
      cv::line(image, {x + 16, y}, {x + 26, y}, s.colour, 2, cv::LINE_AA);
    }
    if (s.markers) cv::circle(image, {x + 13, y}, 4, s.colour, cv::FILLED, cv::LINE_AA);
    Text(image, s.label, {x + 34, y + 5}, 0.45);
    y += 22;
  }
  return image;
}

cv::Mat StackedBars(const Bars& bars, int width) {
  const int bar_height = 22, gap = 10, top = 50, bottom = 60, legend_width = 290;
  int note_width = 0;
  for (const std::string& note : bars.notes) {
    int base = 0;
    note_width = std::max(note_width, cv::getTextSize(note, kFont, 0.45, 1, &base).width + 16);
  }
  int label_width = 0;
  for (const std::string& category : bars.categories) {
    int base = 0;
    label_width = std::max(label_width, cv::getTextSize(category, kFont, 0.45, 1, &base).width);
  }
  const int rows = static_cast<int>(bars.categories.size());
  const int legend_rows = static_cast<int>(bars.stacks.size()) + (bars.marks.empty() ? 0 : 1);
  const int plot_height = std::max(rows * (bar_height + gap) + gap, legend_rows * 22 + 20);
  cv::Mat image(top + plot_height + bottom, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect plot(label_width + 20, top,
                      width - label_width - 20 - note_width - legend_width - 20, plot_height);
  double x_max = 0;
  for (int c = 0; c < rows; ++c) {
    double sum = 0;
    for (double v : bars.values[static_cast<size_t>(c)]) sum += std::isfinite(v) ? v : 0.0;
    x_max = std::max(x_max, sum);
    for (const std::vector<double>* marks : {&bars.marks, &bars.mark_high}) {
      if (static_cast<int>(marks->size()) > c && std::isfinite((*marks)[static_cast<size_t>(c)])) {
        x_max = std::max(x_max, (*marks)[static_cast<size_t>(c)]);
      }
    }
  }
  if (!(x_max > 0)) x_max = 1;
  const std::vector<double> ticks = NiceTicks(0, x_max * 1.05);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
  x_max = std::max(x_max * 1.05, ticks.back());
  const auto px = [&](double x) {
    return plot.x + static_cast<int>(std::lround(x / x_max * plot.width));
  };
  for (double x : ticks) {
    cv::line(image, {px(x), plot.y}, {px(x), plot.y + plot.height}, kGrey, 1);
    CentredText(image, TickLabel(x, step), px(x), plot.y + plot.height + 20, 0.45);
  }
  cv::rectangle(image, plot, kBlack, 1);
  CentredText(image, bars.title, width / 2, 30, 0.65, kBlack, 1);
  CentredText(image, bars.x_label, plot.x + plot.width / 2, image.rows - 16, 0.55);
  for (int c = 0; c < rows; ++c) {
    const int y = plot.y + gap + c * (bar_height + gap);
    int base = 0;
    const cv::Size text =
        cv::getTextSize(bars.categories[static_cast<size_t>(c)], kFont, 0.45, 1, &base);
    Text(image, bars.categories[static_cast<size_t>(c)], {plot.x - 8 - text.width, y + 16}, 0.45);
    double at = 0;
    const std::vector<double>& values = bars.values[static_cast<size_t>(c)];
    for (size_t s = 0; s < values.size(); ++s) {
      if (!(std::isfinite(values[s]) && values[s] > 0)) continue;
      const int x0 = px(at), x1 = px(at + values[s]);
      if (x1 > x0) {
        cv::rectangle(image, cv::Rect(x0, y, x1 - x0, bar_height),
                      SeriesColour(static_cast<int>(s)), cv::FILLED);
      }
      at += values[s];
    }
    if (static_cast<int>(bars.notes.size()) > c) {
      Text(image, bars.notes[static_cast<size_t>(c)], {plot.x + plot.width + 8, y + 16}, 0.45);
    }
    if (static_cast<int>(bars.marks.size()) > c &&
        std::isfinite(bars.marks[static_cast<size_t>(c)])) {
      const int x = px(bars.marks[static_cast<size_t>(c)]);
      cv::line(image, {x, y - 3}, {x, y + bar_height + 3}, kBlack, 2);
      const bool has_interval = static_cast<int>(bars.mark_low.size()) > c &&
                                std::isfinite(bars.mark_low[static_cast<size_t>(c)]) &&
                                std::isfinite(bars.mark_high[static_cast<size_t>(c)]);
      if (has_interval) {
        const int low = px(bars.mark_low[static_cast<size_t>(c)]);
        const int high = px(bars.mark_high[static_cast<size_t>(c)]);
        const int ym = y + bar_height + 5;
        cv::line(image, {low, ym}, {high, ym}, kBlack, 1);
        cv::line(image, {low, ym - 3}, {low, ym + 3}, kBlack, 1);
        cv::line(image, {high, ym - 3}, {high, ym + 3}, kBlack, 1);
      }
    }
  }
  int y = plot.y + 14;
  const int x = plot.x + plot.width + note_width + 20;
  for (size_t s = 0; s < bars.stacks.size(); ++s) {
    cv::rectangle(image, cv::Rect(x, y - 8, 26, 14), SeriesColour(static_cast<int>(s)), cv::FILLED);
    Text(image, bars.stacks[s], {x + 34, y + 5}, 0.45);
    y += 22;
  }
  if (!bars.marks.empty()) {
    cv::line(image, {x + 13, y - 9}, {x + 13, y + 7}, kBlack, 2);
    Text(image, bars.mark_label, {x + 34, y + 5}, 0.45);
  }
  return image;
}

cv::Mat Tile(const std::vector<cv::Mat>& panels, int columns) {
  if (panels.empty()) return cv::Mat(10, 10, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Size cell = panels.front().size();
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  const int used_columns = std::min(columns, static_cast<int>(panels.size()));
  cv::Mat out(rows * cell.height, used_columns * cell.width, CV_8UC3, cv::Scalar(255, 255, 255));
  for (size_t i = 0; i < panels.size(); ++i) {
    cv::Mat panel;
    cv::resize(panels[i], panel, cell);
    const int r = static_cast<int>(i) / columns, c = static_cast<int>(i) % columns;
    panel.copyTo(out(cv::Rect(c * cell.width, r * cell.height, cell.width, cell.height)));
  }
  return out;
}

cv::Mat WithTitle(const cv::Mat& image, const std::string& title, double scale) {
  cv::Mat out(image.rows + 44, image.cols, CV_8UC3, cv::Scalar(255, 255, 255));
  image.copyTo(out(cv::Rect(0, 44, image.cols, image.rows)));
  CentredText(out, title, out.cols / 2, 30, scale, kBlack, 1);
  (void)kDarkGrey;
  return out;
}

void WritePng(const std::filesystem::path& file, const cv::Mat& bgr) {
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", bgr, bytes, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
    throw std::runtime_error(file.string() + ": cannot encode the figure");
  }
  dataset::WriteFileAtomically(file, std::string(bytes.begin(), bytes.end()));
}

}  // namespace rigidcal::report::chart
