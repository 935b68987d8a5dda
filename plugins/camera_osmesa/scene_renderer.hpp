// Draws the scene (every visible geom at its body's current pose, a floor, a
// sky, the lights and an optional screen) into the current OSMesa buffer, from
// one pinhole camera.
#pragma once

#include <GL/gl.h>
#include <cubsim/cubsim.h>

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "mesh.hpp"
#include "pinhole_camera.hpp"
#include "screen.hpp"

namespace camera_osmesa {

struct Look {
  std::array<float, 3> sky{0.70f, 0.80f, 0.92f};
  std::array<float, 3> floor_light{0.58f, 0.58f, 0.56f};
  std::array<float, 3> floor_dark{0.46f, 0.46f, 0.44f};
  double floor_tile = 1.0;      // m
  double floor_half_size = 10;  // m
  float ambient = 0.4f;         // keeps faces turned away from the light in their colour class
};

// How finely spheres and cylinders are tessellated: the robot's own links may be coarser than the
// objects, whose outlines vision measures.
struct SceneDetail {
  Tessellation objects;
  Tessellation robot;
  std::string robot_name;  // the bodies of this model get `robot`
};

class SceneRenderer {
 public:
  // Needs a current OpenGL context; tessellates every visible geom once.
  SceneRenderer(const cubsim_scene& scene, const SceneDetail& detail, const Look& look,
                std::vector<std::string>& warnings);
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Places every geom in the world, once per frame for all cameras. body_poses: the world pose
  // of every scene body, in scene order.
  void pose_bodies(const std::vector<Eigen::Isometry3d>& body_poses);
  // Draws the scene as last posed. screen may be null. cull: geoms wholly outside the view are
  // not handed to OpenGL (they would draw no pixel; the others are drawn in the same order).
  void render(const Intrinsics& k, const Eigen::Isometry3d& camera, Screen* screen,
              bool cull = true);
  // Waits for the rasteriser: the image is in the colour buffer after it.
  void finish() const;
  size_t triangle_count() const { return triangles_; }
  // Triangles of geoms handed to OpenGL, over all render calls.
  size_t drawn_triangles() const { return drawn_vertices_ / 3; }

 private:
  struct DrawnGeom {
    size_t first_vertex = 0;  // in the vertex arrays
    size_t vertex_count = 0;
    size_t first_index = 0;  // in indices_: its triangles
    size_t index_count = 0;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // relative to the body
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();        // of its bounding sphere, geom frame
    double radius = 0;
    Eigen::Vector3d world_centre = Eigen::Vector3d::Zero();  // as last posed
  };

  void compile_body(const cubsim_body& body, const Tessellation& detail,
                    std::vector<std::string>& warnings);
  void add_shared_vertices(const Mesh& mesh, const float* rgba);
  void compile_floor();
  void draw_floor(const Intrinsics& k, const Eigen::Isometry3d& camera, bool cull);
  void setup_lights() const;
  void draw_geoms(const Intrinsics& k, const Eigen::Isometry3d& camera, bool cull);

  const cubsim_scene& scene_;
  Look look_;
  std::vector<std::vector<DrawnGeom>> bodies_;  // per scene body
  // Every geom's triangles in its own frame, and as placed in the world by pose_bodies: each
  // camera then draws them all with one call instead of a matrix change and a call per geom.
  std::vector<float> local_positions_, local_normals_;
  std::vector<float> positions_, normals_, colours_;
  std::vector<GLuint> indices_;  // three per triangle, into the vertex arrays
  // The floor's tiles: four corners each (quads), their colours and centres.
  std::vector<float> floor_positions_, floor_colours_;
  std::vector<Eigen::Vector3d> floor_tile_centres_;
  size_t triangles_ = 0;
  size_t drawn_vertices_ = 0;
};

}  // namespace camera_osmesa
