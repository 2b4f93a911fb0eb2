// ridgedem/integrate/simulation.cpp — the central-difference rigid-body integrator (see simulation.hpp).
#include "integrate/simulation.hpp"

#include <algorithm>
#include <iterator>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "integrate/rigid_update_lanes.hpp"

namespace ridgedem::integrate {

constexpr std::size_t kParallelMin = kParallelMinParticles;  // core/particle_owners.hpp

namespace {

/// Unit quaternion of the rotation vector theta (angle |theta| about theta/|theta|): exp(½ theta) in quaternion
/// form. The small-angle branch keeps second-order Taylor terms (relative error < 1e-20 below 1e-4 rad).
Quat rotation_exp(const Vec3& theta) {
  const double a2 = theta.squaredNorm();
  double c, s;
  if (a2 < 1e-8) {
    c = 1.0 - a2 / 8.0;
    s = 0.5 - a2 / 48.0;
  } else {
    const double a = std::sqrt(a2);
    c = std::cos(0.5 * a);
    s = std::sin(0.5 * a) / a;
  }
  return Quat(c, s * theta.x(), s * theta.y(), s * theta.z());
}

/// 1/J of principal moments J: omega_from_l multiplies by it (the step's fixed-point passes would divide three times).
Vec3 inverse_moments(const Vec3& J) { return Vec3(1.0 / J.x(), 1.0 / J.y(), 1.0 / J.z()); }

lanes::V3<double> v3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
lanes::Q4<double> q4(const Quat& q) { return {q.w(), q.x(), q.y(), q.z()}; }
template <class L>
Vec3 vec3(const lanes::V3<L>& v, int j) {
  return Vec3(lanes::lane(v.x, j), lanes::lane(v.y, j), lanes::lane(v.z, j));
}
template <class L>
Quat quat(const lanes::Q4<L>& q, int j) {
  return Quat(lanes::lane(q.w, j), lanes::lane(q.x, j), lanes::lane(q.y, j), lanes::lane(q.z, j));
}

/// omega = R J⁻¹ Rᵀ l for principal moments J (body frame) [rad/s] (rigid_update_lanes.hpp).
Vec3 omega_from_l(const Quat& q, const Vec3& J, const Vec3& l) {
  return vec3(lanes::omega_from_l(q4(q), v3(inverse_moments(J)), v3(l)), 0);
}

/// q / |q| with one division.
Quat unit(const Quat& q) { return quat(lanes::unit(q4(q)), 0); }

/// The free-body update of one body i: v^{n+1/2}, l^{n+1/2}, x^{n+1}, then omega^{n+1/2} and q^{n+1}
/// (rigid_update_lanes.hpp).
void translate_free(ParticleState& s, std::vector<Vec3>& ell, std::size_t i, double dt) {
  s.v[i] += (dt / s.mass[i]) * s.force[i];
  ell[i] += dt * s.torque[i];
  s.x[i] += dt * s.v[i];
}
void rotate_free(ParticleState& s, const std::vector<Vec3>& ell, std::size_t i, double dt, int iters) {
  lanes::V3<double> w = v3(s.omega[i]);
  lanes::Q4<double> q = q4(s.q[i]);
  lanes::rotate_step(w, q, v3(ell[i]), v3(inverse_moments(s.inertia[i])), dt, iters);
  s.omega[i] = vec3(w, 0);
  s.q[i] = quat(q, 0);
}
/// Two free bodies i and j with their rotations in the lanes of one register (the same bits as one at a time).
void update_free_pair(ParticleState& s, std::vector<Vec3>& ell, std::size_t i, std::size_t j, double dt, int iters) {
  translate_free(s, ell, i, dt);
  translate_free(s, ell, j, dt);
  lanes::V3<lanes::Lanes2> w, l, Jinv;
  lanes::Q4<lanes::Lanes2> q;
  const std::size_t body[2] = {i, j};
  for (int t = 0; t < 2; ++t) {
    const std::size_t p = body[t];
    const Vec3 ji = inverse_moments(s.inertia[p]);
    const Vec3* src[3] = {&s.omega[p], &ell[p], &ji};
    lanes::V3<lanes::Lanes2>* dst[3] = {&w, &l, &Jinv};
    for (int a = 0; a < 3; ++a) {
      dst[a]->x[t] = src[a]->x();
      dst[a]->y[t] = src[a]->y();
      dst[a]->z[t] = src[a]->z();
    }
    q.w[t] = s.q[p].w();
    q.x[t] = s.q[p].x();
    q.y[t] = s.q[p].y();
    q.z[t] = s.q[p].z();
  }
  if (!lanes::rotate_step_small(w, q, l, Jinv, dt, iters)) {
    rotate_free(s, ell, i, dt, iters);
    rotate_free(s, ell, j, dt, iters);
    return;
  }
  for (int t = 0; t < 2; ++t) {
    s.omega[body[t]] = vec3(w, t);
    s.q[body[t]] = quat(q, t);
  }
}

/// l = R J Rᵀ omega.
Vec3 l_from_omega(const Quat& q, const Vec3& J, const Vec3& w) {
  const Vec3 wb = q.conjugate() * w;
  return q * Vec3(J.x() * wb.x(), J.y() * wb.y(), J.z() * wb.z());
}

std::string num(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

/// Fixed particles keep their pose bit for bit and have no velocity; other orientations are renormalised
/// (except on a restart, which continues the checkpointed bits).
void prepare_state(ParticleState& s, bool restart) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.motion[i] == Motion::fixed) {
      s.v[i].setZero();
      s.omega[i].setZero();
    } else if (!restart) {
      s.q[i].normalize();
    }
  }
}

