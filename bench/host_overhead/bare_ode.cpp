#include "bare_ode.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace cubsim::bench {

struct BareOde::Impl {
  BareSettings settings;
  double gravity[3];
  dWorldID world;
  dSpaceID space;
  dJointGroupID contact_group;
  std::vector<dContactGeom> scratch;
  std::vector<double> geom_mu;  // indexed through the geom's data pointer
  uint64_t* contact_count;
};

namespace {

dGeomID make_geom(const cubsim_geom& g, dSpaceID space) {
  switch (g.shape) {
    case CUBSIM_SHAPE_BOX: return dCreateBox(space, g.dims[0], g.dims[1], g.dims[2]);
    case CUBSIM_SHAPE_SPHERE: return dCreateSphere(space, g.dims[0]);
    case CUBSIM_SHAPE_CYLINDER: return dCreateCylinder(space, g.dims[0], g.dims[1]);
    default: throw std::runtime_error("the bare baseline handles boxes, spheres and cylinders");
  }
}

void place(dGeomID geom, const double pose[7]) {
  dGeomSetPosition(geom, pose[0], pose[1], pose[2]);
  const dQuaternion q{pose[3], pose[4], pose[5], pose[6]};
  dGeomSetQuaternion(geom, q);
}

// The same surface as plugins/physics_ode: pyramid friction with its first edge along the slip.
void near_callback(void* data, dGeomID g1, dGeomID g2) {
  auto* impl = static_cast<BareOde::Impl*>(data);
  dBodyID b1 = dGeomGetBody(g1), b2 = dGeomGetBody(g2);
  if (b1 == nullptr && b2 == nullptr) return;
  const int n = dCollide(g1, g2, impl->settings.max_contacts, impl->scratch.data(),
                         sizeof(dContactGeom));
  auto mu_of = [&](dGeomID g) {
    const auto index = reinterpret_cast<intptr_t>(dGeomGetData(g));
    const double mu = index > 0 ? impl->geom_mu[static_cast<size_t>(index - 1)] : -1;
    return mu < 0 ? impl->settings.mu : mu;
  };
  for (int i = 0; i < n; ++i) {
    dContact contact{};
    contact.geom = impl->scratch[static_cast<size_t>(i)];
    contact.surface.mode = dContactApprox1 | dContactFDir1;
    contact.surface.mu = std::min(mu_of(g1), mu_of(g2));
    dVector3 v1{0, 0, 0}, v2{0, 0, 0};
    const dReal* p = contact.geom.pos;
    if (b1) dBodyGetPointVel(b1, p[0], p[1], p[2], v1);
    if (b2) dBodyGetPointVel(b2, p[0], p[1], p[2], v2);
    const dReal* nrm = contact.geom.normal;
    double d[3];
    double along = 0;
    for (int k = 0; k < 3; ++k) along += (v1[k] - v2[k]) * nrm[k];
    for (int k = 0; k < 3; ++k) d[k] = v1[k] - v2[k] - along * nrm[k];
    double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (norm < 1e-4) {
      double g_along = 0;
      for (int k = 0; k < 3; ++k) g_along += impl->gravity[k] * nrm[k];
      for (int k = 0; k < 3; ++k) d[k] = impl->gravity[k] - g_along * nrm[k];
      norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }
    if (norm < 1e-9) {
      dVector3 a, b;
      dPlaneSpace(nrm, a, b);
      for (int k = 0; k < 3; ++k) d[k] = a[k];
      norm = 1;
    }
    for (int k = 0; k < 3; ++k) contact.fdir1[k] = d[k] / norm;
    dJointID joint = dJointCreateContact(impl->world, impl->contact_group, &contact);
    dJointAttach(joint, b1, b2);
  }
  *impl->contact_count += static_cast<uint64_t>(n);
}

}  // namespace

BareOde::BareOde(const cubsim_scene& scene, const BareSettings& settings) : impl_(new Impl) {
  dInitODE2(0);
  impl_->settings = settings;
  impl_->contact_count = &contacts_;
  for (int k = 0; k < 3; ++k) impl_->gravity[k] = scene.gravity[k];
  impl_->world = dWorldCreate();
  impl_->space = dHashSpaceCreate(nullptr);
  impl_->contact_group = dJointGroupCreate(0);
  impl_->scratch.resize(static_cast<size_t>(settings.max_contacts));
  dWorldSetGravity(impl_->world, scene.gravity[0], scene.gravity[1], scene.gravity[2]);
  dWorldSetERP(impl_->world, settings.erp);
  dWorldSetCFM(impl_->world, settings.cfm);
  dWorldSetContactSurfaceLayer(impl_->world, settings.surface_layer);
  dWorldSetQuickStepNumIterations(impl_->world, settings.iterations);
  dWorldSetAutoDisableFlag(impl_->world, 0);
  if (scene.ground_plane) dCreatePlane(impl_->space, 0, 0, 1, 0);
  for (uint32_t i = 0; i < scene.body_count; ++i) {
    const cubsim_body& b = scene.bodies[i];
    if (scene.joint_count > 0) throw std::runtime_error("the bare baseline steps objects only");
    const cubsim_geom& g = b.geoms[0];
    dGeomID geom = make_geom(g, impl_->space);
    impl_->geom_mu.push_back(g.mu);
    dGeomSetData(geom, reinterpret_cast<void*>(static_cast<intptr_t>(impl_->geom_mu.size())));
    if (b.is_static) {
      place(geom, b.pose);
      continue;
    }
    dBodyID body = dBodyCreate(impl_->world);
    dMass m;
    dMassSetParameters(&m, b.mass, 0, 0, 0, b.inertia[0], b.inertia[3], b.inertia[5],
                       b.inertia[1], b.inertia[2], b.inertia[4]);
    dBodySetMass(body, &m);
    dBodySetPosition(body, b.pose[0], b.pose[1], b.pose[2]);
    const dQuaternion q{b.pose[3], b.pose[4], b.pose[5], b.pose[6]};
    dBodySetQuaternion(body, q);
    dGeomSetBody(geom, body);
  }
}

BareOde::~BareOde() {
  dJointGroupDestroy(impl_->contact_group);
  dSpaceDestroy(impl_->space);
  dWorldDestroy(impl_->world);
  delete impl_;
}

void BareOde::step(double dt) {
  dSpaceCollide(impl_->space, impl_, &near_callback);
  dWorldQuickStep(impl_->world, dt);
  dJointGroupEmpty(impl_->contact_group);
}

}  // namespace cubsim::bench
