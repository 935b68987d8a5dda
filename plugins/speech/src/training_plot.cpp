#include "speech/training_plot.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace cubsim::speech {
namespace {

constexpr int kPanel = 480, kMargin = 50;

cv::Scalar word_colour(size_t word, size_t words) {
  cv::Mat hsv(1, 1, CV_8UC3,
              cv::Scalar(static_cast<double>(170 * word / std::max<size_t>(words, 1)), 220, 200));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const auto c = bgr.at<cv::Vec3b>(0, 0);
  return {double(c[0]), double(c[1]), double(c[2])};
}

void draw_axes(cv::Mat& image, int left, const std::string& x, const std::string& y) {
  const cv::Scalar grey(90, 90, 90);
  cv::rectangle(image, {left, kMargin}, {left + kPanel, kMargin + kPanel}, grey);
  cv::putText(image, x, {left + kPanel / 2 - 20, kMargin + kPanel + 30}, cv::FONT_HERSHEY_SIMPLEX,
              0.5, grey);
  cv::putText(image, y, {left - 45, kMargin - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.5, grey);
}

void draw_pb_paths(cv::Mat& image, const TrainingRecord& record,
                   const std::vector<std::string>& labels) {
  draw_axes(image, kMargin, "PB 1 (0..1)", "PB 2");
  auto point = [](const Eigen::VectorXd& pb) {
    return cv::Point(kMargin + static_cast<int>(pb(0) * kPanel),
                     kMargin + kPanel - static_cast<int>(pb(1) * kPanel));
  };
  // Each prototype's path in its word's colour; each word named once, at its first prototype.
  std::vector<bool> named(labels.size(), false);
  for (size_t p = 0; p < record.pb_snapshots.back().size(); ++p) {
    const size_t w = record.prototype_words.empty() ? p : record.prototype_words[p];
    const cv::Scalar colour = word_colour(w, labels.size());
    for (size_t s = 1; s < record.pb_snapshots.size(); ++s)
      cv::line(image, point(record.pb_snapshots[s - 1][p]), point(record.pb_snapshots[s][p]),
               colour, 1, cv::LINE_AA);
    const cv::Point end = point(record.pb_snapshots.back()[p]);
    cv::circle(image, end, 4, colour, cv::FILLED, cv::LINE_AA);
    if (named[w]) continue;
    named[w] = true;
    cv::putText(image, labels[w], end + cv::Point(5, -5), cv::FONT_HERSHEY_SIMPLEX, 0.38, colour, 1,
                cv::LINE_AA);
  }
}

void draw_error(cv::Mat& image, const std::vector<double>& error) {
  const int left = 2 * kMargin + kPanel + 40;
  draw_axes(image, left, "epoch", "log10 error");
  const double top = std::log10(*std::max_element(error.begin(), error.end()));
  const double bottom = std::log10(std::max(1e-6, *std::min_element(error.begin(), error.end())));
  const double range = std::max(top - bottom, 1e-3);
  std::vector<cv::Point> curve;
  for (size_t e = 0; e < error.size(); ++e)
    curve.emplace_back(
        left + static_cast<int>(kPanel * e / std::max<size_t>(error.size() - 1, 1)),
        kMargin + static_cast<int>(kPanel * (top - std::log10(std::max(error[e], 1e-6))) / range));
  cv::polylines(image, curve, false, cv::Scalar(160, 60, 20), 2, cv::LINE_AA);
  char text[96];
  std::snprintf(text, sizeof text, "%.3g .. %.3g (final %.4f)", std::pow(10, top),
                std::pow(10, bottom), error.back());
  cv::putText(image, text, {left + 10, kMargin + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
}

}  // namespace

void write_training_plot(const std::filesystem::path& path, const TrainingRecord& record,
                         const std::vector<std::string>& labels, const std::string& title) {
  if (record.pb_snapshots.empty() || record.epoch_error.empty())
    throw std::invalid_argument("no training record to plot");
  cv::Mat image(kPanel + 2 * kMargin + 40, 2 * kPanel + 3 * kMargin + 40, CV_8UC3,
                cv::Scalar(255, 255, 255));
  cv::putText(image, title, {kMargin, 28}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  draw_pb_paths(image, record, labels);
  draw_error(image, record.epoch_error);
  if (!cv::imwrite(path.string(), image))
    throw std::runtime_error(path.string() + ": cannot write the training plot");
}

}  // namespace cubsim::speech
