// The groups of bodies QuickStep solves together in a step (ODE's islands: bodies linked by
// robot joints or this step's contacts), the constraint rows each group gives the solver, and
// whether a robot link touches a world object in it.
//
// QuickStep's cost is its iterations times its rows, and it needs its full iterations only
// where a hand holds or pushes an object; an arm moving through free space, the head and
// objects resting on their own converge in far fewer. With untouched_iterations below
// iterations, a step solves the touched islands with `iterations` and the others with
// `untouched_iterations`: two QuickStep calls, each with the other group's bodies disabled
// (islands share no constraint, so each call solves exactly its own islands).
#pragma once

#include <vector>

#include "contact_stage.hpp"
#include "joint_set.hpp"

namespace cubsim::ode {

// Constraint rows by where they come from (ODE's counts: a hinge or slider 5, plus one for its
// motor or an active stop; a fixed joint 6; a contact 3, or 1 without friction; a rolling
// contact up to 3 more).
struct SolverRows {
  double joint = 0;    // the joints' own rows
  double motor = 0;    // motor or stop rows
  double contact = 0;  // contact normal and friction rows
  double rolling = 0;  // rolling and spinning resistance rows
  double total() const { return joint + motor + contact + rolling; }
  SolverRows& operator+=(const SolverRows& o) {
    joint += o.joint, motor += o.motor, contact += o.contact, rolling += o.rolling;
    return *this;
  }
};

class SolverIslands {
 public:
  SolverIslands(const cubsim_scene& scene, const BodySet& bodies, const JointSet& joints);

  // After collision, before the step: groups the dynamic bodies and counts their rows.
  void group(const std::vector<ContactRecord>& contacts);

  // One ODE step of dt: the touched islands with `touched` iterations, the others with
  // `untouched`; a single QuickStep call when every island is of one kind.
  void step(OdeWorld& world, double dt, int touched, int untouched);

  const SolverRows& touched_rows() const { return touched_rows_; }
  const SolverRows& untouched_rows() const { return untouched_rows_; }
  int islands() const { return islands_; }
  int touched_islands() const { return touched_islands_; }

 private:
  int32_t root(int32_t body);
  void join(int32_t a, int32_t b);
  SolverRows joint_rows(const JointRecord& joint) const;
  // Disables the bodies of the islands that are not of this kind.
  void solve_only(bool touched);

  const BodySet& bodies_;
  const JointSet& joints_;
  std::vector<int32_t> parent_of_joint_, child_of_joint_;
  std::vector<int32_t> dynamic_;  // scene indices of the dynamic bodies
  std::vector<int32_t> up_;       // union-find links, by scene body index
  std::vector<bool> touched_;     // by root body
  SolverRows touched_rows_, untouched_rows_;
  int islands_ = 0, touched_islands_ = 0;
};

}  // namespace cubsim::ode
