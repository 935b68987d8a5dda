// How finely each physics step is integrated: `substeps` ODE steps while a robot link touches a
// world object (or comes within a margin of one, or did so lately), `free_substeps` otherwise.
//
// A grasp needs 1 ms steps (a ball slips out of the fingers at 2 ms), but an arm moving through
// free space and objects resting on their own integrate as well at 2 ms, for half the solver's
// work. Objects that move on their own (falling, toppling, rolling) keep the fine step too: a
// resting object is what integrates alike at both steps. The plan is decided at the start of each
// physics step from that step's first collision (its contacts and the links' bounding boxes), so a
// contact that forms inside a coarse step is integrated coarsely for that one step at most; the
// margin and the hold keep the fine step through an approach and for a while after a release.
#pragma once

#include <cstdint>
#include <cubsim/state.hpp>
#include <utility>
#include <vector>

#include "body_set.hpp"
#include "contact_stage.hpp"

namespace cubsim::ode {

struct SubstepRule {
  int substeps = 1;       // ODE steps per physics step while engaged
  int free_substeps = 1;  // ... while no robot link is engaged with a world object
  double margin = 0;      // m between bounding boxes that counts as engaged
  double hold = 0;        // s the fine step lasts after the last engagement
  double speed = 1e9;     // m/s: a world object faster than this (falling, toppling) is engaged
  bool adaptive() const { return free_substeps < substeps; }
};

class SubstepPlan {
 public:
  SubstepPlan(const BodySet& bodies, const SubstepRule& rule);

  // The ODE steps for the physics step starting at sim_time, after its first collision.
  int substeps(double sim_time, const std::vector<ContactRecord>& contacts);

  double fine_step_fraction() const {
    return planned_ ? static_cast<double>(fine_) / static_cast<double>(planned_) : 0.0;
  }

  void save(StateWriter& out) const { out.put(fine_until_); }
  void restore(double fine_until) { fine_until_ = fine_until; }

 private:
  bool engaged(const std::vector<ContactRecord>& contacts) const;
  bool touching(const std::vector<ContactRecord>& contacts) const;
  bool near() const;
  bool objects_moving() const;
  bool is_moving(const GeomTag* tag, bool object) const;

  const BodySet& bodies_;
  SubstepRule rule_;
  std::vector<dGeomID> link_geoms_;    // dynamic robot links' geoms
  std::vector<dGeomID> object_geoms_;  // dynamic world objects' geoms
  std::vector<dBodyID> objects_;       // dynamic world objects
  double fine_until_ = 0;              // s: the fine step holds before this time
  uint64_t planned_ = 0, fine_ = 0;
};

}  // namespace cubsim::ode
