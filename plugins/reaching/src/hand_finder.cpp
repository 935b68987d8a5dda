#include "reaching/hand_finder.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "reaching/frames.hpp"

namespace reaching {

struct HandFinder::TemplateSet {
  std::vector<std::vector<cv::Mat>> scaled;  // [template][scale], grey
  std::vector<std::vector<cv::Mat>> coarse;  // the same at half size, for the first search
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
  Eigen::Vector2d subpixel{0, 0};  // the top-left corner refined to a fraction of a pixel
};

// The peak's offset from the integer maximum along one axis: the vertex of the parabola through
// the maximum and its two neighbours.
double parabola_vertex(double before, double at, double after) {
  const double curvature = before - 2 * at + after;
  if (curvature >= 0) return 0;
  return std::clamp(0.5 * (before - after) / curvature, -0.5, 0.5);
}

Eigen::Vector2d subpixel_peak(const cv::Mat& scores, cv::Point at) {
  Eigen::Vector2d peak(at.x, at.y);
  const auto s = [&](int x, int y) { return static_cast<double>(scores.at<float>(y, x)); };
  if (at.x > 0 && at.x + 1 < scores.cols)
    peak.x() += parabola_vertex(s(at.x - 1, at.y), s(at.x, at.y), s(at.x + 1, at.y));
  if (at.y > 0 && at.y + 1 < scores.rows)
    peak.y() += parabola_vertex(s(at.x, at.y - 1), s(at.x, at.y), s(at.x, at.y + 1));
  return peak;
}

void match_into(const cv::Mat& image, const cv::Mat& templ, cv::Rect area, Best& best, int which,
                int scale) {
  area &= cv::Rect(0, 0, image.cols, image.rows);
  if (area.width < templ.cols || area.height < templ.rows) return;
  cv::Mat scores;
  cv::matchTemplate(image(area), templ, scores, cv::TM_CCOEFF_NORMED);
  double max_score = 0;
  cv::Point at;
  cv::minMaxLoc(scores, nullptr, &max_score, nullptr, &at);
  if (max_score > best.score)
    best = {max_score, at + area.tl(), which, scale,
            subpixel_peak(scores, at) + Eigen::Vector2d(area.x, area.y)};
}

Eigen::Vector3d ray_in_world(const cubsim::Image& image, const Eigen::Vector2d& px) {
  const Eigen::Vector3d in_camera((px.x() - image.cx) / image.fx, (px.y() - image.cy) / image.fy,
                                  1.0);
  return (to_isometry(image.pose).linear() * in_camera).normalized();
}

// The depth offsets that mode templates wrote beside the templates (depth_offsets.csv: a header,
// then `file,offset_m` per template); their median, or nothing without such a file.
std::optional<double> median_depth_offset(const std::vector<std::string>& entries) {
  std::vector<double> offsets;
  for (const std::string& entry : entries) {
    const std::filesystem::path csv = std::filesystem::path(entry) / "depth_offsets.csv";
    if (!std::filesystem::is_directory(entry) || !std::filesystem::exists(csv)) continue;
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    for (int number = 2; std::getline(in, line); ++number) {
      const size_t comma = line.rfind(',');
      size_t used = 0;
      double v = 0;
      try {
        v = std::stod(line.substr(comma == std::string::npos ? 0 : comma + 1), &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (comma == std::string::npos || used == 0 || !std::isfinite(v) || std::abs(v) > 0.5)
        throw std::runtime_error(csv.string() + ":" + std::to_string(number) +
                                 ": expected 'file,offset_m' with an offset under 0.5 m; cut the "
                                 "templates again with mode templates");
      offsets.push_back(v);
    }
  }
  if (offsets.empty()) return std::nullopt;
  std::sort(offsets.begin(), offsets.end());
  return offsets[offsets.size() / 2];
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
    : settings_(std::move(settings)), templates_(std::make_unique<TemplateSet>()) {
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
    std::vector<cv::Mat> coarse;
    for (const cv::Mat& full : scaled) {
      cv::Mat half;
      cv::resize(full, half, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
      coarse.push_back(half);
    }
    templates_->scaled.push_back(scaled);
    templates_->coarse.push_back(coarse);
  }
  if (std::isnan(settings_.depth_offset))
    settings_.depth_offset = median_depth_offset(settings_.template_files).value_or(0.0);
}

HandFinder::~HandFinder() = default;

StereoMethod stereo_method_named(const std::string& name) {
  if (name == "patch_stereo") return StereoMethod::patch_stereo;
  if (name == "template_pairs") return StereoMethod::template_pairs;
  throw std::invalid_argument("stereo method '" + name + "': use patch_stereo or template_pairs");
}

namespace {

struct Frames {
  cv::Mat left, right, left_skin, right_skin, left_half;
  cv::Rect skin_area;  // where the left image is searched at most
  int largest = 0;     // the largest template side, pixels
};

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

// The grey image where it is skin-coloured, black elsewhere: stereo matches the hand alone, not
// the floor behind it, which lies at another disparity.
cv::Mat hand_only(const cv::Mat& grey, const cv::Mat& skin) {
  cv::Mat masked = cv::Mat::zeros(grey.size(), grey.type());
  grey.copyTo(masked, skin);
  return masked;
}

// The right image's stretch where a left window at `left_x` may appear: the same rows (± band)
// at a disparity within the settings' range.
cv::Rect right_search_area(const cv::Rect& left_window, const HandFinderSettings& settings) {
  const int band = static_cast<int>(settings.max_row_offset);
  const int x0 = left_window.x - static_cast<int>(settings.max_disparity);
  const int x1 = left_window.x - static_cast<int>(settings.min_disparity) + left_window.width;
  return {x0, left_window.y - band, x1 - x0, left_window.height + 2 * band};
}

// The earlier method: the best pair of matches of any template and scale, searching the left
// image within `area` and each template's best left match again in the right image.
std::optional<HandMatch> best_pair(const Frames& f,
                                   const std::vector<std::vector<cv::Mat>>& templates,
                                   const HandFinderSettings& settings, const cv::Rect& area) {
  std::optional<HandMatch> best;
  for (size_t t = 0; t < templates.size(); ++t)
    for (size_t s = 0; s < templates[t].size(); ++s) {
      const cv::Mat& templ = templates[t][s];
      Best left;
      match_into(f.left, templ, area, left, 0, 0);
      if (left.score < settings.min_score || (best && left.score <= best->score)) continue;
      if (skin_fraction(f.left_skin, cv::Rect(left.location, templ.size())) <
          settings.min_skin_fraction)
        continue;
      Best right;
      match_into(f.right, templ, right_search_area(cv::Rect(left.location, templ.size()), settings),
                 right, 0, 0);
      const double score = std::min(left.score, right.score);
      if (right.score < settings.min_score || (best && score <= best->score)) continue;
      if (skin_fraction(f.right_skin, cv::Rect(right.location, templ.size())) <
          settings.min_skin_fraction)
        continue;
      const Eigen::Vector2d half(templ.cols / 2.0, templ.rows / 2.0);
      best = HandMatch{Eigen::Vector2d(left.location.x, left.location.y) + half,
                       Eigen::Vector2d(right.location.x, right.location.y) + half, score};
    }
  return best;
}

// Coarse to fine: every template and scale is matched at half size within `area`; the few best
// are matched again at full size close to where they peaked, and the best of those with enough
// skin under it wins. A sixteenth of the work of matching everything at full size.
std::optional<Best> best_left_match(const Frames& f, const HandFinder::TemplateSet& templates,
                                    const HandFinderSettings& settings, const cv::Rect& area) {
  constexpr size_t kCandidates = 4;
  constexpr int kRefine = 3;  // full-size pixels around the coarse peak
  std::vector<Best> coarse;
  const cv::Rect half_area(area.x / 2, area.y / 2, area.width / 2, area.height / 2);
  for (size_t t = 0; t < templates.coarse.size(); ++t)
    for (size_t s = 0; s < templates.coarse[t].size(); ++s) {
      Best c;
      match_into(f.left_half, templates.coarse[t][s], half_area, c, static_cast<int>(t),
                 static_cast<int>(s));
      if (c.which >= 0) coarse.push_back(c);
    }
  const size_t keep = std::min(kCandidates, coarse.size());
  std::partial_sort(coarse.begin(), coarse.begin() + static_cast<long>(keep), coarse.end(),
                    [](const Best& a, const Best& b) { return a.score > b.score; });
  std::optional<Best> best;
  for (size_t c = 0; c < keep; ++c) {
    const cv::Mat& templ =
        templates
            .scaled[static_cast<size_t>(coarse[c].which)][static_cast<size_t>(coarse[c].scale)];
    const cv::Rect near(2 * coarse[c].location.x - kRefine, 2 * coarse[c].location.y - kRefine,
                        templ.cols + 2 * kRefine, templ.rows + 2 * kRefine);
    Best left;
    match_into(f.left, templ, near, left, coarse[c].which, coarse[c].scale);
    if (left.score < settings.min_score || (best && left.score <= best->score)) continue;
    if (skin_fraction(f.left_skin, cv::Rect(left.location, templ.size())) <
        settings.min_skin_fraction)
      continue;
    best = left;
  }
  return best;
}

// The left image's window found in the right image (sub-pixel), kept only when matching the
// right window back into the left lands where it started: the right pixel of the window's
// origin, or nothing.
std::optional<Eigen::Vector2d> right_of(const cv::Mat& left, const cv::Mat& right,
                                        const cv::Rect& window,
                                        const HandFinderSettings& settings) {
  const cv::Rect image(0, 0, left.cols, left.rows);
  if ((window & image) != window) return std::nullopt;
  Best there;
  match_into(right, left(window), right_search_area(window, settings), there, 0, 0);
  // A peak on the edge of a search area that the image cut short may be the edge's best, not
  // the hand's.
  if (there.score < settings.min_stereo_score || there.location.x <= 0) return std::nullopt;
  const cv::Rect back_window(there.location, window.size());
  if ((back_window & image) != back_window) return std::nullopt;
  const int band = static_cast<int>(settings.max_row_offset);
  const int slack = static_cast<int>(std::ceil(settings.max_left_right_error)) + 1;
  const cv::Rect back_area(window.x - slack, window.y - band, window.width + 2 * slack,
                           window.height + 2 * band);
  Best back;
  match_into(left, right(back_window), back_area, back, 0, 0);
  const Eigen::Vector2d expected(window.x, window.y);
  if (back.score < settings.min_stereo_score ||
      (back.subpixel - expected).norm() > settings.max_left_right_error)
    return std::nullopt;
  return there.subpixel;
}

Eigen::Vector3d eye_origin(const cubsim::Image& image) {
  return {image.pose[0], image.pose[1], image.pose[2]};
}

// The stereo range along the left ray through `left_px` of the left window centred there.
std::optional<double> stereo_range(const cubsim::Image& left_image,
                                   const cubsim::Image& right_image, const cv::Mat& left,
                                   const cv::Mat& right, const Eigen::Vector2d& left_px,
                                   const cv::Size& size, const HandFinderSettings& settings) {
  const cv::Rect window(static_cast<int>(std::lround(left_px.x() - size.width / 2.0)),
                        static_cast<int>(std::lround(left_px.y() - size.height / 2.0)), size.width,
                        size.height);
  const auto right_corner = right_of(left, right, window, settings);
  if (!right_corner) return std::nullopt;
  const Eigen::Vector2d right_px = left_px + (*right_corner - Eigen::Vector2d(window.x, window.y));
  const auto point = triangulate(left_image, left_px, right_image, right_px);
  if (!point) return std::nullopt;
  return (*point - eye_origin(left_image)).dot(ray_in_world(left_image, left_px));
}

}  // namespace

std::optional<Eigen::Vector3d> HandFinder::locate(const cubsim::Image& left,
                                                  const cubsim::Image& right) {
  Frames f{grey_of(left),
           grey_of(right),
           skin_mask(left, settings_),
           skin_mask(right, settings_),
           {},
           {},
           0};
  cv::resize(f.left, f.left_half, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
  for (const auto& scaled : templates_->scaled)
    for (const cv::Mat& t : scaled) f.largest = std::max({f.largest, t.cols, t.rows});
  const std::optional<cv::Rect> area = skin_area(f.left_skin, f.largest);
  const std::optional<HandMatch> previous = last_;
  last_.reset();
  if (!area) return std::nullopt;
  f.skin_area = *area;
  if (settings_.method == StereoMethod::template_pairs) {
    last_ = best_pair(f, templates_->scaled, settings_, f.skin_area);
    if (!last_) return std::nullopt;
    return triangulate(left, last_->left_px, right, last_->right_px);
  }
  std::optional<Best> match;
  if (previous && settings_.search_radius > 0) {
    const int reach = static_cast<int>(settings_.search_radius) + f.largest / 2 + 1;
    const cv::Rect near(static_cast<int>(previous->left_px.x()) - reach,
                        static_cast<int>(previous->left_px.y()) - reach, 2 * reach, 2 * reach);
    match = best_left_match(f, *templates_, settings_, near & f.skin_area);
  }
  if (!match) match = best_left_match(f, *templates_, settings_, f.skin_area);
  if (!match) return std::nullopt;
  const cv::Mat& templ =
      templates_->scaled[static_cast<size_t>(match->which)][static_cast<size_t>(match->scale)];
  const Eigen::Vector2d left_px = match->subpixel + Eigen::Vector2d(templ.cols, templ.rows) / 2.0;
  const auto range =
      stereo_range(left, right, hand_only(f.left, f.left_skin), hand_only(f.right, f.right_skin),
                   left_px, templ.size(), settings_);
  if (!range) return std::nullopt;
  last_ = HandMatch{left_px, left_px, match->score};
  return eye_origin(left) + (*range + settings_.depth_offset) * ray_in_world(left, left_px);
}

std::optional<double> measure_depth_offset(const cubsim::Image& left, const cubsim::Image& right,
                                           const Eigen::Vector2d& left_px, int size,
                                           const Eigen::Vector3d& hand_point_world) {
  const HandFinderSettings settings;
  const auto range = stereo_range(left, right, hand_only(grey_of(left), skin_mask(left, settings)),
                                  hand_only(grey_of(right), skin_mask(right, settings)), left_px,
                                  cv::Size(size, size), settings);
  if (!range) return std::nullopt;
  return (hand_point_world - eye_origin(left)).dot(ray_in_world(left, left_px)) - *range;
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
