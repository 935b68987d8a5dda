// physics_ode: the default physics backend. Instantiates the host's scene in ODE, steps it
// every physics step (with sub-steps), drives the joints from command ports and publishes
// joint states, body poses, contacts and touch forces.
#include <chrono>
#include <cmath>
#include <cubsim/plugin.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "armature.hpp"
#include "body_set.hpp"
#include "contact_stage.hpp"
#include "effort_limits.hpp"
#include "freeze_plan.hpp"
#include "joint_controllers.hpp"
#include "joint_set.hpp"
#include "model_ports.hpp"
#include "ode_world.hpp"
#include "settings.hpp"
#include "solver_islands.hpp"
#include "solver_log.hpp"
#include "step_softness.hpp"
#include "substep_plan.hpp"

namespace cubsim::ode {
namespace {

constexpr uint32_t kStateVersion = 3;  // 2: joint goals know whether their target held
                                       // 3: the substep plan's fine-step hold
constexpr const char* kPluginName = "physics_ode";

template <typename F>
void timed(double& total_seconds, F&& work) {
  const auto begin = std::chrono::steady_clock::now();
  work();
  total_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

}  // namespace

class PhysicsOde final : public PhysicsPlugin {
 public:
  using PhysicsPlugin::PhysicsPlugin;

  void configure() override {
    settings_ = read_settings(*this);
    poses_port_ = output<Poses>("/physics/poses");
    contacts_port_ = output<Contacts>("/physics/contacts");
  }

  void build(const cubsim_scene& scene) override {
    if (world_) throw std::logic_error("physics_ode: build() was called twice");
    for (double g : scene.gravity)
      if (!std::isfinite(g)) throw std::invalid_argument("physics_ode: gravity is not finite");
    world_ = std::make_unique<OdeWorld>(settings_, scene.gravity);
    const FreezePlan frozen = plan_freeze(scene, settings_.freeze);
    bodies_ = std::make_unique<BodySet>(scene, frozen.static_body, settings_, *world_, host());
    joints_ = std::make_unique<JointSet>(scene, frozen.frozen_joint, *bodies_, *world_, host());
    apply_armature(settings_.armature, *joints_);
    apply_effort_limits(settings_.effort_limits, *joints_);
    contacts_ = std::make_unique<ContactStage>(settings_, scene.gravity, scene);
    softness_ = std::make_unique<StepSoftness>(Softness{settings_.erp, settings_.cfm},
                                               settings_.soft_cfm, settings_.reference_step);
    controllers_ = std::make_unique<JointControllers>(*joints_, settings_.position_gains,
                                                      settings_.hold_initial, host());
    model_ports_ = std::make_unique<ModelPorts>(*this, scene, *joints_);
    if (scene.ground_plane) bodies_->add_ground_plane(world_->static_space());
    // full_iterations is checked against the joints even while every count is the same.
    if (splits_iterations() || settings_.solver_log || !settings_.full_iterations.empty() ||
        !settings_.direct_joints.empty()) {
      islands_ =
          std::make_unique<SolverIslands>(scene, *bodies_, *joints_, settings_.touch_margin,
                                          settings_.full_iterations, settings_.direct_joints);
      solver_log_ = std::make_unique<SolverLog>(
          settings_.solver_log ? host().output_dir() + "/solver_rows.csv" : "");
    }
    const SubstepRule rule{settings_.substeps, settings_.free_substeps, settings_.free_margin,
                           settings_.free_hold, settings_.free_speed};
    if (rule.adaptive()) substep_plan_ = std::make_unique<SubstepPlan>(*bodies_, rule);
    poses_message_.names.clear();
    for (size_t i = 0; i < bodies_->size(); ++i) poses_message_.names.push_back((*bodies_)[i].name);
  }

  void start() override {
    if (world_) publish();
  }