/// Buoyancy and drag from environment.water (none when water is disabled), in evaluation order.
std::vector<std::unique_ptr<ForceTerm>> make_hydro_terms(System& sys) {
  std::vector<std::unique_ptr<ForceTerm>> out;
  const auto& water = sys.environment.water;
  if (!water.enabled) return out;
  out.push_back(std::make_unique<hydro::Buoyancy>(sys.shapes.get(), &sys.state, water, -sys.environment.gravity.z()));
  out.push_back(std::make_unique<hydro::Drag>(sys.shapes.get(), water, &sys.exposed_faces));
  return out;
}

/// The particles a controller may set free count as free for the stable-step estimate (motion_controller.hpp).
void free_members(const System& sys, ParticleState& s) {
  if (!sys.controller) return;
  for (const std::int32_t id : sys.controller->members())
    if (s.motion[id] == Motion::kinematic) s.motion[id] = Motion::free;
}

/// The estimate at `s` with the controller's members counted as free (a copy of the state only then).
StableStep estimate_with_members_free(const System& sys, const ParticleState& s,
                                      const std::vector<const ForceTerm*>& terms, StepEstimate method) {
  if (!sys.controller) return estimate_stable_step(s, terms, method);
  ParticleState se = s;
  free_members(sys, se);
  return estimate_stable_step(se, terms, method);
}

/// Steps between the controller's selections at step dt (1 without a controller).
std::int64_t controller_interval(const System& sys, double dt) {
  return sys.controller ? std::max<std::int64_t>(1, sys.controller->interval_steps(dt)) : 1;
}

/// Free particle i's share of ledger(): kinetic energy at the whole step (v^n, l^n from the half-step values and
/// F^n) and gravity potential −m g·x^n (also what a release books).
struct FreeEnergy {
  double kinetic, gravity;
};
FreeEnergy free_particle_energy(const ParticleState& s, const std::vector<Vec3>& ell, std::size_t i, double dt,
                                const Vec3& g) {
  const Vec3 vn = s.v[i] + (0.5 * dt / s.mass[i]) * s.force[i];
  const Vec3 ln = ell[i] + (0.5 * dt) * s.torque[i];
  return {0.5 * s.mass[i] * vn.squaredNorm() + 0.5 * ln.dot(omega_from_l(s.q[i], s.inertia[i], ln)),
          -s.mass[i] * g.dot(s.x[i])};
}

}  // namespace

StableStep initial_stable_step(System& sys, StepEstimate method) {
  ParticleState s = sys.state;  // the estimate sees the state the Simulation will prepare, not this one changed
  prepare_state(s, false);
  free_members(sys, s);
  geometry::PosedShapes& ps = *sys.shapes;
  ps.world.resize(s.size());
  ps.aabb.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) ps.body[s.shape[i]].transform_into(s.pose(i), ps.world[i], &ps.aabb[i]);
  const auto hydro = make_hydro_terms(sys);
  std::vector<const ForceTerm*> terms;
  for (const auto& t : hydro) terms.push_back(t.get());
  for (const auto& t : sys.terms) terms.push_back(t.get());
  return estimate_stable_step(s, terms, method);
}

