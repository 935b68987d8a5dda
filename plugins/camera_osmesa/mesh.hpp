// Triangle meshes of the primitive shapes, tessellated modestly: llvmpipe slows steeply beyond
// about 20k triangles per eye, and an iCub with a table scene must stay well below that.
#pragma once

#include <cstddef>
#include <vector>

namespace camera_osmesa {

struct Mesh {
  std::vector<float> positions;  // x y z per vertex, three vertices per triangle
  std::vector<float> normals;    // one unit normal per vertex
  size_t triangle_count() const { return positions.size() / 9; }
};

struct Tessellation {
  int slices = 16;  // around the axis of spheres and cylinders
  int stacks = 10;  // from pole to pole of spheres
};

Mesh box_mesh(double x, double y, double z);
Mesh sphere_mesh(double radius, const Tessellation& detail);
// Axis along local z, centred at the origin.
Mesh cylinder_mesh(double radius, double length, const Tessellation& detail);

}  // namespace camera_osmesa
