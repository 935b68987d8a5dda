// Finding the hand point in the two eye images: normalised cross-correlation (TM_CCOEFF_NORMED)
// of hand templates at a few scales in the left image, searched only around the skin-coloured
// pixels (the hand's colour; the textured floor otherwise gives strong false matches), each
// template's best left match looked up again in the right image along the same rows (±
// max_row_offset) at a plausible disparity, the pair with the best worse-of-two score kept, and the
// two viewing rays through the matches' centres intersected (midpoint of their closest approach).
// The templates are cut centred on the hand point's projection (reaching_templates), so the match
// centres are the hand point's projections and the triangulated point is the hand point itself.
#ifndef REACHING_HAND_FINDER_HPP
#define REACHING_HAND_FINDER_HPP

#include <Eigen/Dense>
#include <cubsim/messages.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace reaching {

struct HandFinderSettings {
  std::vector<std::string> template_files;
  std::vector<double> scales{0.8, 1.0, 1.25};
  double min_score = 0.6;
  double max_row_offset = 12;  // pixels: the eyes' rows differ little at vergences reached
  double min_disparity = 5, max_disparity = 140;  // pixels: the hand is 0.15 to 3.5 m away
  // The hand's skin colour (the iCub's hands are skin-coloured, the rest of the arm is not):
  // only places where it covers at least min_skin_fraction of the matched window count.
  double skin_hue_low = 5, skin_hue_high = 45;  // degrees
  double skin_sat_low = 0.12, skin_sat_high = 0.5, skin_val_low = 0.25;
  double min_skin_fraction = 0.2;
};

struct HandMatch {
  Eigen::Vector2d left_px, right_px;
  double score = 0;
};

class HandFinder {
 public:
  // Throws std::runtime_error naming a template file that cannot be read.
  explicit HandFinder(HandFinderSettings settings);
  ~HandFinder();
  HandFinder(const HandFinder&) = delete;
  HandFinder& operator=(const HandFinder&) = delete;

  // The hand point in world coordinates, or nothing when either eye does not see it well.
  std::optional<Eigen::Vector3d> locate(const cubsim::Image& left, const cubsim::Image& right);
  const std::optional<HandMatch>& last_match() const { return last_; }

 private:
  struct Templates;
  HandFinderSettings settings_;
  std::unique_ptr<Templates> templates_;
  std::optional<HandMatch> last_;
};

// The world point nearest to the rays through pixel `left_px` of `left` and `right_px` of
// `right` (pinhole intrinsics and optical-frame poses of the images); nothing when the rays
// are nearly parallel or the point lies behind the eyes.
std::optional<Eigen::Vector3d> triangulate(const cubsim::Image& left,
                                           const Eigen::Vector2d& left_px,
                                           const cubsim::Image& right,
                                           const Eigen::Vector2d& right_px);

// The pixel where a world point appears in an image; nothing when behind the camera.
std::optional<Eigen::Vector2d> project(const cubsim::Image& image, const Eigen::Vector3d& world);

// Cuts a size x size square of `image` centred on `centre_px` and writes it to `path` (PNG);
// false when the square does not lie wholly inside the image.
bool save_template(const cubsim::Image& image, const Eigen::Vector2d& centre_px, int size,
                   const std::string& path);

}  // namespace reaching

#endif  // REACHING_HAND_FINDER_HPP
