// The scene's bodies in ODE: a dynamic body at each moving link's centre of mass with its
// geoms offset from there, and static bodies as geoms without an ODE body.
#pragma once

#include <cubsim/plugin.hpp>
#include <deque>
#include <string>
#include <vector>

#include "frame.hpp"
#include "ode_world.hpp"

namespace cubsim::ode {

// Attached to every ODE geom (dGeomGetData): whose it is and its surface.
struct GeomTag {
  int32_t body = -1;        // scene body index; -1 for the ground plane
  int32_t model = -1;       // index of the body's robot or object; -1 for the ground
  double mu = -1;           // < 0: the world's default
  double bounce = -1;       // < 0: the world's default
  uint32_t order = 0;       // creation order: contacts are sorted by it, for reproducibility
  uint8_t self_side = 0;    // bit 1: matches self_collide's first list, bit 2: its second
  bool robot_link = false;  // a robot's link rather than a world object or the ground
  bool rolls = false;       // a world object's sphere or cylinder: it has rolling resistance
};

struct BodyRecord {
  std::string name;
  bool is_object = false;  // a world-file object rather than a robot link
  int32_t model = -1;
  dBodyID body = nullptr;                         // nullptr for a static body
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // in the body frame
  Frame static_frame;                             // the pose of a static body
  std::vector<std::pair<dGeomID, Frame>> static_geoms;
};

// Bodies declared with mass 0 that are not static get this mass (kg) and this rotational
// inertia (kg m^2) so that ODE can integrate them: massless links are common in URDF.
inline constexpr double kTinyMass = 1e-3;
inline constexpr double kTinyInertia = 1e-6;

class BodySet {
 public:
  // static_body: per scene body, whether it is static geometry (the scene's own static bodies
  // and the frozen links).
  BodySet(const cubsim_scene& scene, const std::vector<bool>& static_body, const Settings& settings,
          OdeWorld& world, Host& host);

  // The static plane z = 0, with the world's default surface.
  void add_ground_plane(dSpaceID space);

  size_t size() const { return bodies_.size(); }
  const BodyRecord& operator[](size_t i) const { return bodies_[i]; }
  dBodyID ode_body(int32_t index) const;  // nullptr for the world or a static body

  Frame frame(int32_t index) const;  // the world pose of the body frame (not the com)
  void set_frame(int32_t index, const Frame& frame);  // and zero velocity
  void velocity(int32_t index, double linear[3], double angular[3]) const;

  // Throws naming the first body with a non-finite state or a speed above max_speed.
  void check_motion(double sim_time, double max_speed) const;

  // Saving first re-normalises each orientation the way loading will (ODE normalises every
  // quaternion it is given), so that a loaded state continues bit for bit; the live bodies
  // change by a few units in the last place at most.
  void save(StateWriter& out);
  void load(StateReader& in);

 private:
  void add_body(const cubsim_body& body, int32_t index, bool is_static, const Settings& settings,
                OdeWorld& world, Host& host);
  void add_geoms(const cubsim_body& body, int32_t index, BodyRecord& record, dSpaceID space,
                 Host& host);
  const BodyRecord& checked(int32_t index) const;

  void let_rest(dBodyID body, const Settings& settings) const;

  uint8_t self_side_ = 0;  // of the body being added
  std::vector<BodyRecord> bodies_;
  std::deque<GeomTag> tags_;  // deque: geoms keep pointers to their tags
  std::vector<std::string> models_;
};

}  // namespace cubsim::ode
