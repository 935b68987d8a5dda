#include "scene_renderer.hpp"

#include <cmath>
#include <map>
#include <utility>

#include "pose_math.hpp"

namespace camera_osmesa {
namespace {

bool mesh_of(const cubsim_geom& geom, const Tessellation& detail, Mesh& mesh) {
  switch (geom.shape) {
    case CUBSIM_SHAPE_BOX:
      mesh = box_mesh(geom.dims[0], geom.dims[1], geom.dims[2]);
      return true;
    case CUBSIM_SHAPE_SPHERE:
      mesh = sphere_mesh(geom.dims[0], detail);
      return true;
    case CUBSIM_SHAPE_CYLINDER:
      mesh = cylinder_mesh(geom.dims[0], geom.dims[1], detail);
      return true;
    default:
      return false;
  }
}

// A sphere holding every vertex (centred on their mean).
void bound(const std::vector<float>& positions, Eigen::Vector3d& centre, double& radius) {
  centre.setZero();
  const size_t n = positions.size() / 3;
  for (size_t i = 0; i < n; ++i)
    centre += Eigen::Map<const Eigen::Vector3f>(&positions[3 * i]).cast<double>();
  if (n > 0) centre /= static_cast<double>(n);
  radius = 0;
  for (size_t i = 0; i < n; ++i)
    radius = std::max(
        radius,
        (Eigen::Map<const Eigen::Vector3f>(&positions[3 * i]).cast<double>() - centre).norm());
}

// Whether a sphere (centre in the camera's optical frame: x right, y down, z forward) reaches
// into the view. The margin keeps the test conservative against rounding: a geom is left out
// only when no pixel of it could be drawn.
bool in_view(const Eigen::Vector3d& c, double radius, const Intrinsics& k) {
  constexpr double kMargin = 1e-3;  // m
  const double r = radius + kMargin;
  if (c.z() + r < k.near || c.z() - r > k.far) return false;
  const auto f = frustum(k);  // at z = near: x in [left, right], y up in [bottom, top]
  const auto outside = [&](double slope, double along, double sign) {
    // The plane through the optical centre where along = slope z; inside is sign (along - slope z)
    // >= 0.
    return sign * (along - slope * c.z()) / std::sqrt(1 + slope * slope) < -r;
  };
  return !(outside(f[0] / k.near, c.x(), 1) || outside(f[1] / k.near, c.x(), -1) ||
           outside(f[2] / k.near, -c.y(), 1) || outside(f[3] / k.near, -c.y(), -1));
}

}  // namespace

SceneRenderer::SceneRenderer(const cubsim_scene& scene, const SceneDetail& detail, const Look& look,
                             std::vector<std::string>& warnings)
    : scene_(scene), look_(look) {
  for (uint32_t b = 0; b < scene.body_count; ++b) {
    const cubsim_body& body = scene.bodies[b];
    const bool robot_link = body.model != nullptr && detail.robot_name == body.model;
    compile_body(body, robot_link ? detail.robot : detail.objects, warnings);
  }
  positions_.resize(local_positions_.size());
  normals_.resize(local_normals_.size());
  if (scene.ground_plane) compile_floor();
}

void SceneRenderer::compile_body(const cubsim_body& body, const Tessellation& detail,
                                 std::vector<std::string>& warnings) {
  std::vector<DrawnGeom> drawn;
  for (uint32_t g = 0; g < body.geom_count; ++g) {
    const cubsim_geom& geom = body.geoms[g];
    if (!geom.visible) continue;
    Mesh mesh;
    if (!mesh_of(geom, detail, mesh)) {
      warnings.push_back(std::string("camera_osmesa: body '") + body.name +
                         "' has a mesh geom, which the cameras do not draw");
      continue;
    }
    triangles_ += mesh.triangle_count();
    DrawnGeom d;
    d.first_vertex = local_positions_.size() / 3;
    d.first_index = indices_.size();
    d.pose = to_isometry(geom.pose);
    bound(mesh.positions, d.centre, d.radius);
    add_shared_vertices(mesh, geom.rgba);
    d.vertex_count = local_positions_.size() / 3 - d.first_vertex;
    d.index_count = indices_.size() - d.first_index;
    drawn.push_back(d);
  }
  bodies_.push_back(std::move(drawn));
}

// A vertex repeated in a mesh's triangles (same position and normal, to the bit) is stored once
// and its triangles index it: OpenGL then lights and transforms it once per draw instead of once
// per triangle, and the triangles it hands on are the same.
void SceneRenderer::add_shared_vertices(const Mesh& mesh, const float* rgba) {
  std::map<std::array<float, 6>, GLuint> index_of;
  for (size_t v = 0; v < mesh.positions.size() / 3; ++v) {
    const std::array<float, 6> key{mesh.positions[3 * v],     mesh.positions[3 * v + 1],
                                   mesh.positions[3 * v + 2], mesh.normals[3 * v],
                                   mesh.normals[3 * v + 1],   mesh.normals[3 * v + 2]};
    const auto [it, added] =
        index_of.try_emplace(key, static_cast<GLuint>(local_positions_.size() / 3));
    if (added) {
      local_positions_.insert(local_positions_.end(), key.begin(), key.begin() + 3);
      local_normals_.insert(local_normals_.end(), key.begin() + 3, key.end());
      colours_.insert(colours_.end(), {rgba[0], rgba[1], rgba[2]});
    }
    indices_.push_back(it->second);
  }
}

void SceneRenderer::pose_bodies(const std::vector<Eigen::Isometry3d>& body_poses) {
  for (size_t b = 0; b < bodies_.size(); ++b) {
    for (DrawnGeom& geom : bodies_[b]) {
      const Eigen::Isometry3d world = b < body_poses.size() ? body_poses[b] * geom.pose : geom.pose;
      geom.world_centre = world * geom.centre;
      // In double, as the geometry is placed at load time by a program drawing in world
      // coordinates; rounded to float once.
      for (size_t i = 3 * geom.first_vertex; i < 3 * (geom.first_vertex + geom.vertex_count);
           i += 3) {
        const Eigen::Vector3d p =
            world * Eigen::Map<const Eigen::Vector3f>(&local_positions_[i]).cast<double>();
        const Eigen::Vector3d n =
            world.linear() * Eigen::Map<const Eigen::Vector3f>(&local_normals_[i]).cast<double>();
        Eigen::Map<Eigen::Vector3f> position(&positions_[i]), normal(&normals_[i]);
        position = p.cast<float>();
        normal = n.cast<float>();
      }
    }
  }
}

void SceneRenderer::compile_floor() {
  const int tiles = static_cast<int>(look_.floor_half_size / look_.floor_tile);
  for (int i = -tiles; i < tiles; ++i) {
    for (int j = -tiles; j < tiles; ++j) {
      const auto& c = ((i + j) % 2 == 0) ? look_.floor_light : look_.floor_dark;
      const double x0 = i * look_.floor_tile, y0 = j * look_.floor_tile;
      const double x1 = x0 + look_.floor_tile, y1 = y0 + look_.floor_tile;
      for (const auto& [x, y] : {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}) {
        floor_positions_.insert(floor_positions_.end(),
                                {static_cast<float>(x), static_cast<float>(y), 0.0f});
        floor_colours_.insert(floor_colours_.end(), c.begin(), c.end());
      }
      floor_tile_centres_.emplace_back((x0 + x1) / 2, (y0 + y1) / 2, 0);
      triangles_ += 2;
    }
  }
}

// Runs of consecutive tiles in view, one draw each, in their usual order: a tile wholly outside
// the view would draw no pixel.
void SceneRenderer::draw_floor(const Intrinsics& k, const Eigen::Isometry3d& camera, bool cull) {
  const Eigen::Isometry3d camera_from_world = camera.inverse();
  const double radius = look_.floor_tile * std::sqrt(0.5);  // a tile's half diagonal
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, floor_positions_.data());
  glColorPointer(3, GL_FLOAT, 0, floor_colours_.data());
  size_t run_first = 0, run_count = 0;
  const auto flush = [&] {
    if (run_count == 0) return;
    glDrawArrays(GL_QUADS, static_cast<GLint>(4 * run_first), static_cast<GLsizei>(4 * run_count));
    run_count = 0;
  };
  for (size_t t = 0; t < floor_tile_centres_.size(); ++t) {
    if (cull && !in_view(camera_from_world * floor_tile_centres_[t], radius, k)) {
      flush();
      continue;
    }
    if (run_count == 0) run_first = t;
    ++run_count;
  }
  flush();
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void SceneRenderer::setup_lights() const {
  const GLfloat ambient[4] = {look_.ambient, look_.ambient, look_.ambient, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  const GLfloat no_ambient[4] = {0, 0, 0, 1};
  const uint32_t count = scene_.light_count < 8 ? scene_.light_count : 8;
  const float diffuse_share = 1.0f - look_.ambient;
  for (uint32_t i = 0; i < 8; ++i) glDisable(GL_LIGHT0 + i);
  if (count == 0) {
    // A world without lights still gets shape cues: a sun from above and in
    // front.
    const GLfloat direction[4] = {0.3f, -0.2f, 1.0f, 0.0f};
    const GLfloat diffuse[4] = {diffuse_share, diffuse_share, diffuse_share, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, direction);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_AMBIENT, no_ambient);
    glEnable(GL_LIGHT0);
    return;
  }
  for (uint32_t i = 0; i < count; ++i) {
    const cubsim_light& light = scene_.lights[i];
    const GLfloat position[4] = {
        static_cast<float>(light.position[0]), static_cast<float>(light.position[1]),
        static_cast<float>(light.position[2]), light.directional ? 0.0f : 1.0f};
    const float share = diffuse_share / static_cast<float>(count);
    const GLfloat diffuse[4] = {light.rgb[0] * share, light.rgb[1] * share, light.rgb[2] * share,
                                1};
    glLightfv(GL_LIGHT0 + i, GL_POSITION, position);
    glLightfv(GL_LIGHT0 + i, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0 + i, GL_AMBIENT, no_ambient);
    glEnable(GL_LIGHT0 + i);
  }
}

void SceneRenderer::render(const Intrinsics& k, const Eigen::Isometry3d& camera, Screen* screen,
                           bool cull) {
  glViewport(0, 0, k.width, k.height);
  glClearColor(look_.sky[0], look_.sky[1], look_.sky[2], 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glMatrixMode(GL_PROJECTION);
  const auto f = frustum(k);
  glLoadIdentity();
  glFrustum(f[0], f[1], f[2], f[3], f[4], f[5]);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(gl_matrix(view_from_world(camera)).data());

  glEnable(GL_CULL_FACE);
  glShadeModel(GL_SMOOTH);
  // The floor is a background layer: everything above z = 0 is nearer along any
  // ray from a camera above it, so it needs no depth test, and distant floor
  // cannot z-fight.
  if (!floor_tile_centres_.empty()) {
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    draw_floor(k, camera, cull);
  }
  glEnable(GL_DEPTH_TEST);
  if (screen != nullptr) screen->draw();

  glEnable(GL_LIGHTING);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  setup_lights();
  if (!positions_.empty()) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions_.data());
    glNormalPointer(GL_FLOAT, 0, normals_.data());
    glColorPointer(3, GL_FLOAT, 0, colours_.data());
    draw_geoms(k, camera, cull);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
  }
}

