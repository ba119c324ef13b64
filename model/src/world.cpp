#include "lauv/model/world.hpp"

#include <ode/ode.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "lauv/model/ode_error.hpp"
#include "lauv/model/random_stream.hpp"
#include "lauv/model/rk4_integrator.hpp"
#include "lauv/model/vehicle_file.hpp"

namespace lauv::model {
namespace {

constexpr int kMaxContactsPerPair = 8;

// The largest rotation (rad) a body may make in one step for ODE to be handed
// it. ODE advances its quaternion by ½·h·ω⊗q and normalises the sum: beyond
// h·|ω| of about 2.7e154 the squared norm overflows and the quaternion becomes
// zero or NaN, and on a NaN ODE aborts the process (dxNormalize4). Nothing
// physical comes near this bound; it leaves ODE's rounding a wide margin.
constexpr double kMaxRotationPerStep = 1e150;

bool all_finite(const ActuatorState& s) {
  bool finite = std::isfinite(s.rpm);
  for (const double a : s.fin_angle)
    finite = finite && std::isfinite(a);
  return finite;
}

bool all_finite(const VehicleState& s) {
  return s.position.allFinite() && s.attitude.coeffs().allFinite() && s.nu.allFinite();
}

std::uint64_t stream_seed(std::uint64_t master, const char* stream) {
  return RandomStream::derive_seed(master, RandomStream::hash_name(stream));
}

void check_config(const WorldConfig& c) {
  if (!std::isfinite(c.step) || c.step <= 0.0) {
    throw std::invalid_argument("world: step must be a positive number of seconds");
  }
  if (c.integrator == Integrator::kRk4 && (c.seabed_collision || c.vehicle_collision)) {
    throw std::invalid_argument(
        "world: collisions need the ODE integrator (the RK4 reference has no contacts)");
  }
  const CurrentParams& cur = c.environment.current;
  if (!cur.mean_ned.allFinite() || !std::isfinite(cur.sigma) || cur.sigma < 0.0 ||
      !std::isfinite(cur.time_constant) || cur.time_constant <= 0.0) {
    throw std::invalid_argument(
        "world: current needs a finite mean, sigma >= 0 and a positive time constant");
  }
  if (std::isnan(c.environment.seabed_depth) || c.environment.seabed_depth <= 0.0) {
    throw std::invalid_argument("world: seabed depth must be positive (or infinite for none)");
  }
  for (const double s : c.environment.seabed_slope) {
    if (!std::isfinite(s))
      throw std::invalid_argument("world: the seabed slope must be finite");
  }
  for (const Obstacle& o : c.environment.obstacles) {
    if (!o.center_ned.allFinite() || !std::isfinite(o.radius) || o.radius <= 0.0)
      throw std::invalid_argument("world: an obstacle needs a finite centre and a radius > 0");
  }
}

}  // namespace

// ODE's handles. Created for the ODE integrator only.
struct World::Ode {
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  dGeomID seabed = nullptr;

  explicit Ode(const WorldConfig& c) {
    install_ode_handlers();  // before any call: ODE's own would abort the process
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
    dRandSetSeed(static_cast<unsigned long>(stream_seed(c.seed, "ode") & 0xFFFFFFFFUL));
    world = dWorldCreate();
    dWorldSetGravity(world, 0, 0, 0);  // weight and buoyancy are in the model's g(η)
    if (c.seabed_collision || c.vehicle_collision) {
      space = dSimpleSpaceCreate(nullptr);  // fixed pair order: deterministic
      contacts = dJointGroupCreate(0);
      if (c.seabed_collision && std::isfinite(c.environment.seabed_depth)) {
        // Plane n·p = d with n pointing up out of the seabed (−z in NED when
        // flat): z = D + s_n x + s_e y, i.e. (s_n, s_e, −1)·p = −D, normalised.
        const auto& e = c.environment;
        const double sn = e.seabed_slope[0], se = e.seabed_slope[1];
        const double k = 1.0 / std::sqrt(sn * sn + se * se + 1.0);
        seabed = dCreatePlane(space, sn * k, se * k, -k, -e.seabed_depth * k);
      }
    }
  }
  ~Ode() {
    try {  // as in ~World: ODE may assert after an error it raised
      if (contacts)
        dJointGroupDestroy(contacts);
      if (space)
        dSpaceDestroy(space);  // destroys the geoms in it
      dWorldDestroy(world);
    } catch (const OdeError&) {
    }
    dCloseODE();
  }
};

struct World::Vehicle {
  std::string name;
  HydrodynamicModel model;
  RigidBodyAtCg rigid_body;
  ActuatorDynamics actuators;
  VehicleState state;
  Vector6 nu_dot = Vector6::Zero();
  dBodyID body = nullptr;
  dGeomID hull = nullptr;

