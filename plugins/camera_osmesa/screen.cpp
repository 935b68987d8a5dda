#include "screen.hpp"

#include "pose_math.hpp"

namespace camera_osmesa {

Screen::Screen(const Eigen::Isometry3d& pose, double width, double height)
    : pose_(pose), width_(width), height_(height) {
  glGenTextures(1, &texture_);
}

Screen::~Screen() {
  glDeleteTextures(1, &texture_);
}

void Screen::show(const uint8_t* rgb, int width, int height) {
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, width, height, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  has_picture_ = true;
}

void Screen::draw() const {
  const double hw = width_ / 2, hh = height_ / 2;
  glDisable(GL_LIGHTING);
  glPushMatrix();
  glMultMatrixd(gl_matrix(pose_).data());
  if (has_picture_) {
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  }
  glColor3f(0.05f, 0.05f, 0.05f);  // a screen with nothing to show is dark
  // Texture row 0 is the picture's top row.
  glBegin(GL_QUADS);
  glTexCoord2d(0, 1);
  glVertex3d(0, hw, -hh);
  glTexCoord2d(1, 1);
  glVertex3d(0, -hw, -hh);
  glTexCoord2d(1, 0);
  glVertex3d(0, -hw, hh);
  glTexCoord2d(0, 0);
  glVertex3d(0, hw, hh);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glPopMatrix();
}

}  // namespace camera_osmesa
