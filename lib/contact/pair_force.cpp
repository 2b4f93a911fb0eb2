// ridgedem/contact/pair_force.cpp — see pair_force.hpp for the model.
#include "contact/pair_force.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridgedem::contact {

PairSettings PairSettings::from(const ContactParams& p, const ForceLaw& law) {
  PairSettings s;
  s.law = &law;
  s.a_ref = p.a_ref;
  s.zeta = p.damping_ratio;
  s.sigma_p = p.plastic_limit;
  s.mu = p.friction;
  s.alpha_t = p.tangential_ratio;
  s.exact_torque = (p.torque == "exact");
  return s;
}

namespace {
void reset(ContactRecord& rec) {
  rec.touching = false;
  rec.v_p = 0.0;
  rec.f_t.setZero();
  rec.volume = rec.area = rec.f_rest = rec.f_n = rec.k_n = rec.stored = 0.0;
  rec.w_viscous = rec.w_plastic = rec.w_friction = 0.0;
}
}  // namespace

void evaluate_apart(ContactRecord& rec) { reset(rec); }

void evaluate_pair(const PairSettings& s, const geometry::Overlap& ov, const PairKinematics& kin, double dt,
                   ContactRecord& rec, PairForce& out) {
  out = PairForce{};
  const double V = ov.volume;
  const Vec3& S = ov.area_vector;
  const double a_c = S.norm();
  // Apart, or containment (S = 0: no defined normal; cannot occur for physical overlaps of ~1e-3 volume).
  if (!(V > 0.0) || !(a_c > 0.0)) {
    if (!(V > 0.0)) reset(rec);
    return;
  }
  if (!rec.touching) {
    reset(rec);
    rec.touching = true;
    rec.a_ref = s.a_ref > 0.0 ? s.a_ref : a_c;
  }
  const ForceLaw& law = *s.law;
  const double a_ref = rec.a_ref;
  const Vec3 n = S / a_c;
  const Vec3& xc = ov.centroid;
  const Vec3 ri = xc - kin.x_i, rj = xc - kin.x_j;
  const Vec3 vr = (kin.v_i + kin.w_i.cross(ri)) - (kin.v_j + kin.w_j.cross(rj));
  const double ddot = n.dot(vr);  // = (dV/dt) / A_c, > 0 approaching

  double v_e = std::max(0.0, V - rec.v_p);
  double g = law.pressure(v_e, a_c, a_ref);
  double f_e = g * a_c;
  const double k_n = law.normal_stiffness(v_e, a_c, a_ref);
  const double c_n = 2.0 * s.zeta * std::sqrt(kin.m_eff * k_n);
  const double f_v = c_n * ddot;
  const double f_trial = f_e + f_v;
  const double cap = s.sigma_p > 0.0 ? s.sigma_p * a_c : std::numeric_limits<double>::infinity();

  double f_n;
  if (f_trial > cap) {
    f_n = cap;
    const double target = cap - f_v;
    const double v_e_cap = target > 0.0 ? law.volume_for_force(target, a_c, a_ref) : 0.0;
    const double vp_new = std::clamp(V - v_e_cap, rec.v_p, V);
    const double dvp = vp_new - rec.v_p;
    rec.v_p = vp_new;
    v_e = V - vp_new;
    g = law.pressure(v_e, a_c, a_ref);
    f_e = g * a_c;
    out.d_plastic = g * dvp;
  } else if (f_trial < 0.0) {
    f_n = 0.0;
  } else {
    f_n = f_trial;
  }
  const double f_rest = f_n - f_e;  // viscous (and clamp) part along n, at x_c
  // Work over [t^{n-1}, t^n], travelled at the lagged rate ddot^{n-1/2}: trapezoid of the force at both ends
  // (the ledger is at whole steps; a one-sided booking would leave an O(omega dt) mismatch).
  out.d_viscous = 0.5 * (rec.f_rest + f_rest) * ddot * dt;
  rec.f_rest = f_rest;

  // Tangential spring: carried, rotated onto the current plane, incremented, Coulomb-limited.
  const double k_t = s.alpha_t * k_n;
  Vec3 ft = rec.f_t;
  const double ft_old = ft.norm();
  if (ft_old > 0.0) {
    ft -= n * n.dot(ft);
    const double ft_proj = ft.norm();
    ft = ft_proj > 0.0 ? Vec3(ft * (ft_old / ft_proj)) : Vec3::Zero();
  }
  const Vec3 vt = vr - n * ddot;
  ft -= k_t * dt * vt;
  const double limit = s.mu * f_n;
  const double ft_norm = ft.norm();
  if (ft_norm > limit) {
    if (k_t > 0.0) out.d_friction = (ft_norm - limit) * limit / k_t;
    ft = ft_norm > 0.0 ? Vec3(ft * (limit / ft_norm)) : Vec3::Zero();
  }
  rec.f_t = ft;

  if (f_n == 0.0) {
    g = 0.0;
    out.force_i = ft;
  } else {
    out.force_i = -g * S - f_rest * n + ft;
  }
  const Vec3 f_other = out.force_i + g * S;  // non-elastic part on i, acting at x_c
  if (s.exact_torque) {
    out.torque_i = -g * (ov.moment_a + ri.cross(S)) + ri.cross(f_other);
    out.torque_j = -g * (ov.moment_b - rj.cross(S)) - rj.cross(f_other);
  } else {
    out.torque_i = ri.cross(out.force_i);
    out.torque_j = -rj.cross(out.force_i);
  }
  out.carrying = f_n > 0.0 || ft.squaredNorm() > 0.0;

  rec.volume = V;
  rec.area = a_c;
  rec.f_n = f_n;
  rec.k_n = k_n;
  rec.m_eff = kin.m_eff;
  rec.stored = law.energy(v_e, a_c, a_ref) + (k_t > 0.0 ? 0.5 * ft.squaredNorm() / k_t : 0.0);
  rec.w_viscous += out.d_viscous;
  rec.w_plastic += out.d_plastic;
  rec.w_friction += out.d_friction;
}

}  // namespace ridgedem::contact
