#include "reaching/plots.hpp"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "reaching/arm.hpp"

namespace reaching {

namespace {

constexpr int kWidth = 900, kPanelHeight = 220, kLeft = 70, kRight = 20, kTop = 28, kBottom = 30;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

void draw_panel(cv::Mat& image, int y0, const std::string& title, const std::vector<Series>& series,
                const std::string& x_label) {
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  for (const Series& s : series)
    for (size_t i = 0; i < s.ys.size(); ++i) {
      const double x = s.xs.empty() ? static_cast<double>(i) : s.xs[i];
      x_min = std::min(x_min, x), x_max = std::max(x_max, x);
      y_min = std::min(y_min, s.ys[i]), y_max = std::max(y_max, s.ys[i]);
    }
  if (x_max <= x_min) x_max = x_min + 1;
  if (y_max <= y_min) y_max = y_min + 1e-3;
  const double pad = 0.05 * (y_max - y_min);
  y_min -= pad, y_max += pad;
  const cv::Rect area(kLeft, y0 + kTop, kWidth - kLeft - kRight, kPanelHeight - kTop - kBottom);
  cv::rectangle(image, area, cv::Scalar(0, 0, 0), 1);
  auto to_pixel = [&](double x, double y) {
    return cv::Point(
        area.x + static_cast<int>((x - x_min) / (x_max - x_min) * area.width),
        area.y + area.height - static_cast<int>((y - y_min) / (y_max - y_min) * area.height));
  };
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  cv::putText(image, title, {kLeft, y0 + 18}, font, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(image, number(y_max), {4, area.y + 10}, font, 0.4, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  cv::putText(image, number(y_min), {4, area.y + area.height}, font, 0.4, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  cv::putText(image, number(x_min), {area.x, area.y + area.height + 14}, font, 0.4,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(image, number(x_max) + " " + x_label,
              {area.x + area.width - 160, area.y + area.height + 14}, font, 0.4,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  int legend_x = kWidth - kRight - 10;
  for (auto it = series.rbegin(); it != series.rend(); ++it) {
    const cv::Scalar colour(it->b * 255, it->g * 255, it->r * 255);
    std::vector<cv::Point> points;
    for (size_t i = 0; i < it->ys.size(); ++i)
      points.push_back(to_pixel(it->xs.empty() ? static_cast<double>(i) : it->xs[i], it->ys[i]));
    cv::polylines(image, points, false, colour, 1, cv::LINE_AA);
    legend_x -= 8 * static_cast<int>(it->label.size()) + 16;
    cv::putText(image, it->label, {legend_x, y0 + 18}, font, 0.45, colour, 1, cv::LINE_AA);
  }
}

}  // namespace

void plot_panels(const std::string& path, const std::vector<std::string>& titles,
                 const std::vector<std::vector<Series>>& panels, const std::string& x_label) {
  cv::Mat image(kPanelHeight * static_cast<int>(panels.size()), kWidth, CV_8UC3,
                cv::Scalar(255, 255, 255));
  for (size_t p = 0; p < panels.size(); ++p)
    draw_panel(image, static_cast<int>(p) * kPanelHeight, titles[p], panels[p], x_label);
  if (!cv::imwrite(path, image)) throw std::runtime_error(path + ": cannot write the plot");
}

void plot_rmse_curve(const std::string& path, const std::vector<RmsePoint>& curve) {
  Series train{"training", {}, {}, 0.1, 0.3, 0.9}, test{"test", {}, {}, 0.9, 0.2, 0.1};
  for (const RmsePoint& p : curve) {
    train.xs.push_back(static_cast<double>(p.iteration));
    train.ys.push_back(p.train_rmse);
    test.xs.push_back(static_cast<double>(p.iteration));
    test.ys.push_back(p.test_rmse);
  }
  plot_panels(path, {"RMSE (normalised joints), Figure 41"},
              {{train, test}}, "iterations");
}

void plot_joint_fit(const std::string& path, const ReachingModel& model,
                    const std::vector<BabbleSample>& test, int count) {
  const size_t n = std::min<size_t>(test.size(), static_cast<size_t>(std::max(0, count)));
  std::vector<std::string> titles;
  std::vector<std::vector<Series>> panels;
  for (int j = 0; j < kArmJoints; ++j) {
    Series original{"original position", {}, {}, 0.1, 0.3, 0.9};
    Series achieved{"network output", {}, {}, 0.9, 0.2, 0.1};
    for (size_t i = 0; i < n; ++i) {
      original.ys.push_back(model.joints().normalise(test[i].joints)[j]);
      achieved.ys.push_back(model.normalised_joints_for(test[i].measured)[j]);
    }
    titles.push_back(std::string(1, static_cast<char>('a' + j)) + ") " + joint_labels()[j] +
                     " (normalised), Figure 42");
    panels.push_back({original, achieved});
  }
  plot_panels(path, titles, panels, "test sample");
}

void plot_reach_results(const std::string& path, const std::vector<Eigen::Vector3d>& targets,
                        const std::vector<Eigen::Vector3d>& hands) {
  std::vector<std::string> titles;
  std::vector<std::vector<Series>> panels;
  const char* axes[] = {"X", "Y", "Z"};
  for (int k = 0; k < 3; ++k) {
    Series object{"object", {}, {}, 0.1, 0.3, 0.9}, hand{"hand", {}, {}, 0.9, 0.2, 0.1};
    for (const auto& t : targets) object.ys.push_back(t[k]);
    for (const auto& h : hands) hand.ys.push_back(h[k]);
    titles.push_back(
        std::string(1, static_cast<char>('a' + k)) + ") " + axes[k] +
        " (m, root frame), Figure 44");
    panels.push_back({object, hand});
  }
  plot_panels(path, titles, panels, "trial");
}

}  // namespace reaching
