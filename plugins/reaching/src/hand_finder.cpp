#include "reaching/hand_finder.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "reaching/frames.hpp"

namespace reaching {

struct HandFinder::Templates {
  std::vector<std::vector<cv::Mat>> scaled;  // [template][scale], grey
};

namespace {

cv::Mat grey_of(const cubsim::Image& image) {
  if (image.channels != 3 && image.channels != 1)
    throw std::runtime_error("hand finder: eye images must be RGB or grey");
  cv::Mat wrapped(static_cast<int>(image.height), static_cast<int>(image.width),
                  image.channels == 3 ? CV_8UC3 : CV_8UC1, const_cast<uint8_t*>(image.pixels.data()));
  if (image.channels == 1) return wrapped.clone();
  cv::Mat grey;
  cv::cvtColor(wrapped, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

struct Best {
  double score = -2;
  cv::Point location;
  int which = -1, scale = -1;
};

void match_into(const cv::Mat& image, const cv::Mat& templ, cv::Rect area, Best& best, int which,
                int scale) {
  area &= cv::Rect(0, 0, image.cols, image.rows);
  if (area.width < templ.cols || area.height < templ.rows) return;
  cv::Mat scores;
  cv::matchTemplate(image(area), templ, scores, cv::TM_CCOEFF_NORMED);
  double max_score = 0;
  cv::Point at;
  cv::minMaxLoc(scores, nullptr, &max_score, nullptr, &at);
  if (max_score > best.score) best = {max_score, at + area.tl(), which, scale};
}

Eigen::Vector3d ray_in_world(const cubsim::Image& image, const Eigen::Vector2d& px) {
  const Eigen::Vector3d in_camera((px.x() - image.cx) / image.fx, (px.y() - image.cy) / image.fy, 1.0);
  return (to_isometry(image.pose).linear() * in_camera).normalized();
}

}  // namespace

HandFinder::HandFinder(HandFinderSettings settings)
    : settings_(std::move(settings)), templates_(std::make_unique<Templates>()) {
  if (settings_.template_files.empty())
    throw std::runtime_error("hand finder: no template files given");
  if (settings_.scales.empty()) throw std::runtime_error("hand finder: no template scales given");
  for (double s : settings_.scales)
    if (!(s > 0.2 && s < 5))
      throw std::runtime_error("hand finder: template scale " + std::to_string(s) +
                               " is out of range (0.2, 5)");
  for (const std::string& file : settings_.template_files) {
    const cv::Mat grey = cv::imread(file, cv::IMREAD_GRAYSCALE);
    if (grey.empty())
      throw std::runtime_error(file + ": cannot read this hand template (missing, or not an "
                                      "image); make the templates with reaching_templates");
    std::vector<cv::Mat> scaled;
    for (double s : settings_.scales) {
      cv::Mat resized;
      cv::resize(grey, resized, cv::Size(), s, s, cv::INTER_AREA);
      scaled.push_back(resized);
    }
    templates_->scaled.push_back(scaled);
  }
}

HandFinder::~HandFinder() = default;

std::optional<Eigen::Vector3d> HandFinder::locate(const cubsim::Image& left,
                                                  const cubsim::Image& right) {
  last_.reset();
  const cv::Mat l = grey_of(left), r = grey_of(right);
  Best in_left;
  for (size_t t = 0; t < templates_->scaled.size(); ++t)
    for (size_t s = 0; s < settings_.scales.size(); ++s)
      match_into(l, templates_->scaled[t][s], cv::Rect(0, 0, l.cols, l.rows), in_left,
                 static_cast<int>(t), static_cast<int>(s));
  if (in_left.score < settings_.min_score) return std::nullopt;
  const cv::Mat& templ = templates_->scaled[in_left.which][in_left.scale];
  const int band = static_cast<int>(settings_.max_row_offset);
  Best in_right;
  match_into(r, templ, cv::Rect(0, in_left.location.y - band, r.cols, templ.rows + 2 * band),
             in_right, in_left.which, in_left.scale);
  if (in_right.score < settings_.min_score) return std::nullopt;
  const Eigen::Vector2d half(templ.cols / 2.0, templ.rows / 2.0);
  HandMatch match{Eigen::Vector2d(in_left.location.x, in_left.location.y) + half,
                  Eigen::Vector2d(in_right.location.x, in_right.location.y) + half,
                  std::min(in_left.score, in_right.score)};
  last_ = match;
  return triangulate(left, match.left_px, right, match.right_px);
}

std::optional<Eigen::Vector3d> triangulate(const cubsim::Image& left, const Eigen::Vector2d& left_px,
                                           const cubsim::Image& right,
                                           const Eigen::Vector2d& right_px) {
  const Eigen::Vector3d o1(left.pose[0], left.pose[1], left.pose[2]);
  const Eigen::Vector3d o2(right.pose[0], right.pose[1], right.pose[2]);
  const Eigen::Vector3d d1 = ray_in_world(left, left_px), d2 = ray_in_world(right, right_px);
  const Eigen::Vector3d w = o1 - o2;
  const double b = d1.dot(d2), d = d1.dot(w), e = d2.dot(w);
  const double denominator = 1.0 - b * b;
  if (denominator < 1e-9) return std::nullopt;
  const double s = (b * e - d) / denominator, t = (e - b * d) / denominator;
  if (s <= 0 || t <= 0) return std::nullopt;
  return 0.5 * ((o1 + s * d1) + (o2 + t * d2));
}

std::optional<Eigen::Vector2d> project(const cubsim::Image& image, const Eigen::Vector3d& world) {
  const Eigen::Vector3d c = to_isometry(image.pose).inverse() * world;
  if (c.z() <= 1e-6) return std::nullopt;
  return Eigen::Vector2d(image.fx * c.x() / c.z() + image.cx, image.fy * c.y() / c.z() + image.cy);
}

}  // namespace reaching
