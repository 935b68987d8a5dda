#include "grasping/attempt_log.hpp"

#include <algorithm>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace grasping {

namespace {

constexpr int kWidth = 900, kHeight = 520;
constexpr int kLeft = 70, kRight = 30, kTop = 50, kBottom = 60;

struct Series {
  std::vector<double> values;
  cv::Scalar colour;
  std::string label;
};

// A line plot over attempts 1..n with a 0..top y axis.
void write_plot(const std::filesystem::path& file, const std::string& title,
                const std::string& y_label, const std::vector<Series>& series, double top) {
  cv::Mat image(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  const int w = kWidth - kLeft - kRight, h = kHeight - kTop - kBottom;
  const size_t n = series.empty() ? 0 : series.front().values.size();
  const double span = static_cast<double>(std::max<size_t>(n, 2) - 1);
  auto px = [&](double attempt) { return kLeft + static_cast<int>(w * (attempt - 1) / span); };
  auto py = [&](double v) { return kTop + h - static_cast<int>(h * v / top); };
  const cv::Scalar black(0, 0, 0), grid(225, 225, 225);
  for (int g = 0; g <= 5; ++g) {
    const double v = top * g / 5;
    cv::line(image, {kLeft, py(v)}, {kLeft + w, py(v)}, grid, 1);
    char text[32];
    std::snprintf(text, sizeof(text), top > 5 ? "%.0f" : "%.1f", v);
    cv::putText(image, text, {10, py(v) + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1);
  }
  const size_t tick = std::max<size_t>(1, n / 10);
  for (size_t a = 1; a <= n; a += tick)
    cv::putText(image, std::to_string(a), {px(double(a)) - 6, kTop + h + 20},
                cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1);
  int legend_y = kTop + 18;
  for (const Series& s : series) {
    for (size_t i = 1; i < s.values.size(); ++i)
      cv::line(image, {px(double(i)), py(s.values[i - 1])}, {px(double(i + 1)), py(s.values[i])},
               s.colour, 2, cv::LINE_AA);
    for (size_t i = 0; i < s.values.size(); ++i)
      cv::circle(image, {px(double(i + 1)), py(s.values[i])}, 3, s.colour, -1, cv::LINE_AA);
    if (!s.label.empty()) {
      cv::line(image, {kLeft + 12, legend_y - 4}, {kLeft + 36, legend_y - 4}, s.colour, 2);
      cv::putText(image, s.label, {kLeft + 42, legend_y}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1);
      legend_y += 18;
    }
  }
  cv::rectangle(image, {kLeft, kTop}, {kLeft + w, kTop + h}, black, 1);
  cv::putText(image, title, {kLeft, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.6, black, 1, cv::LINE_AA);
  cv::putText(image, "attempt", {kLeft + w / 2 - 30, kHeight - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
              black, 1, cv::LINE_AA);
  cv::putText(image, y_label, {kLeft + 4, kTop - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1);
  if (!cv::imwrite(file.string(), image))
    throw std::runtime_error("cannot write the plot " + file.string());
}

}  // namespace

void AttemptLog::write_csv(const std::filesystem::path& file) const {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << "attempt,object,position,on_table,held_steps,reward,grabbed,touching,pushed_m,carried,"
         "released,used,grabbed_total,lost_total\n";
  int grabbed = 0, lost = 0;
  for (const Attempt& a : attempts_) {
    (a.grabbed ? grabbed : lost) += 1;
    out << a.number << ',' << a.object << ',' << a.position << ',' << (a.on_support ? 1 : 0) << ','
        << a.held_steps << ',' << a.reward << ',' << (a.grabbed ? 1 : 0) << ',' << a.touching << ','
        << a.pushed << ',' << (a.carried ? 1 : 0) << ',' << (a.released ? 1 : 0) << ','
        << grabbed + lost << ',' << grabbed << ',' << lost << '\n';
  }
}

void AttemptLog::write_reward_plot(const std::filesystem::path& file) const {
  Series reward{{}, cv::Scalar(180, 60, 20), ""};
  for (const Attempt& a : attempts_) reward.values.push_back(a.reward);
  write_plot(file, "Grasp reward per training attempt (thesis Figure 48)", "reward", {reward}, 1.0);
}

void AttemptLog::write_count_plot(const std::filesystem::path& file) const {
  Series used{{}, cv::Scalar(40, 40, 220), "objects used"};
  Series grabbed{{}, cv::Scalar(0, 190, 230), "objects grabbed"};
  Series lost{{}, cv::Scalar(40, 170, 40), "objects lost"};
  int g = 0, l = 0;
  for (const Attempt& a : attempts_) {
    (a.grabbed ? g : l) += 1;
    used.values.push_back(g + l);
    grabbed.values.push_back(g);
    lost.values.push_back(l);
  }
  const double top = std::max<double>(1, static_cast<double>(attempts_.size()));
  write_plot(file, "Objects used, grabbed and lost (thesis Figure 49)", "objects",
             {used, grabbed, lost}, top);
}

}  // namespace grasping
