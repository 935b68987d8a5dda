// The screen of the thesis's colour-tracking experiment: a textured quad in the world showing an
// image, a video or a live image port. The quad lies in its local y–z plane and shows its
// picture towards local -x (image up = +z, image right = -y), so that a screen at rpy 0 0 0 in
// front of a robot looking along +x faces the robot.
#pragma once

#include <GL/gl.h>

#include <Eigen/Geometry>
#include <cstdint>

namespace camera_osmesa {

class Screen {
 public:
  Screen(const Eigen::Isometry3d& pose, double width, double height);
  ~Screen();
  Screen(const Screen&) = delete;
  Screen& operator=(const Screen&) = delete;

  // Uploads a new picture (RGB, rows top to bottom); needs the current context.
  void show(const uint8_t* rgb, int width, int height);
  void draw() const;

 private:
  Eigen::Isometry3d pose_;
  double width_, height_;
  GLuint texture_ = 0;
  bool has_picture_ = false;
};

}  // namespace camera_osmesa