double choose_step(const StableStep& st, std::optional<double> dt, double dt_safety, bool allow_unstable) {
  if (!dt) {
    if (!std::isfinite(st.dt_crit))
      throw InputError("run.dt", "auto", "nothing in the scene limits the step (no stiffness); give dt in seconds");
    return dt_safety * st.dt_crit;
  }
  if (!(*dt > 0.0) || !std::isfinite(*dt)) throw InputError("run.dt", num(*dt), "must be a positive number of seconds");
  if (*dt > st.dt_crit && !allow_unstable)
    throw InputError("run.dt", num(*dt),
                     "exceeds the estimated stable step dt_crit = " + num(st.dt_crit) + " s (limited by " + st.where +
                         "); use dt <= " + num(st.dt_crit) + ", dt = \"auto\" (= " + num(dt_safety) +
                         " x dt_crit) or run.allow_unstable = true");
  return *dt;
}

Simulation::Simulation(System&& system, const SimulationParams& params)
    : sys_(std::make_unique<System>(std::move(system))), params_(params), guard_(params.guard) {
  init(params, nullptr);
}

Simulation::Simulation(System&& system, const SimulationParams& params, const SimulationCheckpoint& restart)
    : sys_(std::make_unique<System>(std::move(system))), params_(params), guard_(params.guard) {
  init(params, &restart);
}

StableStep Simulation::current_stable_step() const {
  std::vector<const ForceTerm*> terms(order_.begin(), order_.end());
  return estimate_with_members_free(*sys_, sys_->state, terms, params_.step_estimate);
}

void Simulation::init(const SimulationParams& params, const SimulationCheckpoint* restart) {
  System& sys = *sys_;
  ParticleState& s = sys.state;
  const std::size_t n = s.size();

  // Particles a controller set free before the checkpoint (the System is rebuilt with its initial motions).
  if (restart) {
    for (const std::int32_t id : restart->released) {
      if (id < 0 || static_cast<std::size_t>(id) >= n || s.motion[id] != Motion::kinematic)
        throw InputError("checkpoint.released", std::to_string(id), "is not a kinematic particle of the case");
      s.motion[id] = Motion::free;
    }
    released_ = restart->released;
  }

  // Validation of what the scene handed over.
  for (std::size_t i = 0; i < n; ++i) {
    if (s.shape[i] < 0 || static_cast<std::size_t>(s.shape[i]) >= sys.shapes->body.size())
      throw InputError("particle[" + std::to_string(i) + "].shape", std::to_string(s.shape[i]),
                       "no such entry in the shape table");
    if (s.is_free(i) && !(s.mass[i] > 0.0 && (s.inertia[i].array() > 0.0).all()))
      throw InputError("particle[" + std::to_string(i) + "].mass", num(s.mass[i]),
                       "a free body needs a positive mass and positive principal moments");
  }
  if (!sys.exposed_faces.empty() && sys.exposed_faces.size() != n)
    throw InputError("exposed_faces", std::to_string(sys.exposed_faces.size()),
                     "must be empty or hold one mask per particle (" + std::to_string(n) + ")");
  const Vec3 g = sys.environment.gravity;
  const auto& water = sys.environment.water;
  if (water.enabled) {
    if (!(g.z() < 0.0) || std::abs(g.x()) > 1e-12 * g.norm() || std::abs(g.y()) > 1e-12 * g.norm())
      throw InputError("environment.gravity", "(" + num(g.x()) + ", " + num(g.y()) + ", " + num(g.z()) + ")",
                       "must point along -z when water is enabled (the water plane is z = level)");
    if (!(water.rho_w > 0.0)) throw InputError("water.rho_w", num(water.rho_w), "must be positive");
    if (!(water.drag_coefficient >= 0.0))
      throw InputError("water.drag_coefficient", num(water.drag_coefficient), "must be non-negative");
    if (water.drag_interval < 1)
      throw InputError("water.drag_interval", std::to_string(water.drag_interval), "must be >= 1");
  }
  if (params.damping_iterations < 1)
    throw InputError("run.damping_iterations", std::to_string(params.damping_iterations), "must be >= 1");
  if (params.rotation_iterations < 1)
    throw InputError("run.rotation_iterations", std::to_string(params.rotation_iterations), "must be >= 1");

  prepare_state(s, restart != nullptr);
  refresh_owners();
  sys.shapes->prescribed.reset(s, sys.shapes->body);  // whatever posed the shapes before, from this state on
  pose_shapes();

  // Evaluation order: hydro first, then the scene's terms.
  hydro_terms_ = make_hydro_terms(sys);
  buoyancy_ = water.enabled ? static_cast<hydro::Buoyancy*>(hydro_terms_[0].get()) : nullptr;
  drag_ = water.enabled ? static_cast<hydro::Drag*>(hydro_terms_[1].get()) : nullptr;
  order_.clear();
  for (auto& t : hydro_terms_) order_.push_back(t.get());
  for (auto& t : sys.terms) order_.push_back(t.get());

  std::vector<const ForceTerm*> cterms(order_.begin(), order_.end());
  stable_ = estimate_with_members_free(sys, s, cterms, params.step_estimate);

  prev_force_.assign(n, Vec3::Zero());
  prev_torque_.assign(n, Vec3::Zero());
  work_share_.assign(n, 0.0);

  if (restart) {
    if (restart->angular_momentum.size() != n)
      throw InputError("checkpoint.angular_momentum", std::to_string(restart->angular_momentum.size()),
                       "must hold one vector per particle (" + std::to_string(n) + ")");
    time_ = restart->time;
    step_ = restart->step;
    dt_ = restart->dt;
    controller_interval_ = controller_interval(sys, dt_);
    ell_ = restart->angular_momentum;
    work_in_ = restart->work_in;
    midpoint_dissipated_ = restart->midpoint_damping;
    if (drag_) drag_->set_history(restart->drag);
    guard_.set_history(restart->guard_history);
    last_good_.emplace();
    last_good_->state = s;
    last_good_->checkpoint = checkpoint();
    for (auto& t : sys.terms) last_good_->term_histories.push_back(t->save_history());
    return;
  }

  dt_ = choose_step(stable_, params.dt_auto ? std::nullopt : std::optional<double>(params.dt), params.dt_safety,
                    params.allow_unstable);

  controller_interval_ = controller_interval(sys, dt_);
  time_ = 0.0;
  step_ = 0;
  work_in_ = 0.0;
  ell_.assign(n, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i)
    if (s.is_free(i)) ell_[i] = l_from_omega(s.q[i], s.inertia[i], s.omega[i]);

  evaluate_forces();  // F^0 with the given velocities as the lagged ones
  if (!params.initial_velocity_half_step) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!s.is_free(i)) continue;
      s.v[i] -= (0.5 * dt_ / s.mass[i]) * s.force[i];
      ell_[i] -= (0.5 * dt_) * s.torque[i];
      s.omega[i] = omega_from_l(s.q[i], s.inertia[i], ell_[i]);
    }
  }
  if (guard_.params().enabled) run_guard();
}

