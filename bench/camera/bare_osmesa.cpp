#include "bare_osmesa.hpp"

#include <stdexcept>
#include <string>

#include "mesh.hpp"
#include "pinhole_camera.hpp"
#include "pose_math.hpp"

namespace camera_bench {
namespace {

using camera_osmesa::to_isometry;

camera_osmesa::Mesh mesh_of(const cubsim_geom& g) {
  const camera_osmesa::Tessellation detail;
  if (g.shape == CUBSIM_SHAPE_BOX) return camera_osmesa::box_mesh(g.dims[0], g.dims[1], g.dims[2]);
  if (g.shape == CUBSIM_SHAPE_SPHERE) return camera_osmesa::sphere_mesh(g.dims[0], detail);
  if (g.shape == CUBSIM_SHAPE_CYLINDER)
    return camera_osmesa::cylinder_mesh(g.dims[0], g.dims[1], detail);
  return {};
}

std::array<double, 16> eye_view(const cubsim_scene& scene, const char* name) {
  for (uint32_t i = 0; i < scene.sensor_count; ++i) {
    const cubsim_sensor& s = scene.sensors[i];
    if (std::string(s.name) == name && s.body >= 0)
      return camera_osmesa::gl_matrix(camera_osmesa::view_from_world(
          to_isometry(scene.bodies[s.body].pose) * to_isometry(s.pose)));
  }
  throw std::runtime_error(std::string("bench: the scene has no camera sensor ") + name);
}

}  // namespace

BareOsmesa::BareOsmesa(const cubsim_scene& scene)
    : left_view_(eye_view(scene, "left_eye")), right_view_(eye_view(scene, "right_eye")) {
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (context_ == nullptr) throw std::runtime_error("bench: OSMesaCreateContextExt failed");
  rgba_.resize(320 * 240 * 4);
  if (!OSMesaMakeCurrent(context_, rgba_.data(), GL_UNSIGNED_BYTE, 320, 240))
    throw std::runtime_error("bench: OSMesaMakeCurrent failed");
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  // Geometry baked into world coordinates once: the least work a renderer can do per frame.
  for (uint32_t b = 0; b < scene.body_count; ++b) {
    const cubsim_body& body = scene.bodies[b];
    for (uint32_t g = 0; g < body.geom_count; ++g) {
      const cubsim_geom& geom = body.geoms[g];
      if (!geom.visible) continue;
      const camera_osmesa::Mesh mesh = mesh_of(geom);
      const Eigen::Isometry3d pose = to_isometry(body.pose) * to_isometry(geom.pose);
      Part part;
      part.colour = {geom.rgba[0], geom.rgba[1], geom.rgba[2]};
      for (size_t v = 0; v + 2 < mesh.positions.size(); v += 3) {
        const Eigen::Vector3d p =
            pose * Eigen::Vector3d(mesh.positions[v], mesh.positions[v + 1], mesh.positions[v + 2]);
        const Eigen::Vector3d n =
            pose.linear() *
            Eigen::Vector3d(mesh.normals[v], mesh.normals[v + 1], mesh.normals[v + 2]);
        for (int k = 0; k < 3; ++k) {
          part.positions.push_back(static_cast<float>(p[k]));
          part.normals.push_back(static_cast<float>(n[k]));
        }
      }
      parts_.push_back(std::move(part));
    }
  }
  if (scene.ground_plane) add_floor();
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glMatrixMode(GL_PROJECTION);
  const auto f = camera_osmesa::frustum(camera_osmesa::Intrinsics{});
  glFrustum(f[0], f[1], f[2], f[3], f[4], f[5]);
  glMatrixMode(GL_MODELVIEW);
}

BareOsmesa::~BareOsmesa() {
  OSMesaDestroyContext(context_);
}

// The same 1 m checker tiles over 20 m x 20 m as the plugin's floor, in one array.
void BareOsmesa::add_floor() {
  for (int i = -10; i < 10; ++i)
    for (int j = -10; j < 10; ++j) {
      const float shade = ((i + j) % 2 == 0) ? 0.58f : 0.46f;
      const float x0 = static_cast<float>(i), y0 = static_cast<float>(j);
      const float corners[6][2] = {{x0, y0}, {x0 + 1, y0},     {x0 + 1, y0 + 1},
                                   {x0, y0}, {x0 + 1, y0 + 1}, {x0, y0 + 1}};
      for (const auto& c : corners) {
        floor_positions_.insert(floor_positions_.end(), {c[0], c[1], 0});
        floor_colours_.insert(floor_colours_.end(), {shade, shade, shade});
      }
    }
}

void BareOsmesa::render_eye(const std::array<double, 16>& view) {
  glClearColor(0.7f, 0.8f, 0.92f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadMatrixd(view.data());
  glEnableClientState(GL_VERTEX_ARRAY);
  if (!floor_positions_.empty()) {
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, floor_positions_.data());
    glColorPointer(3, GL_FLOAT, 0, floor_colours_.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(floor_positions_.size() / 3));
    glDisableClientState(GL_COLOR_ARRAY);
  }
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  const GLfloat light[4] = {1.5f, -1.0f, 2.5f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (const Part& part : parts_) {
    glColor3f(part.colour[0], part.colour[1], part.colour[2]);
    glVertexPointer(3, GL_FLOAT, 0, part.positions.data());
    glNormalPointer(GL_FLOAT, 0, part.normals.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(part.positions.size() / 3));
  }
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glFinish();
  const size_t pixels = rgba_.size() / 4;
  const size_t offset = rgb_.size();
  rgb_.resize(offset + pixels * 3);
  for (size_t i = 0; i < pixels; ++i)
    for (int c = 0; c < 3; ++c) rgb_[offset + 3 * i + c] = rgba_[4 * i + c];
}

void BareOsmesa::render_stereo() {
  rgb_.clear();
  render_eye(left_view_);
  render_eye(right_view_);
}

}  // namespace camera_bench