  void step(double sim_time, double dt) override {
    if (!world_) throw std::logic_error("physics_ode: step() before build()");
    if (!(dt > 0) || !std::isfinite(dt))
      throw std::invalid_argument("physics_ode: the host asked for a step of " +
                                  std::to_string(dt) + " s");
    model_ports_->read_commands(*controllers_);
    int substeps = settings_.substeps;
    for (int s = 0; s < substeps; ++s) {
      timed(collide_time_s_, [&] { contacts_->collide(world_->space(), world_->static_space()); });
      if (s == 0 && substep_plan_)
        substeps = substep_plan_->substeps(sim_time, contacts_->contacts());
      const double h = dt / substeps;
      controllers_->apply(h);
      softness_->prepare(world_->world(), *joints_, h);
      contacts_->create_joints(world_->world(), world_->contact_group(), softness_->contact_cfm());
      timed(step_time_s_, [&] { solve(sim_time + s * h, h); });
      joints_->measure_efforts();
      contacts_->measure_forces();
      world_->clear_contacts();
      total_contacts_ += contacts_->contacts().size();
      ++ode_steps_;
      bodies_->check_motion(sim_time + (s + 1) * h, settings_.max_speed);
    }
    ++steps_;
    publish();
  }

  std::vector<uint8_t> save_state() override {
    if (!world_) throw std::logic_error("physics_ode: save_state() before build()");
    StateWriter out(kPluginName, kStateVersion);
    bodies_->save(out);
    controllers_->save(out);
    out.put(static_cast<uint64_t>(world_->random_seed()));
    out.put(substep_plan_ != nullptr);
    if (substep_plan_) substep_plan_->save(out);
    return out.bytes();
  }

  void load_state(const std::vector<uint8_t>& state) override {
    if (!world_) throw std::logic_error("physics_ode: load_state() before build()");
    StateReader in(state, kPluginName, 1, kStateVersion);
    bodies_->load(in);
    controllers_->load(in, in.version());
    world_->set_random_seed(static_cast<unsigned long>(in.get<uint64_t>()));
    if (in.version() >= 3) load_substep_plan(in);
    if (!in.at_end()) throw std::runtime_error("physics_ode: the state has trailing bytes");
  }

  void stop() override {
    host().report("steps", static_cast<double>(steps_));
    host().report(
        "mean_contacts_per_step",
        ode_steps_ ? static_cast<double>(total_contacts_) / static_cast<double>(ode_steps_) : 0.0);
    host().report("ode_steps", static_cast<double>(ode_steps_));
    if (substep_plan_) host().report("fine_step_fraction", substep_plan_->fine_step_fraction());
    host().report("step_time_s", step_time_s_);
    host().report("collide_time_s", collide_time_s_);
    host().report_json("final_positions", final_positions().dump());
    if (solver_log_) solver_log_->report(host());
  }

  void body_pose(int32_t body, double pose[CUBSIM_POSE_SIZE]) override {
    write_pose(built().frame(body), pose);
  }
  void body_velocity(int32_t body, double linear[3], double angular[3]) override {
    built().velocity(body, linear, angular);
  }
  void joint_state(int32_t joint, double* position, double* velocity, double* effort) override {
    built();
    if (joint < 0 || static_cast<size_t>(joint) >= joints_->size())
      throw std::out_of_range("physics_ode: no joint " + std::to_string(joint));
    const auto j = static_cast<size_t>(joint);
    if (position) *position = joints_->position(j);
    if (velocity) *velocity = joints_->velocity(j);
    if (effort) *effort = joints_->effort(j);
  }
  void set_body_pose(int32_t body, const double pose[CUBSIM_POSE_SIZE]) override {
    if (!is_finite_pose(pose))
      throw std::invalid_argument("physics_ode: set_body_pose was given a pose that is not finite");
    built().set_frame(body, frame_of(pose));
  }

 private:
  // A state saved with or without the plan loads into a run with or without it (without a
  // saved hold the fine step starts from none, as at the start of a run).
  void load_substep_plan(StateReader& in) {
    if (!in.get<bool>()) return;
    const double fine_until = in.get<double>();
    if (substep_plan_) substep_plan_->restore(fine_until);
  }

  bool splits_iterations() const {
    return settings_.untouched_iterations < settings_.iterations ||
           settings_.object_iterations < settings_.iterations ||
           settings_.touched_sor_w != settings_.sor_w;
  }

