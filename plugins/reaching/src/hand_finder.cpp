#include "reaching/hand_finder.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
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
                  image.channels == 3 ? CV_8UC3 : CV_8UC1,
                  const_cast<uint8_t*>(image.pixels.data()));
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
  const Eigen::Vector3d in_camera((px.x() - image.cx) / image.fx, (px.y() - image.cy) / image.fy,
                                  1.0);
  return (to_isometry(image.pose).linear() * in_camera).normalized();
}

// Every PNG in a folder (sorted), or the file itself.
std::vector<std::string> expand_folders(const std::vector<std::string>& entries) {
  std::vector<std::string> files;
  for (const std::string& entry : entries) {
    if (!std::filesystem::is_directory(entry)) {
      files.push_back(entry);
      continue;
    }
    std::vector<std::string> in_folder;
    for (const auto& f : std::filesystem::directory_iterator(entry))
      if (f.path().extension() == ".png") in_folder.push_back(f.path().string());
    if (in_folder.empty())
      throw std::runtime_error(entry + ": no hand templates (*.png) in this folder");
    std::sort(in_folder.begin(), in_folder.end());
    files.insert(files.end(), in_folder.begin(), in_folder.end());
  }
  return files;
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
  for (const std::string& file : expand_folders(settings_.template_files)) {
    const cv::Mat grey = cv::imread(file, cv::IMREAD_GRAYSCALE);
    if (grey.empty())
      throw std::runtime_error(file +
                               ": cannot read this hand template (missing, or not an "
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

namespace {

cv::Mat skin_mask(const cubsim::Image& image, const HandFinderSettings& s) {
  cv::Mat rgb(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC3,
              const_cast<uint8_t*>(image.pixels.data()));
  cv::Mat hsv, mask;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);  // OpenCV: hue 0-180, saturation and value 0-255
  cv::inRange(hsv, cv::Scalar(s.skin_hue_low / 2, s.skin_sat_low * 255, s.skin_val_low * 255),
              cv::Scalar(s.skin_hue_high / 2, s.skin_sat_high * 255, 255), mask);
  return mask;
}

double skin_fraction(const cv::Mat& mask, const cv::Rect& window) {
  const cv::Rect inside = window & cv::Rect(0, 0, mask.cols, mask.rows);
  if (inside.area() == 0) return 0;
  return cv::countNonZero(mask(inside)) / static_cast<double>(window.area());
}

// The search area: the skin-coloured pixels' bounding box, grown by `grow` on every side.
std::optional<cv::Rect> skin_area(const cv::Mat& mask, int grow) {
  if (cv::countNonZero(mask) < 20) return std::nullopt;
  const cv::Rect box = cv::boundingRect(mask);
  return cv::Rect(box.x - grow, box.y - grow, box.width + 2 * grow, box.height + 2 * grow) &
         cv::Rect(0, 0, mask.cols, mask.rows);
}

// The best pair of matches of any template and scale, searching the left image within `area`.
std::optional<HandMatch> best_pair(const cv::Mat& l, const cv::Mat& r, const cv::Mat& l_skin,
                                   const cv::Mat& r_skin,
                                   const std::vector<std::vector<cv::Mat>>& templates,
                                   const HandFinderSettings& settings, const cv::Rect& area) {
  std::optional<HandMatch> best;
  const int band = static_cast<int>(settings.max_row_offset);
  for (size_t t = 0; t < templates.size(); ++t)
    for (size_t s = 0; s < templates[t].size(); ++s) {
      const cv::Mat& templ = templates[t][s];
      Best left;
      match_into(l, templ, area, left, 0, 0);
      if (left.score < settings.min_score || (best && left.score <= best->score)) continue;
      if (skin_fraction(l_skin, cv::Rect(left.location, templ.size())) < settings.min_skin_fraction)
        continue;
      const int x0 = left.location.x - static_cast<int>(settings.max_disparity);
      const int x1 = left.location.x - static_cast<int>(settings.min_disparity) + templ.cols;
      Best right;
      match_into(r, templ, cv::Rect(x0, left.location.y - band, x1 - x0, templ.rows + 2 * band),
                 right, 0, 0);
      const double score = std::min(left.score, right.score);
      if (right.score < settings.min_score || (best && score <= best->score)) continue;
      if (skin_fraction(r_skin, cv::Rect(right.location, templ.size())) <
          settings.min_skin_fraction)
        continue;
      const Eigen::Vector2d half(templ.cols / 2.0, templ.rows / 2.0);
      best = HandMatch{Eigen::Vector2d(left.location.x, left.location.y) + half,
                       Eigen::Vector2d(right.location.x, right.location.y) + half, score};
    }
  return best;
}

}  // namespace

std::optional<Eigen::Vector3d> HandFinder::locate(const cubsim::Image& left,
                                                  const cubsim::Image& right) {
  const cv::Mat l = grey_of(left), r = grey_of(right);
  const cv::Mat l_skin = skin_mask(left, settings_), r_skin = skin_mask(right, settings_);
  int largest = 0;
  for (const auto& scaled : templates_->scaled)
    for (const cv::Mat& t : scaled) largest = std::max({largest, t.cols, t.rows});
  const std::optional<cv::Rect> area = skin_area(l_skin, largest);
  std::optional<HandMatch> match;
  if (area) match = best_pair(l, r, l_skin, r_skin, templates_->scaled, settings_, *area);
  last_ = match;
  if (!match) return std::nullopt;
  return triangulate(left, match->left_px, right, match->right_px);
}

std::optional<Eigen::Vector3d> triangulate(const cubsim::Image& left,
                                           const Eigen::Vector2d& left_px,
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

bool save_template(const cubsim::Image& image, const Eigen::Vector2d& centre_px, int size,
                   const std::string& path) {
  const cv::Rect square(static_cast<int>(std::lround(centre_px.x() - size / 2.0)),
                        static_cast<int>(std::lround(centre_px.y() - size / 2.0)), size, size);
  if (square.x < 0 || square.y < 0 || square.x + size > static_cast<int>(image.width) ||
      square.y + size > static_cast<int>(image.height))
    return false;
  cv::Mat rgb(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC3,
              const_cast<uint8_t*>(image.pixels.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb(square), bgr, cv::COLOR_RGB2BGR);
  if (!cv::imwrite(path, bgr)) throw std::runtime_error(path + ": cannot write the hand template");
  return true;
}

}  // namespace reaching
