#include "edge_segmentation.hpp"

#include <algorithm>
#include <cstdlib>
#include <opencv2/imgproc.hpp>

namespace vision {

cv::Mat1b edge_map(const cv::Mat1b& grey, const cv::Mat1b& discontinuities,
                   const EdgeSettings& settings) {
  cv::Mat1b edges;
  cv::Canny(grey, edges, settings.canny_low, settings.canny_high);
  if (!discontinuities.empty()) cv::bitwise_or(edges, discontinuities, edges);
  return edges;
}

namespace {
bool near_edge(const cv::Mat1b& edges, const cv::Point& p) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = p.x + dx, y = p.y + dy;
      if (x >= 0 && y >= 0 && x < edges.cols && y < edges.rows && edges(y, x)) return true;
    }
  return false;
}
}  // namespace

ClosureCheck check_closed(const std::vector<cv::Point>& outline, const cv::Mat1b& edges,
                          const EdgeSettings& settings) {
  ClosureCheck check;
  const size_t n = outline.size();
  if (n < 3) return check;
  std::vector<bool> supported(n);
  size_t count = 0;
  for (size_t i = 0; i < n; ++i) count += (supported[i] = near_edge(edges, outline[i]));
  check.edge_support = static_cast<double>(count) / static_cast<double>(n);
  if (count == 0) {
    check.widest_break = std::max(edges.cols, edges.rows);
    return check;
  }
  // Walk once around from a supported point; each run of unsupported points is a break whose
  // ends are the supported points on either side.
  size_t start = 0;
  while (!supported[start]) ++start;
  size_t last_supported = start;
  for (size_t k = 1; k <= n; ++k) {
    const size_t i = (start + k) % n;
    if (!supported[i]) continue;
    const cv::Point a = outline[last_supported], b = outline[i];
    const int gap = std::max(std::abs(a.x - b.x), std::abs(a.y - b.y));
    check.widest_break = std::max(check.widest_break, gap);
    last_supported = i;
  }
  check.closed = check.widest_break < settings.closing_window;
  return check;
}

}  // namespace vision
