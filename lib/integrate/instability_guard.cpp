// ridgedem/integrate/instability_guard.cpp — non-finite and energy-growth detection (see instability_guard.hpp).
#include "integrate/instability_guard.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace ridgedem::integrate {

namespace {
bool finite(const Vec3& a) { return std::isfinite(a.x()) && std::isfinite(a.y()) && std::isfinite(a.z()); }
std::string fmt(const Vec3& a) {
  std::ostringstream o;
  o.precision(6);
  o << "(" << a.x() << ", " << a.y() << ", " << a.z() << ")";
  return o.str();
}
}  // namespace

std::int64_t InstabilityGuard::first_non_finite(const ParticleState& s, std::string& what) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!finite(s.x[i])) what = "position";
    else if (!finite(s.q[i].coeffs().head<3>()) || !std::isfinite(s.q[i].w())) what = "orientation";
    else if (!finite(s.v[i])) what = "velocity";
    else if (!finite(s.omega[i])) what = "angular velocity";
    else if (!finite(s.force[i])) what = "force";
    else if (!finite(s.torque[i])) what = "torque";
    else continue;
    return static_cast<std::int64_t>(i);
  }
  return -1;
}

void InstabilityGuard::check(const ParticleState& s, const EnergyLedger& e, double time, std::int64_t step,
                             double dt, double dt_crit) {
  std::ostringstream head;
  head.precision(9);
  head << "instability at t = " << time << " s (step " << step << ", dt = " << dt << " s, estimated stable dt = "
       << dt_crit << " s): ";
  std::string what;
  const std::int64_t bad = first_non_finite(s, what);
  if (bad >= 0) {
    std::ostringstream m;
    m << head.str() << "particle " << bad << " at " << fmt(s.x[bad]) << " has a non-finite " << what;
    throw InstabilityError(m.str());
  }
  const double H = e.stored() + e.dissipated() - e.work_in;
  if (!std::isfinite(H)) {
    // Finite state but overflowing energies: name the fastest particle.
    std::size_t arg = 0;
    double vmax = -1.0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.v[i].norm() > vmax) { vmax = s.v[i].norm(); arg = i; }
    std::ostringstream m;
    m << head.str() << "energy ledger is non-finite; fastest particle " << arg << " at " << fmt(s.x[arg]);
    throw InstabilityError(m.str());
  }
  const double S = std::abs(e.kinetic) + std::abs(e.beam_elastic) + std::abs(e.contact_elastic) +
                   std::abs(e.dissipated()) + std::abs(e.work_in);
  const double U = e.gravity_potential + e.buoyancy_potential;
  // Round-off floor: 1e-9 of the potentials and of the kinetic energy of the prescribed (kinematic) bodies,
  // which is outside the ledger but sets the scale of the round-off that a rigidly moving bonded body leaves in
  // its beams (a kinematic floe alone has H ~ 1e-22 J of such noise and nothing else to compare it with).
  double prescribed_kinetic = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.motion[i] == Motion::kinematic) prescribed_kinetic += 0.5 * s.mass[i] * s.v[i].squaredNorm();
  const double floor =
      1e-9 * (std::abs(e.gravity_potential) + std::abs(e.buoyancy_potential) + prescribed_kinetic) + 1e-300;
  if (!h_.empty()) {
    // With a single earlier record (the first check of a run) its potential spread is taken up to now.
    double h_min = H, s_max = 0.0, u_min = h_.front().potential, u_max = u_min;
    if (h_.size() == 1) {
      u_min = std::min(u_min, U);
      u_max = std::max(u_max, U);
    }
    for (const Record& r : h_) {
      h_min = std::min(h_min, r.H);
      s_max = std::max(s_max, r.S);
      u_min = std::min(u_min, r.potential);
      u_max = std::max(u_max, r.potential);
    }
    const double growth = H - h_min;
    const double S_ref = s_max + (u_max - u_min);
    if (growth > p_.rel_tol * S_ref + floor) {
      // Where: the particle with the largest kinetic energy (the unstable mode is where motion concentrates).
      std::size_t arg = 0;
      double kmax = -1.0;
      for (std::size_t i = 0; i < s.size(); ++i) {
        if (!s.is_free(i)) continue;
        const double k = 0.5 * s.mass[i] * s.v[i].squaredNorm();
        if (k > kmax) { kmax = k; arg = i; }
      }
      std::ostringstream m;
      m.precision(6);
      m << head.str() << "energy grew by " << growth << " J without a source over the last " << h_.size() * p_.interval
        << " steps (allowed " << p_.rel_tol << " x " << S_ref << " J); fastest particle " << arg << " at "
        << fmt(s.x[arg]) << " with |v| = " << s.v[arg].norm() << " m/s";
      throw InstabilityError(m.str());
    }
  }
  h_.push_back(Record{H, S, U});
  while (static_cast<int>(h_.size()) > std::max(1, p_.window)) h_.pop_front();
}

}  // namespace ridgedem::integrate
