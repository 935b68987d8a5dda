#include "scene_layout.hpp"

#include <cmath>
#include <numbers>
#include <numeric>

namespace vision {

ImageDisc project_disc(const EyeView& eye, const cv::Vec3d& world, double radius) {
  const cv::Vec3d c = eye.camera_to_world.inverse().apply(world);
  ImageDisc disc;
  if (c[2] <= radius) return disc;
  disc.in_front = true;
  disc.centre = {eye.fx * c[0] / c[2] + eye.cx, eye.fy * c[1] / c[2] + eye.cy};
  // The bounding sphere's silhouette, a little wider than f r / z off the axis.
  const double distance = cv::norm(c);
  disc.radius = eye.fx * radius / std::sqrt(std::max(distance * distance - radius * radius, 1e-9));
  disc.radius *= distance / c[2];
  return disc;
}

namespace {

bool fits_in(const EyeView& eye, const ImageDisc& d, double margin) {
  return d.in_front && d.centre.x - d.radius >= margin && d.centre.y - d.radius >= margin &&
         d.centre.x + d.radius < eye.width - margin && d.centre.y + d.radius < eye.height - margin;
}

struct Placed {
  cv::Vec3d centre;
  double footprint = 0;
  std::vector<ImageDisc> discs;  // one per eye
};

std::optional<Placed> try_place(const PoolObject& object, const LayoutArea& area,
                                const std::vector<EyeView>& eyes, const std::vector<Placed>& placed,
                                const std::function<double()>& uniform) {
  // A random pixel of the first eye, its ray down to the height of the object's centre: the
  // positions in view, drawn evenly over the image rather than over the whole table.
  const EyeView& eye = eyes.front();
  const cv::Vec3d in_camera((uniform() * eye.width - eye.cx) / eye.fx,
                            (uniform() * eye.height - eye.cy) / eye.fy, 1.0);
  const cv::Vec3d ray = eye.camera_to_world.rotation * in_camera;
  const cv::Vec3d origin = eye.camera_to_world.translation;
  const double height = area.table_top + object.half_height;
  if (ray[2] >= -1e-6) return std::nullopt;  // above the horizon
  Placed p;
  p.centre = origin + ray * ((height - origin[2]) / ray[2]);
  if (p.centre[0] < area.x_low || p.centre[0] > area.x_high || p.centre[1] < area.y_low ||
      p.centre[1] > area.y_high)
    return std::nullopt;
  p.footprint = object.footprint_radius;
  for (const Placed& other : placed) {
    const double dx = p.centre[0] - other.centre[0], dy = p.centre[1] - other.centre[1];
    if (std::hypot(dx, dy) < p.footprint + other.footprint + area.gap_m) return std::nullopt;
  }
  for (size_t e = 0; e < eyes.size(); ++e) {
    const ImageDisc d = project_disc(eyes[e], p.centre, object.bounding_radius);
    if (!fits_in(eyes[e], d, area.margin_px)) return std::nullopt;
    for (const Placed& other : placed) {
      const ImageDisc& o = other.discs[e];
      if (cv::norm(d.centre - o.centre) < d.radius + o.radius + area.gap_px) return std::nullopt;
    }
    p.discs.push_back(d);
  }
  return p;
}

}  // namespace

std::vector<Placement> random_layout(const std::vector<PoolObject>& pool, size_t count,
                                     const LayoutArea& area, const std::vector<EyeView>& eyes,
                                     const std::function<double()>& uniform) {
  std::vector<size_t> order(pool.size());
  std::iota(order.begin(), order.end(), size_t{0});
  for (size_t i = order.size(); i > 1; --i)  // Fisher-Yates with the host's numbers
    std::swap(order[i - 1], order[static_cast<size_t>(uniform() * static_cast<double>(i))]);
  std::vector<Placed> placed;
  std::vector<Placement> out;
  for (size_t k = 0; k < order.size() && out.size() < count; ++k) {
    const PoolObject& object = pool[order[k]];
    for (int t = 0; t < area.tries; ++t) {
      const auto p = try_place(object, area, eyes, placed, uniform);
      if (!p) continue;
      placed.push_back(*p);
      // Boxes turn about the vertical at random; balls and upright cans look the same anyway.
      const double yaw = (object.shape == 1) ? uniform() * std::numbers::pi / 2 : 0.0;
      out.push_back(
          {order[k],
           {p->centre[0], p->centre[1], p->centre[2], std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)}});
      break;
    }
  }
  return out;
}

}  // namespace vision
