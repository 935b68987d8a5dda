#include "enactive/rmse_plot.hpp"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace cubsim::enactive {

void write_rmse_plot(const std::filesystem::path& png,
                     const std::vector<std::pair<int, double>>& curve, const std::string& title) {
  constexpr int kWidth = 640, kHeight = 400, kMargin = 50;
  cv::Mat3b image(kHeight, kWidth, cv::Vec3b(255, 255, 255));
  const cv::Scalar black(0, 0, 0);
  cv::rectangle(image, {kMargin, kMargin}, {kWidth - kMargin, kHeight - kMargin}, black);
  cv::putText(image, title, {kMargin, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.6, black);
  if (!curve.empty()) {
    double top = 0;
    for (const auto& point : curve) top = std::max(top, point.second);
    top = top > 0 ? top : 1;
    const double last = curve.back().first;
    const auto at = [&](const std::pair<int, double>& p) {
      return cv::Point(
          kMargin + static_cast<int>((kWidth - 2 * kMargin) * p.first / last),
          kHeight - kMargin - static_cast<int>((kHeight - 2 * kMargin) * p.second / top));
    };
    for (size_t i = 1; i < curve.size(); ++i)
      cv::line(image, at(curve[i - 1]), at(curve[i]), cv::Scalar(200, 60, 0), 2);
    cv::putText(image, cv::format("%.3f", top), {5, kMargin + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                black);
    cv::putText(
        image,
        cv::format("%d iterations; final RMSE %.4f", curve.back().first, curve.back().second),
        {kMargin, kHeight - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black);
  }
  if (!cv::imwrite(png.string(), image)) throw std::runtime_error("cannot write " + png.string());
}

}  // namespace cubsim::enactive
