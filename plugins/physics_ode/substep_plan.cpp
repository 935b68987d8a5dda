#include "substep_plan.hpp"

#include "bounding_boxes.hpp"

namespace cubsim::ode {

SubstepPlan::SubstepPlan(const BodySet& bodies, const SubstepRule& rule)
    : bodies_(bodies), rule_(rule) {
  for (size_t i = 0; i < bodies.size(); ++i) {
    dBodyID body = bodies[i].body;
    if (body == nullptr) continue;
    if (bodies[i].is_object) objects_.push_back(body);
    for (dGeomID g = dBodyGetFirstGeom(body); g != nullptr; g = dBodyGetNextGeom(g))
      (bodies[i].is_object ? object_geoms_ : link_geoms_).push_back(g);
  }
}

int SubstepPlan::substeps(double sim_time, const std::vector<ContactRecord>& contacts) {
  ++planned_;
  const bool engaged_now = engaged(contacts);
  if (engaged_now) fine_until_ = sim_time + rule_.hold;
  if (!engaged_now && sim_time >= fine_until_) return rule_.free_substeps;
  ++fine_;
  return rule_.substeps;
}

bool SubstepPlan::engaged(const std::vector<ContactRecord>& contacts) const {
  return touching(contacts) || near() || objects_moving();
}

bool SubstepPlan::objects_moving() const {
  const double limit = rule_.speed * rule_.speed;
  for (dBodyID body : objects_) {
    const dReal* v = dBodyGetLinearVel(body);
    if (v[0] * v[0] + v[1] * v[1] + v[2] * v[2] > limit) return true;
  }
  return false;
}

// A moving body of the kind asked for: frozen links and static objects are scenery here.
bool SubstepPlan::is_moving(const GeomTag* tag, bool object) const {
  if (tag->body < 0) return false;
  const BodyRecord& record = bodies_[static_cast<size_t>(tag->body)];
  return record.is_object == object && record.body != nullptr;
}

bool SubstepPlan::touching(const std::vector<ContactRecord>& contacts) const {
  for (const ContactRecord& c : contacts)
    if ((is_moving(c.a, false) && is_moving(c.b, true)) ||
        (is_moving(c.b, false) && is_moving(c.a, true)))
      return true;
  return false;
}

bool SubstepPlan::near() const {
  if (rule_.margin <= 0) return false;
  for (dGeomID link : link_geoms_)
    for (dGeomID object : object_geoms_)
      if (boxes_within(link, object, rule_.margin)) return true;
  return false;
}

}  // namespace cubsim::ode