  // The step being computed (World::step), committed only when every vehicle's
  // is finite. Kept here rather than in a per-step container: no allocation.
  struct Next {
    ActuatorState actuators;   // at the end of the step
    ActuationInput actuation;  // what the hull feels during it
    Vector6 nu_dot = Vector6::Zero();
    VehicleState state;  // RK4: rk4_step's result; ODE: read back after dWorldStep
    Wrench wrench;       // ODE: what the body is handed
  } next;
  // ODE's body as it was before dWorldStep, put back if the step fails.
  struct OdeBody {
    dVector3 position;
    dQuaternion attitude;
    dVector3 linear_velocity;
    dVector3 angular_velocity;
  } before;

  Vehicle(const std::string& n, const VehicleParams& p, const VehicleState& s)
      : name(n), model(p), rigid_body(rigid_body_at_cg(p)), actuators(p), state(s) {}
};

World::World(const WorldConfig& config)
    : config_((check_config(config), config)),
      environment_(config.environment, stream_seed(config.seed, "current")) {
  if (config_.integrator == Integrator::kOde)
    ode_ = std::make_unique<Ode>(config_);
}

World::~World() {
  // After an ODE error unwound out of a call, ODE's own bookkeeping may be
  // left half-done and its teardown assert: caught here, a destructor must
  // not throw (that would be std::terminate, the abort this avoids).
  try {
    for (auto& v : vehicles_) {
      if (v->body)
        dBodyDestroy(v->body);
    }
  } catch (const OdeError&) {
  }
}

VehicleId World::add_vehicle(const std::string& name, const VehicleParams& params,
                             const VehicleState& initial) {
  if (tick_ != 0)
    throw std::logic_error("world: vehicles are added before the first step");
  if (!initial.position.allFinite() || !initial.attitude.coeffs().allFinite() ||
      !initial.nu.allFinite() || initial.attitude.norm() < 1e-9) {
    throw std::invalid_argument("world: initial state of '" + name + "' is not finite");
  }
  ValidationContext step;  // the linear damping is checked against this world's step
  step.tick_period_ns = std::llround(config_.step * 1e9);
  validate_vehicle_params(params, "vehicle '" + name + "'", step);  // throws VehicleFileError
  auto v = std::make_unique<Vehicle>(name, params, initial);
  v->state.attitude.normalize();
  if (ode_) {
    try {
      add_body(*v, params);
    } catch (const OdeError& e) {
      try {  // ODE may assert again, tearing down what it refused
        if (v->hull)
          dGeomDestroy(v->hull);
        if (v->body)
          dBodyDestroy(v->body);
      } catch (const OdeError&) {
      }
      throw std::invalid_argument("world: vehicle '" + name + "': " + e.what());
    }
  }
  vehicles_.push_back(std::move(v));
  return static_cast<VehicleId>(vehicles_.size() - 1);
}

void World::add_body(Vehicle& vehicle, const VehicleParams& params) {
  Vehicle* v = &vehicle;
  const RigidBodyAtCg& rb = v->rigid_body;
  v->body = dBodyCreate(ode_->world);
  dMass m;
  dMassSetParameters(&m, rb.mass, 0, 0, 0, rb.inertia_cg(0, 0), rb.inertia_cg(1, 1),
                     rb.inertia_cg(2, 2), rb.inertia_cg(0, 1), rb.inertia_cg(0, 2),
                     rb.inertia_cg(1, 2));
  // The validation above already asks for what ODE does (mass > 0, inertia
  // positive definite); ODE's own check, with its own arithmetic, is the
  // judge of what it will take, and an assertion it raises is an error here.
  if (!dMassCheck(&m))
    throw OdeError(0, "ODE's dMassCheck refuses the mass and inertia about the CG");
  dBodySetMass(v->body, &m);
  dBodySetGyroscopicMode(v->body, 0);  // ω × Iω is in the model (ode_coupling.hpp)
  dBodySetAutoDisableFlag(v->body, 0);
  const CgState cg = cg_state_of(rb, v->state);
  dBodySetPosition(v->body, cg.position.x(), cg.position.y(), cg.position.z());
  const dQuaternion q = {cg.attitude.w(), cg.attitude.x(), cg.attitude.y(), cg.attitude.z()};
  dBodySetQuaternion(v->body, q);
  dBodySetLinearVel(v->body, cg.velocity_world.x(), cg.velocity_world.y(), cg.velocity_world.z());
  dBodySetAngularVel(v->body, cg.omega_world.x(), cg.omega_world.y(), cg.omega_world.z());
  if (ode_->space) {
    // The hull: a capsule of the vehicle's length and diameter along body x,
    // centred on the CB (the body origin is the CG, r_g away).
    const double radius = params.hull.diameter / 2;
    v->hull = dCreateCapsule(ode_->space, radius, std::max(params.hull.length - 2 * radius, 0.0));
    dGeomSetBody(v->hull, v->body);
    dMatrix3 along_x;
    dRFromAxisAndAngle(along_x, 0, 1, 0, M_PI / 2);  // capsule axis z → body x
    dGeomSetOffsetRotation(v->hull, along_x);
    dGeomSetOffsetPosition(v->hull, -rb.r_g.x(), -rb.r_g.y(), -rb.r_g.z());
  }
}

World::Vehicle& World::vehicle(VehicleId id) {
  if (id < 0 || id >= vehicle_count())
    throw std::out_of_range("world: no such vehicle");
  return *vehicles_[static_cast<std::size_t>(id)];
}

const World::Vehicle& World::vehicle(VehicleId id) const {
  if (id < 0 || id >= vehicle_count())
    throw std::out_of_range("world: no such vehicle");
  return *vehicles_[static_cast<std::size_t>(id)];
}

void World::set_command(VehicleId id, const ActuatorCommand& command) {
  vehicle(id).actuators.set_command(command);
}

void World::set_actuator_state(VehicleId id, const ActuatorState& s) {
  vehicle(id).actuators.set_state(s);
}

void World::set_actuator_health(VehicleId id, const ActuatorHealth& health) {
  vehicle(id).actuators.set_health(health);
}

void World::set_buoyancy_loss(VehicleId id, double newtons) {
  vehicle(id).model.set_buoyancy_loss(newtons);
}

const std::string& World::name(VehicleId id) const {
  return vehicle(id).name;
}
const VehicleState& World::state(VehicleId id) const {
  return vehicle(id).state;
}
const ActuatorState& World::actuator_state(VehicleId id) const {
  return vehicle(id).actuators.state();
}
const ActuatorCommand& World::command(VehicleId id) const {
  return vehicle(id).actuators.command();
}
const HydrodynamicModel& World::model(VehicleId id) const {
  return vehicle(id).model;
}
const Vector6& World::last_acceleration(VehicleId id) const {
  return vehicle(id).nu_dot;
}

void World::near_callback(void* data, void* geom_a, void* geom_b) {
  auto* self = static_cast<World*>(data);
  auto a = static_cast<dGeomID>(geom_a);
  auto b = static_cast<dGeomID>(geom_b);
  const bool a_vehicle = dGeomGetBody(a) != nullptr;
  const bool b_vehicle = dGeomGetBody(b) != nullptr;
  if (a_vehicle && b_vehicle && !self->config_.vehicle_collision)
    return;
  if (a_vehicle != b_vehicle && !self->config_.seabed_collision)
    return;
  if (!self->collision_error_.empty())
    return;
  // An ODE error must not unwind through dSpaceCollide, which would stay
  // locked (and assert at every later change of a geom, teardown included):
  // it is kept and thrown once dSpaceCollide has returned.
  try {
    self->collide_pair(a, b);
  } catch (const OdeError& e) {
    self->collision_error_ = e.what();
  }
}

void World::collide_pair(void* geom_a, void* geom_b) {
  auto a = static_cast<dGeomID>(geom_a);
  auto b = static_cast<dGeomID>(geom_b);
  dContactGeom geoms[kMaxContactsPerPair];
  const int n = dCollide(a, b, kMaxContactsPerPair, geoms, sizeof(dContactGeom));
  for (int i = 0; i < n; ++i) {
    dContact contact{};
    contact.surface.mode = dContactBounce | dContactApprox1;
    contact.surface.mu = 0.5;  // hull on sand or another hull
    contact.surface.bounce = 0.1;
    contact.surface.bounce_vel = 0.05;
    contact.geom = geoms[i];
    dJointID j = dJointCreateContact(ode_->world, ode_->contacts, &contact);
    dJointAttach(j, dGeomGetBody(a), dGeomGetBody(b));
  }
  last_contacts_ += n;
}

void World::collide() {
  last_contacts_ = 0;
  if (!ode_ || !ode_->space)
    return;
  dSpaceCollide(ode_->space, this, [](void* d, dGeomID a, dGeomID b) { near_callback(d, a, b); });
  if (!collision_error_.empty())
    throw OdeError(0, collision_error_);
}

bool World::prepare(Vehicle& v, const Vector3& current) const {
  const double dt = config_.step;
  // Actuators first: the forces of this step see the actuator state at its end
  // (design.md step order). Stepped on a copy, so that the committed state
  // stays as it is until the whole world's step is known to be finite.
  ActuatorDynamics actuators = v.actuators;
  actuators.step(dt);
  v.next.actuators = actuators.state();
  v.next.actuation = actuators.actuation();
  if (!all_finite(v.next.actuators))
    return false;
  v.next.nu_dot = v.model.acceleration(v.state, v.next.actuation, current);
  if (!v.next.nu_dot.allFinite())
    return false;
  if (config_.integrator == Integrator::kRk4) {
    v.next.state = rk4_step(v.model, v.state, v.next.actuation, current, dt);
    return all_finite(v.next.state);
  }
  v.next.wrench = wrench_for_acceleration(v.rigid_body, v.state, v.next.nu_dot);
  if (!v.next.wrench.force_world.allFinite() || !v.next.wrench.torque_world.allFinite())
    return false;
  // The rotation ODE will integrate: ω at the end of its (semi-implicit Euler) step, times dt.
  const Vector3 omega_next = v.state.nu.tail<3>() + dt * v.next.nu_dot.tail<3>();
  const double rotation = (dt * omega_next).norm();
  return std::isfinite(rotation) && rotation <= kMaxRotationPerStep;
}

bool World::step_ode(VehicleId& failing) {
  for (auto& v : vehicles_) {
    const Wrench& w = v->next.wrench;
    dBodySetForce(v->body, w.force_world.x(), w.force_world.y(), w.force_world.z());
    dBodySetTorque(v->body, w.torque_world.x(), w.torque_world.y(), w.torque_world.z());
    Vehicle::OdeBody& b = v->before;
    const dReal* p = dBodyGetPosition(v->body);
    const dReal* q = dBodyGetQuaternion(v->body);
    const dReal* lv = dBodyGetLinearVel(v->body);
    const dReal* av = dBodyGetAngularVel(v->body);
    for (int k = 0; k < 3; ++k) {
      b.position[k] = p[k];
      b.linear_velocity[k] = lv[k];
      b.angular_velocity[k] = av[k];
    }
    for (int k = 0; k < 4; ++k)
      b.attitude[k] = q[k];
  }
  const int contacts_before = last_contacts_;
  // The thread's count (ode_error.hpp), not this world's member of that name.
  const std::uint64_t messages_before = lauv::model::ode_message_count();
  failing = -1;
  try {
    collide();
    dWorldStep(ode_->world, config_.step);
  } catch (const OdeError& e) {
    ode_error_ = e.what();  // allocates, once: the world stops here
    failing = 0;            // ODE does not say which body
  }
  if (ode_->contacts)
    dJointGroupEmpty(ode_->contacts);
  if (lauv::model::ode_message_count() != messages_before) {
    ode_messages_ += lauv::model::ode_message_count() - messages_before;
    std::snprintf(last_ode_message_.data(), last_ode_message_.size(), "%s",
                  lauv::model::last_ode_message());
  }
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    Vehicle& v = *vehicles_[i];
    CgState cg;
    const dReal* p = dBodyGetPosition(v.body);
    const dReal* q = dBodyGetQuaternion(v.body);
    const dReal* lv = dBodyGetLinearVel(v.body);
    const dReal* av = dBodyGetAngularVel(v.body);
    cg.position = {p[0], p[1], p[2]};
    cg.attitude = Quaternion(q[0], q[1], q[2], q[3]);
    cg.velocity_world = {lv[0], lv[1], lv[2]};
    cg.omega_world = {av[0], av[1], av[2]};
    v.next.state = cb_state_of(v.rigid_body, cg);
    // ODE's quaternion is unit after its step; a zero one means its
    // normalisation overflowed.
    const bool ok = all_finite(v.next.state) && cg.attitude.squaredNorm() > 0.5;
    if (failing < 0 && !ok)
      failing = static_cast<VehicleId>(i);
  }
  if (failing < 0)
    return true;
  // Put every body back where it was, so that ODE holds no NaN or infinity.
  for (auto& v : vehicles_) {
    const Vehicle::OdeBody& b = v->before;
    dBodySetPosition(v->body, b.position[0], b.position[1], b.position[2]);
    dBodySetQuaternion(v->body, b.attitude);
    dBodySetLinearVel(v->body, b.linear_velocity[0], b.linear_velocity[1], b.linear_velocity[2]);
    dBodySetAngularVel(v->body, b.angular_velocity[0], b.angular_velocity[1],
                       b.angular_velocity[2]);
  }
  last_contacts_ = contacts_before;
  return false;
}

void World::step() {
  if (failed())
    return;
  // Update, then commit: every vehicle's next actuator state, ν̇ and next state
  // (or ODE wrench) are computed and checked before any of them is committed,
  // so that a failing step leaves the whole world as it was.
  const Vector3 current = environment_.current_ned();
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    if (!prepare(*vehicles_[i], current)) {
      failed_vehicle_ = static_cast<VehicleId>(i);
      return;
    }
  }
  if (config_.integrator == Integrator::kOde) {
    VehicleId failing = -1;
    if (!step_ode(failing)) {
      failed_vehicle_ = failing;
      return;
    }
  }
  for (auto& v : vehicles_) {
    v->actuators.set_state(v->next.actuators);
    v->nu_dot = v->next.nu_dot;
    v->state = v->next.state;
  }
  environment_.step(config_.step);
  ++tick_;
}

}  // namespace lauv::model
