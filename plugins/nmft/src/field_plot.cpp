#include "nmft/field_plot.hpp"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace nmft {

namespace {

constexpr int kWidth = 1000, kHeight = 640;
constexpr int kLeft = 70, kRight = 40, kTop = 50, kBottom = 60;

cv::Scalar field_colour(int k, int fields) {
  // Spread the hues evenly; OpenCV's 8-bit hue runs 0–179.
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(180.0 * k / std::max(fields, 1), 220, 200));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return {double(c[0]), double(c[1]), double(c[2])};
}

std::string label(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f", v);
  return text;
}

}  // namespace

void write_field_plot(const std::filesystem::path& file, const SimulationSpec& spec,
                      const SimulationResult& result) {
  cv::Mat image(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  const int plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  double top = result.object_lengths.size() ? result.object_lengths.maxCoeff() : 1.0;
  for (const auto& h : result.history)
    if (h.size()) top = std::max(top, h.maxCoeff());
  top = std::max(0.1, std::ceil(top * 10.0 + 0.5) / 10.0);
  const double samples = static_cast<double>(std::max<size_t>(result.history.size() - 1, 1));
  auto px = [&](double sample) { return kLeft + static_cast<int>(plot_w * sample / samples); };
  auto py = [&](double v) { return kTop + plot_h - static_cast<int>(plot_h * v / top); };

  const cv::Scalar axis(0, 0, 0), grid(225, 225, 225);
  for (int g = 0; g <= 10; ++g) {
    const double v = top * g / 10.0;
    cv::line(image, {kLeft, py(v)}, {kLeft + plot_w, py(v)}, grid, 1);
    cv::putText(image, label(v), {8, py(v) + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, axis, 1);
  }
  for (int g = 0; g <= 10; ++g) {
    const double sample = samples * g / 10.0;
    cv::line(image, {px(sample), kTop + plot_h}, {px(sample), kTop + plot_h + 5}, axis, 1);
    cv::putText(image, std::to_string(static_cast<long>(sample)),
                {px(sample) - 15, kTop + plot_h + 22}, cv::FONT_HERSHEY_SIMPLEX, 0.45, axis, 1);
  }
  for (const FeatureStage& stage : spec.stages) {
    if (stage.step == 0) continue;
    const int x = px(static_cast<double>(stage.step) / static_cast<double>(result.record_every));
    for (int y = kTop; y < kTop + plot_h; y += 12) cv::line(image, {x, y}, {x, y + 6}, axis, 1);
    cv::putText(image, "+" + stage.label, {x + 4, kTop + 14}, cv::FONT_HERSHEY_SIMPLEX, 0.45, axis,
                1);
  }

  const int fields = static_cast<int>(result.history.empty() ? 0 : result.history[0].size());
  for (int k = 0; k < fields; ++k) {
    const cv::Scalar colour = field_colour(k, fields);
    for (size_t s = 1; s < result.history.size(); ++s)
      cv::line(image, {px(double(s - 1)), py(result.history[s - 1][k])},
               {px(double(s)), py(result.history[s][k])}, colour, 1, cv::LINE_AA);
  }
  for (Eigen::Index i = 0; i < result.object_lengths.size(); ++i)
    cv::circle(image, {kLeft + plot_w + 12, py(result.object_lengths[i])}, 3, axis, 1, cv::LINE_AA);

  cv::rectangle(image, {kLeft, kTop}, {kLeft + plot_w, kTop + plot_h}, axis, 1);
  cv::putText(image, spec.title, {kLeft, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.6, axis, 1, cv::LINE_AA);
  cv::putText(image, "t/" + std::to_string(result.record_every), {kLeft + plot_w / 2, kHeight - 15},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, axis, 1, cv::LINE_AA);
  cv::putText(image, "field S_k = sqrt(sum S_ke^2 / d)   o = objects",
              {kLeft + 10, kTop + plot_h - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.45, axis, 1,
              cv::LINE_AA);
  bool written = false;
  try {
    written = cv::imwrite(file.string(), image);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(file.string() + ": cannot write the field plot: " + e.what());
  }
  if (!written) throw std::runtime_error(file.string() + ": cannot write the field plot");
}

}  // namespace nmft
