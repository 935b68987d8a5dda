// Whether two geoms' bounding boxes (ODE's, fresh after collision) come within a margin.
#pragma once

#include <ode/ode.h>

namespace cubsim::ode {

inline bool boxes_within(dGeomID first, dGeomID second, double margin) {
  dReal a[6], b[6];
  dGeomGetAABB(first, a);
  dGeomGetAABB(second, b);
  const double m = margin;
  return a[0] - m <= b[1] && b[0] - m <= a[1] && a[2] - m <= b[3] && b[2] - m <= a[3] &&
         a[4] - m <= b[5] && b[4] - m <= a[5];
}

}  // namespace cubsim::ode
