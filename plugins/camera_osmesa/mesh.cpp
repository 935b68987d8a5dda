#include "mesh.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace camera_osmesa {
namespace {

using Vec3 = std::array<double, 3>;

void add_vertex(Mesh& mesh, const Vec3& p, const Vec3& n) {
  for (int i = 0; i < 3; ++i) {
    mesh.positions.push_back(static_cast<float>(p[i]));
    mesh.normals.push_back(static_cast<float>(n[i]));
  }
}

// A flat triangle, counter-clockwise seen from the side its normal points to.
void add_flat_triangle(Mesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n) {
  add_vertex(mesh, a, n);
  add_vertex(mesh, b, n);
  add_vertex(mesh, c, n);
}

void add_flat_quad(Mesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                   const Vec3& n) {
  add_flat_triangle(mesh, a, b, c, n);
  add_flat_triangle(mesh, a, c, d, n);
}

Vec3 unit_sphere_point(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

Vec3 scaled(const Vec3& v, double s) {
  return {v[0] * s, v[1] * s, v[2] * s};
}

}  // namespace

Mesh box_mesh(double x, double y, double z) {
  const double hx = x / 2, hy = y / 2, hz = z / 2;
  Mesh mesh;
  add_flat_quad(mesh, {hx, -hy, -hz}, {hx, hy, -hz}, {hx, hy, hz}, {hx, -hy, hz}, {1, 0, 0});
  add_flat_quad(mesh, {-hx, hy, -hz}, {-hx, -hy, -hz}, {-hx, -hy, hz}, {-hx, hy, hz}, {-1, 0, 0});
  add_flat_quad(mesh, {hx, hy, -hz}, {-hx, hy, -hz}, {-hx, hy, hz}, {hx, hy, hz}, {0, 1, 0});
  add_flat_quad(mesh, {-hx, -hy, -hz}, {hx, -hy, -hz}, {hx, -hy, hz}, {-hx, -hy, hz}, {0, -1, 0});
  add_flat_quad(mesh, {-hx, -hy, hz}, {hx, -hy, hz}, {hx, hy, hz}, {-hx, hy, hz}, {0, 0, 1});
  add_flat_quad(mesh, {-hx, hy, -hz}, {hx, hy, -hz}, {hx, -hy, -hz}, {-hx, -hy, -hz}, {0, 0, -1});
  return mesh;
}

Mesh sphere_mesh(double radius, const Tessellation& detail) {
  Mesh mesh;
  const double dtheta = std::numbers::pi / detail.stacks;
  const double dphi = 2 * std::numbers::pi / detail.slices;
  for (int i = 0; i < detail.stacks; ++i) {
    for (int j = 0; j < detail.slices; ++j) {
      const Vec3 n00 = unit_sphere_point(i * dtheta, j * dphi);
      const Vec3 n01 = unit_sphere_point(i * dtheta, (j + 1) * dphi);
      const Vec3 n10 = unit_sphere_point((i + 1) * dtheta, j * dphi);
      const Vec3 n11 = unit_sphere_point((i + 1) * dtheta, (j + 1) * dphi);
      // The pole rows would give degenerate triangles: one triangle per cell there.
      if (i != 0) {
        add_vertex(mesh, scaled(n00, radius), n00);
        add_vertex(mesh, scaled(n10, radius), n10);
        add_vertex(mesh, scaled(n01, radius), n01);
      }
      if (i != detail.stacks - 1) {
        add_vertex(mesh, scaled(n01, radius), n01);
        add_vertex(mesh, scaled(n10, radius), n10);
        add_vertex(mesh, scaled(n11, radius), n11);
      }
    }
  }
  return mesh;
}

Mesh cylinder_mesh(double radius, double length, const Tessellation& detail) {
  Mesh mesh;
  const double h = length / 2;
  const double dphi = 2 * std::numbers::pi / detail.slices;
  for (int j = 0; j < detail.slices; ++j) {
    const double a = j * dphi, b = (j + 1) * dphi;
    const Vec3 na{std::cos(a), std::sin(a), 0}, nb{std::cos(b), std::sin(b), 0};
    const Vec3 bottom_a = {radius * na[0], radius * na[1], -h};
    const Vec3 bottom_b = {radius * nb[0], radius * nb[1], -h};
    const Vec3 top_a = {radius * na[0], radius * na[1], h};
    const Vec3 top_b = {radius * nb[0], radius * nb[1], h};
    add_vertex(mesh, bottom_a, na);
    add_vertex(mesh, bottom_b, nb);
    add_vertex(mesh, top_b, nb);
    add_vertex(mesh, bottom_a, na);
    add_vertex(mesh, top_b, nb);
    add_vertex(mesh, top_a, na);
    add_flat_triangle(mesh, {0, 0, h}, top_a, top_b, {0, 0, 1});
    add_flat_triangle(mesh, {0, 0, -h}, bottom_b, bottom_a, {0, 0, -1});
  }
  return mesh;
}

}  // namespace camera_osmesa
