// Finding the hand point in the two eye images. The left image is searched with normalised
// cross-correlation (TM_CCOEFF_NORMED) of hand templates at a few scales, only around the
// skin-coloured pixels (the hand's colour; the textured floor otherwise gives strong false
// matches) and, when the hand was seen in the previous call, first only within search_radius of
// where it was (babbling moves are short). The templates are cut centred on the hand point's
// projection (mode templates), so the best match's centre is the hand point's projection in the
// left eye. Its depth comes from stereo, in one of two ways (`method`):
// - patch_stereo: the left image's own patch under the match is found in the right image along
//   the same rows (sub-pixel peak), checked by matching back (left-right consistency), and the
//   rays intersected; the hand point lies behind the hand's visible surface, so the range along
//   the left ray is lengthened by the templates' depth offset (measured when they were cut).
// - template_pairs (the earlier method, kept to compare): every template's best left match is
//   looked up with the same template in the right image, the pair with the best worse-of-two
//   score wins, and the rays through the two match centres are intersected.
#ifndef REACHING_HAND_FINDER_HPP
#define REACHING_HAND_FINDER_HPP

#include <Eigen/Dense>
#include <cubsim/messages.hpp>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace reaching {

enum class StereoMethod { patch_stereo, template_pairs };

// "patch_stereo" or "template_pairs"; throws std::invalid_argument naming the value otherwise.
StereoMethod stereo_method_named(const std::string& name);

struct HandFinderSettings {
  std::vector<std::string> template_files;
  StereoMethod method = StereoMethod::patch_stereo;
  // patch_stereo: m added to the range along the left ray (the hand point behind the surface the
  // eyes see); NaN = the median of the templates' folder's depth_offsets.csv, 0 without one.
  double depth_offset = std::numeric_limits<double>::quiet_NaN();
  double search_radius = 40;        // pixels around the last left match; 0: the whole skin area
  double min_stereo_score = 0.8;    // patch_stereo: the left patch's score in the right image
  double max_left_right_error = 2;  // pixels: matching the right patch back into the left
  std::vector<double> scales{0.8, 1.0, 1.25};
  double min_score = 0.6;
  double max_row_offset = 12;  // pixels: the eyes' rows differ little at vergences reached
  double min_disparity = -30, max_disparity = 140;  // pixels: the eyes may converge
  // The hand's skin colour (the iCub's hands are skin-coloured, the rest of the arm is not):
  // only places where it covers at least min_skin_fraction of the matched window count.
  double skin_hue_low = 5, skin_hue_high = 45;  // degrees
  double skin_sat_low = 0.12, skin_sat_high = 0.5, skin_val_low = 0.25;
  double min_skin_fraction = 0.2;
};

struct HandMatch {
  Eigen::Vector2d left_px, right_px;  // patch_stereo: right_px is left_px (only the left is kept)
  double score = 0;                   // the left template match's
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
  double depth_offset() const { return settings_.depth_offset; }
  struct TemplateSet;

 private:
  HandFinderSettings settings_;
  std::unique_ptr<TemplateSet> templates_;
  std::optional<HandMatch> last_;
};

// The hand point's range along the left viewing ray minus the range stereo gives for the left
// patch of `size` pixels centred on `left_px` (the hand point's projection): what mode templates
// records for each template. Nothing when the patch is not found in the right image.
std::optional<double> measure_depth_offset(const cubsim::Image& left, const cubsim::Image& right,
                                           const Eigen::Vector2d& left_px, int size,
                                           const Eigen::Vector3d& hand_point_world);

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