  void solve(double sim_time, double h) {
    if (!islands_) return world_->step(h);
    islands_->group(contacts_->contacts());
    const IterationCounts counts{settings_.iterations, settings_.untouched_iterations,
                                 settings_.object_iterations, kDirectSolver};
    solver_log_->add(sim_time, *islands_, counts);
    const Relaxations relaxations{settings_.touched_sor_w, settings_.sor_w, settings_.sor_w,
                                  settings_.sor_w};
    islands_->step(*world_, h, counts, relaxations);
  }

  BodySet& built() {
    if (!bodies_) throw std::logic_error("physics_ode: the scene is not built yet");
    return *bodies_;
  }

  void publish() {
    poses_message_.poses.resize(bodies_->size() * CUBSIM_POSE_SIZE);
    for (size_t i = 0; i < bodies_->size(); ++i)
      write_pose(bodies_->frame(static_cast<int32_t>(i)),
                 &poses_message_.poses[i * CUBSIM_POSE_SIZE]);
    poses_port_.publish(poses_message_);
    publish_contacts();
    model_ports_->publish(*joints_, contacts_->body_normal_force());
  }

  const char* body_name(const GeomTag* tag) const {
    return tag->body >= 0 ? (*bodies_)[static_cast<size_t>(tag->body)].name.c_str() : nullptr;
  }

  // Every step, so it reuses its buffer and points at the bodies' own names: no allocation.
  void publish_contacts() {
    contact_items_.clear();
    for (const ContactRecord& record : contacts_->contacts()) {
      const dContactGeom& g = record.contact.geom;
      cubsim_contact c{};
      c.size = sizeof(c);
      c.body_a = body_name(record.a);
      c.body_b = body_name(record.b);
      // ODE's normal points from g2 towards g1; the message's points from a to b.
      for (int k = 0; k < 3; ++k) c.position[k] = g.pos[k], c.normal[k] = -g.normal[k];
      c.depth = g.depth;
      c.normal_force = record.normal_force;
      contact_items_.push_back(c);
    }
    contacts_port_.publish_c({sizeof(cubsim_contacts), static_cast<uint32_t>(contact_items_.size()),
                              contact_items_.data()});
  }

  nlohmann::json final_positions() const {
    nlohmann::json positions = nlohmann::json::object();
    if (!bodies_) return positions;
    for (size_t i = 0; i < bodies_->size(); ++i) {
      const BodyRecord& r = (*bodies_)[i];
      if (!r.is_object || r.body == nullptr) continue;
      const Eigen::Vector3d p = bodies_->frame(static_cast<int32_t>(i)).position;
      positions[r.name] = {p.x(), p.y(), p.z()};
    }
    return positions;
  }

  Settings settings_;
  // Declared first so that it goes last: the sets below only refer to its ODE objects.
  std::unique_ptr<OdeWorld> world_;
  std::unique_ptr<BodySet> bodies_;
  std::unique_ptr<JointSet> joints_;
  std::unique_ptr<ContactStage> contacts_;
  std::unique_ptr<StepSoftness> softness_;
  std::unique_ptr<JointControllers> controllers_;
  std::unique_ptr<ModelPorts> model_ports_;
  std::unique_ptr<SolverIslands> islands_;  // only when the iterations differ or are logged
  std::unique_ptr<SolverLog> solver_log_;
  std::unique_ptr<SubstepPlan> substep_plan_;  // only when free_substeps < substeps
  Output<Poses> poses_port_;
  Output<Contacts> contacts_port_;
  std::vector<cubsim_contact> contact_items_;
  Poses poses_message_;
  uint64_t steps_ = 0, ode_steps_ = 0, total_contacts_ = 0;
  double step_time_s_ = 0, collide_time_s_ = 0;
};

}  // namespace cubsim::ode

CUBSIM_PLUGIN(cubsim::ode::PhysicsOde, "physics_ode", "0.1.0", CUBSIM_KIND_PHYSICS,
              "ODE rigid-body physics: bodies, joints with motors, contacts with friction")
