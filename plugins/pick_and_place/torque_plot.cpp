#include "torque_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace pick_and_place {

namespace {

constexpr int kPanelW = 520, kPanelH = 300;
constexpr int kLeft = 60, kRight = 20, kTop = 36, kBottom = 44;

std::string label(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", v);
  return text;
}

// A tick spacing of 1, 2 or 5 times a power of ten giving about five intervals over span.
double tick_step(double span) {
  const double raw = span / 5.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) return m * decade;
  return 10.0 * decade;
}

void draw_panel(cv::Mat& image, cv::Rect area, const std::vector<double>& time,
                const Panel& panel) {
  const cv::Scalar ink(0, 0, 0), grid(225, 225, 225), curve(160, 60, 20);
  const int x0 = area.x + kLeft, y0 = area.y + kTop;
  const int w = area.width - kLeft - kRight, h = area.height - kTop - kBottom;
  double lo = 0, hi = 0;
  for (double v : panel.values) lo = std::min(lo, v), hi = std::max(hi, v);
  const double step = tick_step(std::max(hi - lo, 0.5));
  lo = std::floor(lo / step) * step, hi = std::ceil(hi / step) * step;
  if (hi - lo < step) hi = lo + step;
  const double t_end = time.empty() ? 1.0 : std::max(time.back(), 1e-9);
  auto px = [&](double t) { return x0 + static_cast<int>(std::lround(w * t / t_end)); };
  auto py = [&](double v) {
    return y0 + h - static_cast<int>(std::lround(h * (v - lo) / (hi - lo)));
  };

  for (double v = lo; v <= hi + step / 2; v += step) {
    cv::line(image, {x0, py(v)}, {x0 + w, py(v)},
             std::abs(v) < step / 2 ? cv::Scalar(150, 150, 150) : grid, 1);
    cv::putText(image, label(std::abs(v) < step / 2 ? 0 : v), {area.x + 8, py(v) + 5},
                cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1, cv::LINE_AA);
  }
  const double t_step = tick_step(t_end);
  for (double t = 0; t <= t_end + t_step / 100; t += t_step) {
    cv::line(image, {px(t), y0 + h}, {px(t), y0 + h + 4}, ink, 1);
    cv::putText(image, label(t), {px(t) - 8, y0 + h + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1,
                cv::LINE_AA);
  }
  cv::rectangle(image, {x0, y0}, {x0 + w, y0 + h}, ink, 1);
  std::vector<cv::Point> points;
  for (size_t i = 0; i < time.size() && i < panel.values.size(); ++i)
    points.emplace_back(px(time[i]), py(panel.values[i]));
  if (points.size() > 1) cv::polylines(image, points, false, curve, 1, cv::LINE_AA);
  cv::putText(image, panel.title, {x0, area.y + 24}, cv::FONT_HERSHEY_SIMPLEX, 0.55, ink, 1,
              cv::LINE_AA);
  cv::putText(image, "Nm", {area.x + 8, y0 - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1,
              cv::LINE_AA);
  cv::putText(image, "time (s)", {x0 + w - 60, y0 + h + 36}, cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1,
              cv::LINE_AA);
}

}  // namespace

void write_torque_plot(const std::filesystem::path& file, const std::vector<double>& time,
                       const std::vector<Panel>& panels, int columns) {
  const int rows = static_cast<int>((panels.size() + columns - 1) / columns);
  cv::Mat image(rows * kPanelH, columns * kPanelW, CV_8UC3, cv::Scalar(255, 255, 255));
  for (size_t p = 0; p < panels.size(); ++p) {
    const int r = static_cast<int>(p) % rows, c = static_cast<int>(p) / rows;  // down, then across
    draw_panel(image, cv::Rect(c * kPanelW, r * kPanelH, kPanelW, kPanelH), time, panels[p]);
  }
  if (!cv::imwrite(file.string(), image))
    throw std::runtime_error("pick_and_place: cannot write " + file.string());
}

}  // namespace pick_and_place