void Simulation::pose_shapes() {
  // geometry::PosedShapes::update, with a serial path for small systems.
  const ParticleState& s = sys_->state;
  geometry::PosedShapes& ps = *sys_->shapes;
  const std::size_t n = s.size();
  if (ps.world.size() != n) {
    ps.world.resize(n);
    ps.aabb.resize(n);
  }
  if (!ps.prescribed.fits(s)) ps.prescribed.reset(s, ps.body);
  // Prescribed bodies: their boxes from kept rotations, world shapes on demand (geometry/prescribed_poses.hpp).
  for_each_owned(&owners_, n, kParallelMin, [&](std::size_t i) { ps.pose(s, i); });
}

void Simulation::set_owners(const ParticleOwners& owners) {
  if (!owners.fits(sys_->state.size(), omp_get_max_threads()))
    throw Error("Simulation::set_owners: the owners must cover the state for the current thread count");
  owners_ = owners;
}

void Simulation::refresh_owners() {
  // Which thread owns which particles (core/particle_owners.hpp): by motion, so rebuilt when motions change
  // (release) or the team size does. Results never depend on it.
  owners_.assign(sys_->state.motion, omp_get_max_threads());
}

void Simulation::evaluate_forces() {
  ParticleState& s = sys_->state;
  const std::size_t n = s.size();
  const Vec3 g = sys_->environment.gravity;
  for_each_owned(&owners_, n, kParallelMin, [&](std::size_t i) {
    s.force[i] = s.is_free(i) ? Vec3(s.mass[i] * g) : Vec3::Zero();
    s.torque[i].setZero();
  });
  ForceContext ctx{time_, dt_, step_};
  ctx.owners = &owners_;
  for (ForceTerm* t : order_) t->accumulate(ctx, s);
}