void SceneRenderer::finish() const {
  glFinish();
}

// Runs of consecutive geoms in view, one draw each: the triangles go in their usual order. A run's
// vertices are consecutive too, so OpenGL is told their range and need not scan the indices.
void SceneRenderer::draw_geoms(const Intrinsics& k, const Eigen::Isometry3d& camera, bool cull) {
  const Eigen::Isometry3d camera_from_world = camera.inverse();
  const DrawnGeom* run_first = nullptr;
  const DrawnGeom* run_last = nullptr;
  const auto flush = [&] {
    if (run_first == nullptr) return;
    const size_t count = run_last->first_index + run_last->index_count - run_first->first_index;
    glDrawRangeElements(GL_TRIANGLES, static_cast<GLuint>(run_first->first_vertex),
                        static_cast<GLuint>(run_last->first_vertex + run_last->vertex_count - 1),
                        static_cast<GLsizei>(count), GL_UNSIGNED_INT,
                        indices_.data() + run_first->first_index);
    drawn_vertices_ += count;
    run_first = run_last = nullptr;
  };
  for (const auto& body : bodies_) {
    for (const DrawnGeom& geom : body) {
      if (geom.index_count == 0) continue;
      if (cull && !in_view(camera_from_world * geom.world_centre, geom.radius, k)) {
        flush();
        continue;
      }
      if (run_first == nullptr) run_first = &geom;
      run_last = &geom;
    }
  }
  flush();
}

}  // namespace camera_osmesa
