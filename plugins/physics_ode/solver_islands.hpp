// The groups of bodies QuickStep solves together in a step (ODE's islands: bodies linked by
// robot joints or this step's contacts), the constraint rows each group gives the solver, and
// what each island is: a robot touching a world object, a robot touching none, or objects
// alone.
//
// QuickStep's cost is its iterations times its rows, and it needs its full iterations only
// where a hand holds or pushes an object; an arm moving through free space converges in fewer,
// objects resting on their own in fewer still. Each kind of island is solved with its own
// count: one QuickStep call per kind present, each with the other kinds' bodies disabled
// (islands share no constraint, so each call solves exactly its own islands). A small island
// without contacts (the head: 6 hinges, 36 rows) is solved exactly by ODE's direct solver
// (dWorldStep) for less than QuickStep's full count costs it.
#pragma once

#include <array>
#include <string>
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

enum class IslandKind : int { touched = 0, robot = 1, objects = 2, direct = 3 };
inline constexpr int kIslandKinds = 4;
inline constexpr std::array<const char*, kIslandKinds> kIslandKindNames{"touched", "robot",
                                                                        "objects", "direct"};

// QuickStep iterations per island kind; kDirectSolver: ODE's direct solver instead.
using IterationCounts = std::array<int, kIslandKinds>;
// QuickStep's over-relaxation per island kind (the direct solver ignores it).
using Relaxations = std::array<double, kIslandKinds>;
inline constexpr int kDirectSolver = 0;

class SolverIslands {
 public:
  // touch_margin > 0: a robot link whose bounding box comes within it (m) of a world object's
  // counts as touching it, so that a hand about to grasp is solved as in the grasp.
  // full_iteration_joints: joint-name patterns whose child links' islands always count as
  // touched (e.g. the head that carries the eye cameras, whose pose vision relies on).
  // direct_joints: joint-name patterns whose child links' islands are direct (solved exactly).
  SolverIslands(const cubsim_scene& scene, const BodySet& bodies, const JointSet& joints,
                double touch_margin, const std::vector<std::string>& full_iteration_joints,
                const std::vector<std::string>& direct_joints);

  // After collision, before the step: groups the dynamic bodies and counts their rows.
  void group(const std::vector<ContactRecord>& contacts);

  // One ODE step of dt, each kind of island with its count (kDirectSolver: dWorldStep) and
  // relaxation; a single call when the kinds present share both.
  void step(OdeWorld& world, double dt, const IterationCounts& iterations,
            const Relaxations& sor_w);

  const SolverRows& rows(IslandKind kind) const { return rows_[index(kind)]; }
  int islands(IslandKind kind) const { return islands_[index(kind)]; }

 private:
  static size_t index(IslandKind kind) { return static_cast<size_t>(kind); }
  int32_t root(int32_t body);
  void join(int32_t a, int32_t b);
  IslandKind kind_of(int32_t body) { return kind_[static_cast<size_t>(root(body))]; }
  bool is_dynamic(int32_t body) const;
  void link(const std::vector<ContactRecord>& contacts);
  void classify(const std::vector<ContactRecord>& contacts);
  void count_rows(const std::vector<ContactRecord>& contacts);
  SolverRows joint_rows(const JointRecord& joint) const;
  void mark_near_links();
  std::vector<int32_t> links_of(const std::vector<std::string>& patterns,
                                const char* parameter) const;

  const BodySet& bodies_;
  const JointSet& joints_;
  std::vector<int32_t> parent_of_joint_, child_of_joint_;
  std::vector<int32_t> dynamic_;  // scene indices of the dynamic bodies
  double touch_margin_;
  std::vector<std::pair<dGeomID, int32_t>> link_geoms_;  // dynamic robot links' geoms, body
  std::vector<dGeomID> object_geoms_;                    // dynamic world objects' geoms
  std::vector<int32_t> full_bodies_;    // links whose islands always get the full count
  std::vector<int32_t> direct_bodies_;  // links whose islands the direct solver steps
  std::vector<int32_t> up_;             // union-find links, by scene body index
  std::vector<IslandKind> kind_;        // by root body
  std::array<SolverRows, kIslandKinds> rows_;
  std::array<int, kIslandKinds> islands_{};
};

}  // namespace cubsim::ode