void Simulation::step() {
  ParticleState& s = sys_->state;
  const std::size_t n = s.size();
  const double dt = dt_;
  const int iters = params_.rotation_iterations;

  // Each thread its own particles (core/particle_owners.hpp): its free bodies two at a time (update_free_pair;
  // the same bits as one at a time), then its kinematic and fixed ones.
  if (!owners_.fits(n, omp_get_max_threads())) refresh_owners();
  const auto& free_ids = owners_.free_ids();
  const auto& other_ids = owners_.other_ids();
  // The motion is read from the state, not from the owners' lists (they only schedule, and a caller may have
  // changed a motion since they were assigned).
  auto one = [&](std::size_t i) {
    switch (s.motion[i]) {
      case Motion::free:
        // omega^{n+1/2} = R^{n+1/2} J^-1 R^{n+1/2 T} l^{n+1/2}, R^{n+1/2} = exp(dt/2 omega^{n+1/2}) R^n by
        // fixed-point passes from omega^{n-1/2}; each pass gains one order in dt.
        translate_free(s, ell_, i, dt);
        rotate_free(s, ell_, i, dt, iters);
        break;
      case Motion::kinematic:
        prev_force_[i] = s.force[i];
        prev_torque_[i] = s.torque[i];
        s.x[i] += dt * s.v[i];
        // Without spin the orientation is kept as it is, not renormalised every step (which moves its last bits):
        // a translating body then keeps its rotated shape (geometry/prescribed_poses.hpp).
        if (!(s.omega[i].array() == 0.0).all()) s.q[i] = unit(rotation_exp(dt * s.omega[i]) * s.q[i]);
        break;
      case Motion::fixed:
        break;
    }
  };
  auto update = [&](std::size_t f0, std::size_t f1, std::size_t o0, std::size_t o1) {
    std::size_t k = f0;
    for (; k + 1 < f1; k += 2) {
      const std::size_t i = static_cast<std::size_t>(free_ids[k]), j = static_cast<std::size_t>(free_ids[k + 1]);
      if (s.motion[i] == Motion::free && s.motion[j] == Motion::free) {
        update_free_pair(s, ell_, i, j, dt, iters);
      } else {
        one(i);
        one(j);
      }
    }
    if (k < f1) one(static_cast<std::size_t>(free_ids[k]));
    for (k = o0; k < o1; ++k) one(static_cast<std::size_t>(other_ids[k]));
  };
  if (n < kParallelMin || omp_get_max_threads() == 1) {
    update(0, free_ids.size(), 0, other_ids.size());
  } else {
#pragma omp parallel
    {
      const int nt = omp_get_num_threads(), t = omp_get_thread_num();
      if (owners_.fits(n, nt))
        update(owners_.free_runs().begin(t), owners_.free_runs().end(t), owners_.other_runs().begin(t),
               owners_.other_runs().end(t));
      else if (t == 0)
        update(0, free_ids.size(), 0, other_ids.size());
    }
  }
  time_ += dt;
  ++step_;
  pose_shapes();
  evaluate_forces();
  midpoint_damping();

  // Work done by the prescribed bodies over the step: minus the trapezoid of the reaction they receive.
  // Each particle's share by its owner, summed in index order (the same bits as one serial loop).
  for_each_owned(&owners_, n, kParallelMin, [&](std::size_t i) {
    if (s.motion[i] != Motion::kinematic) return;
    work_share_[i] =
        0.5 * dt * ((prev_force_[i] + s.force[i]).dot(s.v[i]) + (prev_torque_[i] + s.torque[i]).dot(s.omega[i]));
  });
  double w_in = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (s.motion[i] == Motion::kinematic) w_in -= work_share_[i];
  work_in_ += w_in;

  if (sys_->controller && step_ % controller_interval_ == 0) {
    release_buf_.clear();
    sys_->controller->select(s, release_buf_);
    if (!release_buf_.empty()) release(release_buf_);
  }

  if (guard_.due(step_)) run_guard();
}

void Simulation::damping_product(const std::vector<Vec3>& du, const std::vector<Vec3>& dw, std::vector<Vec3>& f,
                                 std::vector<Vec3>& m) {
  // f and m are zero on entry (the caller's preceding loop zeroes them: one parallel region less).
  ForceContext ctx{time_, dt_, step_};
  ctx.owners = &owners_;
  for (ForceTerm* t : damped_) t->add_damping_product(ctx, du, dw, f, m);
}

void Simulation::midpoint_damping() {
  // lib/MODEL.md §6.5. F^n holds the damping forces -C v^{n-1/2} at the lagged velocity. The mid-step scheme
  // evaluates them at v^{n-1/2} + u/2, u = v^{n+1/2} - v^{n-1/2}, i.e. solves (M + dt/2 C) u = dt F^n for the free
  // particles (prescribed ones: u = 0) and adds -1/2 C u to every particle's force: the damping at the average of
  // the two half-step velocities, whose explicit limit is 2/omega whatever the damping ratio (the lagged one's is
  // (2/omega)(sqrt(1 + zeta^2) - zeta)). M is the mass and the world inertia at q^n (u's rotational part is an
  // angular-velocity increment). Conjugate gradients preconditioned by M, started from the explicit increment
  // u_0 = dt M^-1 F^n, a fixed number of iterations (params.damping_iterations): the same operations every step,
  // so the same bits for a fixed thread count; dot products are summed in particle order.
  damped_.clear();
  for (ForceTerm* t : order_)
    if (t->midpoint_damping()) damped_.push_back(t);
  if (damped_.empty()) return;
  ParticleState& s = sys_->state;
  const std::size_t n = s.size();
  if (cg_uv_.size() != n) {
    for (auto* v : {&cg_uv_, &cg_uw_, &cg_pv_, &cg_pw_, &cg_rv_, &cg_rw_, &cg_zv_, &cg_zw_, &cg_luf_, &cg_lum_,
                    &cg_lpf_, &cg_lpm_})
      v->assign(n, Vec3::Zero());
    cg_part_.assign(n, 0.0);
  }
  const double dt = dt_, h = 0.5 * dt_;
  // Only the particles the damped terms write to take part (ascending): a particle without a damped beam has
  // L(u) = 0 and its increment enters no product. One term (the beams): its list; more: their union.
  const std::vector<std::int32_t>* ids = &damped_.front()->damping_particles();
  if (damped_.size() > 1) {
    cg_ids_.clear();
    for (const ForceTerm* t : damped_) {
      const auto& l = t->damping_particles();
      cg_scratch_.clear();
      std::set_union(cg_ids_.begin(), cg_ids_.end(), l.begin(), l.end(), std::back_inserter(cg_scratch_));
      cg_ids_.swap(cg_scratch_);
    }
    ids = &cg_ids_;
  }
  const std::size_t m = ids->size();
  const ThreadBlocks* even = nullptr;  // an even split of the list (scheduling only)
  auto each = [&](auto&& f) {
    for_each_owned(even, m, kParallelMin, [&](std::size_t k) { f(static_cast<std::size_t>((*ids)[k])); });
  };
  auto sum_parts = [&]() {
    double acc = 0.0;
    for (std::size_t k = 0; k < m; ++k) acc += cg_part_[static_cast<std::size_t>((*ids)[k])];
    return acc;
  };
  // u_0 = dt M^-1 F^n; zero for prescribed particles. (Every loop below runs over the list.)
  each([&](std::size_t i) {
    if (s.is_free(i)) {
      cg_uv_[i] = (dt / s.mass[i]) * s.force[i];
      cg_uw_[i] = omega_from_l(s.q[i], s.inertia[i], dt * s.torque[i]);
    } else {
      cg_uv_[i].setZero();
      cg_uw_[i].setZero();
    }
    cg_luf_[i].setZero();
    cg_lum_[i].setZero();
  });
  damping_product(cg_uv_, cg_uw_, cg_luf_, cg_lum_);  // L(u) = -C u
  // r_0 = dt F - (M + h C) u_0 = h L(u_0); z = M^-1 r; p = z.
  each([&](std::size_t i) {
    if (s.is_free(i)) {
      cg_rv_[i] = h * cg_luf_[i];
      cg_rw_[i] = h * cg_lum_[i];
      cg_zv_[i] = cg_rv_[i] / s.mass[i];
      cg_zw_[i] = omega_from_l(s.q[i], s.inertia[i], cg_rw_[i]);
      cg_part_[i] = cg_rv_[i].dot(cg_zv_[i]) + cg_rw_[i].dot(cg_zw_[i]);
    } else {
      cg_rv_[i].setZero();
      cg_rw_[i].setZero();
      cg_zv_[i].setZero();
      cg_zw_[i].setZero();
      cg_part_[i] = 0.0;
    }
    cg_pv_[i] = cg_zv_[i];
    cg_pw_[i] = cg_zw_[i];
    cg_lpf_[i].setZero();
    cg_lpm_[i].setZero();
  });
  double rz = sum_parts();
  for (int k = 0; k < params_.damping_iterations && rz > 0.0; ++k) {
    damping_product(cg_pv_, cg_pw_, cg_lpf_, cg_lpm_);
    // A p = M p - h L(p), kept in cg_z (the residual update below reads it before z is overwritten).
    each([&](std::size_t i) {
      if (s.is_free(i)) {
        const Mat3 R = s.q[i].toRotationMatrix();
        const Vec3 Jp = R * s.inertia[i].cwiseProduct(R.transpose() * cg_pw_[i]);
        cg_zv_[i] = s.mass[i] * cg_pv_[i] - h * cg_lpf_[i];
        cg_zw_[i] = Jp - h * cg_lpm_[i];
        cg_part_[i] = cg_pv_[i].dot(cg_zv_[i]) + cg_pw_[i].dot(cg_zw_[i]);
      } else {
        cg_part_[i] = 0.0;
      }
    });
    const double pAp = sum_parts();
    if (!(pAp > 0.0)) break;
    const double alpha = rz / pAp;
    const bool last = k + 1 == params_.damping_iterations;
    each([&](std::size_t i) {
      cg_luf_[i] += alpha * cg_lpf_[i];  // L(u) for every particle: prescribed ones receive the loads too
      cg_lum_[i] += alpha * cg_lpm_[i];
      if (!s.is_free(i)) {
        cg_part_[i] = 0.0;
        return;
      }
      cg_uv_[i] += alpha * cg_pv_[i];
      cg_uw_[i] += alpha * cg_pw_[i];
      if (last) return;
      cg_rv_[i] -= alpha * cg_zv_[i];
      cg_rw_[i] -= alpha * cg_zw_[i];
      cg_zv_[i] = cg_rv_[i] / s.mass[i];
      cg_zw_[i] = omega_from_l(s.q[i], s.inertia[i], cg_rw_[i]);
      cg_part_[i] = cg_rv_[i].dot(cg_zv_[i]) + cg_rw_[i].dot(cg_zw_[i]);
    });
    if (last) break;
    const double rz_new = sum_parts();
    const double beta = rz_new / rz;
    rz = rz_new;
    each([&](std::size_t i) {
      cg_lpf_[i].setZero();
      cg_lpm_[i].setZero();
      if (!s.is_free(i)) return;
      cg_pv_[i] = cg_zv_[i] + beta * cg_pv_[i];
      cg_pw_[i] = cg_zw_[i] + beta * cg_pw_[i];
    });
  }
  // The correction -1/2 C u on every particle, and its work over the step at the whole-step velocities v^n
  // (free: v^{n-1/2} + dt/2 F^n/m with the corrected F^n; prescribed: their own), booked as dissipation.
  each([&](std::size_t i) {
    const Vec3 df = 0.5 * cg_luf_[i], dm = 0.5 * cg_lum_[i];
    s.force[i] += df;
    s.torque[i] += dm;
    switch (s.motion[i]) {
      case Motion::free: {
        const Vec3 vn = s.v[i] + (h / s.mass[i]) * s.force[i];
        const Vec3 wn = omega_from_l(s.q[i], s.inertia[i], ell_[i] + h * s.torque[i]);
        cg_part_[i] = df.dot(vn) + dm.dot(wn);
        break;
      }
      case Motion::kinematic: cg_part_[i] = df.dot(s.v[i]) + dm.dot(s.omega[i]); break;
      default: cg_part_[i] = 0.0;
    }
  });
  midpoint_dissipated_ -= dt * sum_parts();
}

void Simulation::release(const std::vector<std::int32_t>& ids) {
  ParticleState& s = sys_->state;
  const Vec3 g = sys_->environment.gravity;
  double booked = 0.0;
  for (const std::int32_t id : ids) {
    if (id < 0 || static_cast<std::size_t>(id) >= s.size() || s.motion[id] != Motion::kinematic)
      throw Error("Simulation::release: particle " + std::to_string(id) + " is not kinematic");
    if (!(s.mass[id] > 0.0 && (s.inertia[id].array() > 0.0).all()))
      throw Error("Simulation::release: particle " + std::to_string(id) + " has no positive mass and moments");
    s.motion[id] = Motion::free;
    // F^n as a free particle: what acts on free particles only (gravity, buoyancy) was not evaluated.
    s.force[id] += s.mass[id] * g;
    double potential = 0.0;  // buoyancy's, as Buoyancy::add_to_ledger counts it
    if (buoyancy_) {
      const hydro::Buoyancy::Load b = buoyancy_->load(static_cast<std::size_t>(id));
      if (b.wet) {
        s.force[id] += b.force;
        s.torque[id] += b.torque;
        potential = b.potential;
      }
    }
    ell_[id] = l_from_omega(s.q[id], s.inertia[id], s.omega[id]);
    // Its energies at t^n as the ledger will count them from now on (ledger()).
    const FreeEnergy fe = free_particle_energy(s, ell_, id, dt_, g);
    booked += fe.kinetic + fe.gravity + potential;
    released_.push_back(id);
  }
  work_in_ += booked;
  refresh_owners();
  for (ForceTerm* t : order_) t->motion_changed(s);
}

void Simulation::run_until(double t_end) {
  while (time_ < t_end - 0.5 * dt_) step();
}

EnergyLedger Simulation::ledger() const {
  const ParticleState& s = sys_->state;
  EnergyLedger e;
  e.work_in = work_in_;
  const Vec3 g = sys_->environment.gravity;
  double kin = 0.0, pot = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.is_free(i)) continue;
    const FreeEnergy fe = free_particle_energy(s, ell_, i, dt_, g);
    kin += fe.kinetic;
    pot += fe.gravity;
  }
  e.kinetic = kin;
  e.gravity_potential = pot;
  for (const ForceTerm* t : order_) t->add_to_ledger(e);
  e.beam_damping += midpoint_dissipated_;  // the mid-step correction (only beams take part, MODEL.md §6.5)
  return e;
}

Vec3 Simulation::velocity(std::size_t i) const {
  const ParticleState& s = sys_->state;
  switch (s.motion[i]) {
    case Motion::free: return s.v[i] + (0.5 * dt_ / s.mass[i]) * s.force[i];
    case Motion::kinematic: return s.v[i];
    default: return Vec3::Zero();
  }
}

Vec3 Simulation::angular_momentum(std::size_t i) const {
  const ParticleState& s = sys_->state;
  if (!s.is_free(i)) return Vec3::Zero();
  return ell_[i] + (0.5 * dt_) * s.torque[i];
}

Vec3 Simulation::angular_velocity(std::size_t i) const {
  const ParticleState& s = sys_->state;
  switch (s.motion[i]) {
    case Motion::free: return omega_from_l(s.q[i], s.inertia[i], angular_momentum(i));
    case Motion::kinematic: return s.omega[i];
    default: return Vec3::Zero();
  }
}

void Simulation::run_guard() {
  const ParticleState& s = sys_->state;
  guard_.check(s, ledger(), time_, step_, dt_, stable_.dt_crit);
  if (!last_good_) last_good_.emplace();
  last_good_->state = s;  // copy-assignment reuses the snapshot's capacity
  last_good_->checkpoint = checkpoint();
  last_good_->term_histories.resize(sys_->terms.size());
  for (std::size_t k = 0; k < sys_->terms.size(); ++k) last_good_->term_histories[k] = sys_->terms[k]->save_history();
}

void Simulation::check() { run_guard(); }

void Simulation::change_step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw InputError("run.dt", num(dt), "must be a positive number of seconds");
  if (dt == dt_) return;
  ParticleState& s = sys_->state;
  const double shift = 0.5 * (dt_ - dt);  // v^{n-1/2, new} = v^{n-1/2, old} + (dt_old - dt_new)/2 F^n/m
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.is_free(i)) continue;
    s.v[i] += (shift / s.mass[i]) * s.force[i];
    ell_[i] += shift * s.torque[i];
    s.omega[i] = omega_from_l(s.q[i], s.inertia[i], ell_[i]);
  }
  dt_ = dt;
  controller_interval_ = controller_interval(*sys_, dt_);
  if (last_good_) {
    last_good_->state = s;
    last_good_->checkpoint = checkpoint();
    for (std::size_t k = 0; k < sys_->terms.size() && k < last_good_->term_histories.size(); ++k)
      last_good_->term_histories[k] = sys_->terms[k]->save_history();
  }
}

SimulationCheckpoint Simulation::checkpoint() const {
  SimulationCheckpoint c;
  c.time = time_;
  c.step = step_;
  c.dt = dt_;
  c.angular_momentum = ell_;
  c.work_in = work_in_;
  c.midpoint_damping = midpoint_dissipated_;
  if (drag_) c.drag = drag_->history();
  c.guard_history = guard_.history();
  c.released = released_;
  return c;
}

}  // namespace ridgedem::integrate
