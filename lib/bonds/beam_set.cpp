// ridgedem/bonds/beam_set.cpp — the beam ForceTerm (see beam_set.hpp).
#include "bonds/beam_set.hpp"

#include <cstring>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridgedem::bonds {

const char* to_string(FailureMode m) {
  switch (m) {
    case FailureMode::tension: return "tension";
    case FailureMode::shear: return "shear";
    default: return "mixed";
  }
}
const char* to_string(BondEventKind k) { return k == BondEventKind::broken ? "broken" : "softening_onset"; }

namespace {
constexpr std::uint8_t kOnset = 1, kBroken = 2;
/// Below this many beams (particles) a parallel region costs more than it saves (thread wake-up ~ 1-10 us).
constexpr std::int64_t kParallelMin = 512;
FailureMode classify(double tension, double shear) {
  if (tension >= 0.9) return FailureMode::tension;
  if (shear >= 0.9) return FailureMode::shear;
  return FailureMode::mixed;
}
NaturalForces scaled_sum(const NaturalForces& a, const NaturalForces& b, double s) {
  return {s * (a.N + b.N), s * (a.T + b.T), s * (a.M21 + b.M21), s * (a.M22 + b.M22), s * (a.M31 + b.M31),
          s * (a.M32 + b.M32)};
}
/// Both ends prescribed and translating together without rotation (kinematic at the same velocity, or fixed):
/// the beam's deformation cannot change (see accumulate()).
bool frozen_pair(const ParticleState& s, int i, int j) {
  return !s.is_free(i) && !s.is_free(j) && s.v[i] == s.v[j] && (s.omega[i].array() == 0.0).all() &&
         (s.omega[j].array() == 0.0).all();
}
double dot(const NaturalForces& a, const NaturalForces& b) {
  return a.N * b.N + a.T * b.T + a.M21 * b.M21 + a.M22 * b.M22 + a.M31 * b.M31 + a.M32 * b.M32;
}
}  // namespace

BeamSet::BeamSet(std::vector<Beam> beams, const ParticleState& state, const BeamSetOptions& options)
    : beams_(std::move(beams)),
      damping_(damping_registry().create(options.damping, options.damping_params)),
      criterion_(criterion_registry().create(options.criterion, options.criterion_params)),
      softening_(softening_registry().create(options.softening, options.softening_params)),
      n_particles_(state.size()),
      freeze_(options.freeze_prescribed),
      midpoint_(options.midpoint_damping) {
  for (auto& bm : beams_) {
    if (bm.i < 0 || bm.j < 0 || static_cast<std::size_t>(std::max(bm.i, bm.j)) >= n_particles_)
      throw GeometryError("beam set: beam references a particle outside the state");
    damping_->configure(bm, state);
    softening_->configure(bm);
  }
  // Incidence lists (CSR), ascending beam id per particle.
  inc_off_.assign(n_particles_ + 1, 0);
  for (const auto& bm : beams_) {
    ++inc_off_[bm.i + 1];
    ++inc_off_[bm.j + 1];
  }
  for (std::size_t p = 0; p < n_particles_; ++p) inc_off_[p + 1] += inc_off_[p];
  inc_.resize(inc_off_.back());
  std::vector<std::int32_t> fill(inc_off_.begin(), inc_off_.end() - 1);
  for (std::size_t b = 0; b < beams_.size(); ++b) {
    inc_[fill[beams_[b].i]++] = static_cast<std::int32_t>(2 * b);
    inc_[fill[beams_[b].j]++] = static_cast<std::int32_t>(2 * b + 1);
  }
  const std::size_t n = beams_.size();
  loads_.assign(n, EndLoads{});
  stored_.assign(n, 0.0);
  damp_.assign(n, 0.0);
  frac_.assign(n, 0.0);
  flag_.assign(n, 0);
  onset_shares_.assign(n, Vec2::Zero());
  fd_prev_.assign(n, NaturalForces{});
  frozen_.assign(n, 0);
  ends_.resize(n);
  for (std::size_t b = 0; b < n; ++b) ends_[b] = {beams_[b].i, beams_[b].j};
  if (midpoint_) {
    dslot_.resize(n);
    dlive_.assign(n, 0);
    dloads_.assign(n, EndLoads{});
    dtouch_.assign(n_particles_, 0);
    dparticles_.reserve(n_particles_);
  }
  inv_strength_.resize(n);
  for (std::size_t b = 0; b < n; ++b) inv_strength_[b] = Vec2(1.0 / beams_[b].sigma_f, 1.0 / beams_[b].tau_f);
  events_.reserve(64);
}

const ThreadBlocks* BeamSet::beam_pair_blocks(const ParticleState& s, const ParticleOwners* owners) {
  const int threads = omp_get_max_threads();
  const std::uint64_t gen = owners ? owners->generation() : 0;
  if (pair_blocks_.threads() != threads || gen != owners_seen_ || ++calls_since_balance_ >= kRebalanceCalls) {
    owners_seen_ = gen;
    calls_since_balance_ = 0;
    const std::size_t n = beams_.size();
    const auto cost = [&](std::size_t b) {
      const Beam& bm = beams_[b];
      if (bm.state == BondState::broken || (freeze_ && frozen_pair(s, bm.i, bm.j))) return 0.05;
      return 1.0;
    };
    pair_blocks_.balance((n + 1) / 2, threads, 1,
                         [&](std::size_t m) { return cost(2 * m) + (2 * m + 1 < n ? cost(2 * m + 1) : 0.0); });
  }
  return &pair_blocks_;
}

void BeamSet::accumulate(const ForceContext& ctx, ParticleState& s) {
  const std::int64_t n = static_cast<std::int64_t>(beams_.size());
  const FailureCriterion& crit = *criterion_;
  const SofteningLaw& law = *softening_;
  const bool damp_on = damping_on_;
  bool any_event = false;
  // Failure update of beam b from its trial end stresses and elastic energy U0 (MODEL.md §3): sets flag_[b]; returns
  // 2 if the beam broke now (its loads and energy are zeroed, the rest of its evaluation is skipped), else 1 if it
  // raised an event, else 0.
  auto fail = [&](std::int64_t b, double sigma1, double sigma2, double tau, double U0) -> int {
    Beam& bm = beams_[b];
    if (!(bm.sigma_f > 0.0 && bm.tau_f > 0.0)) return 0;
    const Vec2& inv = inv_strength_[b];
    const double sig[2] = {sigma1, sigma2};
    const double s1 = crit.ratio(sigma1 * inv.x(), tau * inv.y());
    const double s2 = crit.ratio(sigma2 * inv.x(), tau * inv.y());
    const int worse = s2 > s1 ? 1 : 0;
    const double sr = std::max(s1, s2);
    if (sr > bm.kappa && sr > 1.0) {
      if (bm.kappa <= 1.0) {
        const ModeShares sh = crit.shares(sig[worse] * inv.x(), tau * inv.y());
        onset_shares_[b] = Vec2(sh.tension, sh.shear);
        flag_[b] |= kOnset;
        bm.state = BondState::softening;
      }
      const double g_old = law.dissipation_integral(bm, bm.kappa);
      bm.kappa = sr;
      bm.D = law.damage(bm, sr);
      frac_[b] += U0 / (sr * sr) * (law.dissipation_integral(bm, sr) - g_old);
      if (bm.D >= 1.0) {
        bm.D = 1.0;
        bm.state = BondState::broken;
        flag_[b] |= kBroken;
        loads_[b] = EndLoads{};
        stored_[b] = 0.0;
        return 2;
      }
    } else if (sr > bm.kappa) {
      bm.kappa = sr;
    }
    return flag_[b] != 0 ? 1 : 0;
  };
  // One beam alone (the scalar kernel).
  auto one = [&](std::int64_t b) -> bool {
    const Beam& bm = beams_[b];
    const int i = bm.i, j = bm.j;
    const BeamKinematics k = beam_kinematics(bm, s.x[i], s.q[i], node2_position(bm, s.x[j]), s.q[j]);
    const NaturalForces fe = elastic_forces(bm, k);
    const double U0 = strain_energy(bm, k);
    const auto st = end_stresses(bm, fe, k.il, crit.with_torsion);
    const int f = fail(b, st[0].sigma, st[1].sigma, st[0].tau, U0);
    if (f == 2) return true;
    const double keep = 1.0 - bm.D;
    NaturalForces fd{};
    if (damp_on) {
      const NaturalForces r = deformation_rates(k, s.v[i], s.omega[i], s.v[j], s.omega[j]);
      fd = damping_forces(bm, r);
      // Leapfrog work of a force applied at step m is dt f^m . (d'^{m-1/2} + d'^{m+1/2})/2; the rates seen now are
      // d'^{n-1/2}, so book the second half of the previous step's work and the first half of this one's.
      const NaturalForces fk = scaled_sum(fd, NaturalForces{}, keep);
      damp_[b] += 0.5 * ctx.dt * (dot(fk, r) + dot(fd_prev_[b], r));
      fd_prev_[b] = fk;
      if (midpoint_) keep_damping_slot(b, v3(k.E.col(0)), v3(k.E.col(1)), v3(k.E.col(2)), k.il, keep);
    } else {
      fd_prev_[b] = NaturalForces{};
    }
    loads_[b] = end_loads(k, scaled_sum(fe, fd, keep));
    stored_[b] = keep * U0;
    return f != 0;
  };
  // Two beams in the two lanes of one register (beam_kernel_lanes.hpp): the same operations as one() per lane, so
  // the same bits; only the failure update runs per beam.
  using lanes::Lanes2;
  auto two = [&](std::int64_t b0) -> bool {
    lanes::KinLanes<Lanes2> k;
    lanes::BeamConst<Lanes2> c;
    lanes::V3<Lanes2> v1, w1, v2, w2;
    lanes::Nat<Lanes2> prev;
    for (int t = 0; t < 2; ++t) {
      const Beam& bm = beams_[b0 + t];
      load_lane(k, t, bm, s.x[bm.i], s.q[bm.i], node2_position(bm, s.x[bm.j]), s.q[bm.j]);
      load_const(c, t, bm);
    }
    lanes::evaluate(k);
    if (k.needs_asin)
      for (int t = 0; t < 2; ++t)
        for (auto [sv, th] : {std::pair{&k.s1, &k.th1}, std::pair{&k.s2, &k.th2}}) {
          set_lane(th->x, t, lanes::local_asin(lane(sv->x, t)));
          set_lane(th->y, t, lanes::local_asin(lane(sv->y, t)));
          set_lane(th->z, t, lanes::local_asin(lane(sv->z, t)));
        }
    const lanes::Nat<Lanes2> fe = lanes::elastic(c, k.th1, k.th2, k.u);
    const Lanes2 U0 = lanes::strain_energy(c, k.th1, k.th2, k.u);
    Lanes2 sg1, sg2, tau;
    lanes::end_stresses(c, fe, k.il, crit.with_torsion, sg1, sg2, tau);
    int f[2];
    Lanes2 keep;
    for (int t = 0; t < 2; ++t) {
      f[t] = fail(b0 + t, sg1[t], sg2[t], tau[t], U0[t]);
      keep[t] = 1.0 - beams_[b0 + t].D;
    }
    lanes::Nat<Lanes2> fd{};
    if (damp_on) {
      for (int t = 0; t < 2; ++t) {
        const Beam& bm = beams_[b0 + t];
        auto put3 = [t](lanes::V3<Lanes2>& d, const Vec3& v) {
          d.x[t] = v.x();
          d.y[t] = v.y();
          d.z[t] = v.z();
        };
        put3(v1, s.v[bm.i]);
        put3(w1, s.omega[bm.i]);
        put3(v2, s.v[bm.j]);
        put3(w2, s.omega[bm.j]);
        const NaturalForces& p = fd_prev_[b0 + t];
        prev.N[t] = p.N;
        prev.T[t] = p.T;
        prev.M21[t] = p.M21;
        prev.M22[t] = p.M22;
        prev.M31[t] = p.M31;
        prev.M32[t] = p.M32;
      }
      const lanes::Nat<Lanes2> r = lanes::rates(k.e1, k.e2, k.e3, k.il, v1, w1, v2, w2);
      fd = lanes::damping(c, r);
      const lanes::Nat<Lanes2> fk = lanes::scaled_sum(fd, lanes::Nat<Lanes2>{}, keep);
      const Lanes2 work = 0.5 * ctx.dt * (lanes::dot(fk, r) + lanes::dot(prev, r));
      for (int t = 0; t < 2; ++t) {
        if (f[t] == 2) continue;
        damp_[b0 + t] += work[t];
        fd_prev_[b0 + t] = natural_forces(fk, t);
        if (midpoint_)
          keep_damping_slot(b0 + t, v3(vec3(k.e1, t)), v3(vec3(k.e2, t)), v3(vec3(k.e3, t)), k.il[t], keep[t]);
      }
    } else {
      for (int t = 0; t < 2; ++t)
        if (f[t] != 2) fd_prev_[b0 + t] = NaturalForces{};
    }
    lanes::V3<Lanes2> f1, m1, f2, m2;
    lanes::end_loads(k.e1, k.e2, k.e3, k.il, lanes::scaled_sum(fe, fd, keep), f1, m1, f2, m2);
    const Lanes2 stored = keep * U0;
    for (int t = 0; t < 2; ++t) {
      if (f[t] == 2) continue;
      EndLoads& L = loads_[b0 + t];
      L.f1 = vec3(f1, t);
      L.m1 = vec3(m1, t);
      L.f2 = vec3(f2, t);
      L.m2 = vec3(m2, t);
      stored_[b0 + t] = stored[t];
    }
    return f[0] != 0 || f[1] != 0;
  };

  const std::int64_t npairs = (n + 1) / 2;
  // One event flag per thread, a cache line apart, or-ed after the loop (for_each_owned has no reduction clause).
  thread_event_.assign(static_cast<std::size_t>(omp_get_max_threads()) * kFlagStride, 0);
  const std::size_t pairs_min = static_cast<std::size_t>(kParallelMin + 1) / 2;
  // The blocks weighted by live beams (beam_pair_blocks) are where the cuts start when the owners change; from
  // there they follow measured time (core/adaptive_split.hpp: a live beam near failure or in the rubble's
  // lines costs more than one of the flat sheet's). Scheduling only.
  const ThreadBlocks& weighted = *beam_pair_blocks(s, ctx.owners);
  for_each_adaptive(weighted, owners_seen_, 1, pair_split_, static_cast<std::size_t>(npairs), pairs_min,
                    [&](std::size_t mm) {
    const std::int64_t m = static_cast<std::int64_t>(mm);
    const std::int64_t b0 = 2 * m, b1 = std::min(b0 + 1, n - 1);
    flag_[b0] = 0;
    flag_[b1] = 0;
    if (midpoint_) {
      dlive_[b0] = 0;  // set again by one() / two() where the beam's damping is evaluated
      dlive_[b1] = 0;
    }
    // A beam is evaluated unless broken or frozen. Frozen: both ends prescribed, translating together, so the
    // deformation does not change, the beam's forces are internal to a prescribed body (reactions no free particle
    // feels) and are not evaluated; its stored energy stays what it was (file comment of beam_set.hpp).
    // The frozen test reads the compact ends_ (not the beam, ~0.4 kB), and a beam still frozen since its slots were
    // zeroed is not written again (frozen_): a floe's far field is most of its beams.
    auto live = [&](std::int64_t b) {
      if (freeze_) {
        const auto& e = ends_[b];
        if (frozen_pair(s, e[0], e[1])) {
          if (!frozen_[b]) {
            loads_[b] = EndLoads{};
            fd_prev_[b] = NaturalForces{};
            frozen_[b] = 1;
          }
          return false;
        }
        if (frozen_[b]) frozen_[b] = 0;
      }
      return beams_[b].state != BondState::broken;
    };
    const bool live0 = live(b0);
    const bool live1 = b1 != b0 && live(b1);
    bool e = false;
    if (live0 && live1) {
      e = two(b0);
    } else {
      if (live0) e = one(b0);
      if (live1) e = one(b1) || e;
    }
    if (e) thread_event_[static_cast<std::size_t>(omp_get_thread_num()) * kFlagStride] = 1;
  });

  // Deterministic gather: each particle sums its beams in ascending beam order.
  const std::int64_t np = static_cast<std::int64_t>(n_particles_);
  const bool mid = midpoint_ && damp_on;
  for_each_owned(ctx.owners, static_cast<std::size_t>(np), static_cast<std::size_t>(kParallelMin), [&](std::size_t p) {
    Vec3 f = Vec3::Zero(), m = Vec3::Zero();
    std::uint8_t touch = 0;
    gather_ends(loads_, static_cast<std::int32_t>(p), [&](std::int32_t b) {
      if (frozen_[b]) return true;  // zero loads (a frozen beam)
      if (mid) touch |= dlive_[b];
      return false;
    }, f, m);
    s.force[p] += f;
    s.torque[p] += m;
    if (mid) dtouch_[p] = touch;
  });
  if (mid) {  // the particles the damping product writes to, ascending (add_damping_product, damping_particles)
    dparticles_.clear();
    for (std::int64_t p = 0; p < np; ++p)
      if (dtouch_[p]) dparticles_.push_back(static_cast<std::int32_t>(p));
  }

  for (std::size_t t = 0; t < thread_event_.size(); t += kFlagStride) any_event = any_event || thread_event_[t] != 0;
  if (!any_event) return;
  for (std::int64_t b = 0; b < n; ++b) {
    if (!flag_[b]) continue;
    const Beam& bm = beams_[b];
    BondEvent ev;
    ev.time = ctx.time;
    ev.step = ctx.step;
    ev.beam = static_cast<std::int32_t>(b);
    ev.i = bm.i;
    ev.j = bm.j;
    ev.tension_share = onset_shares_[b].x();
    ev.shear_share = onset_shares_[b].y();
    ev.mode = classify(ev.tension_share, ev.shear_share);
    ev.position = s.x[bm.i] + s.q[bm.i] * bm.face_body;
    if (flag_[b] & kOnset) {
      ev.kind = BondEventKind::softening_onset;
      events_.push_back(ev);
    }
    if (flag_[b] & kBroken) {
      ev.kind = BondEventKind::broken;
      events_.push_back(ev);
    }
  }
}

void BeamSet::keep_damping_slot(std::int64_t b, const lanes::V3<double>& e1, const lanes::V3<double>& e2,
                                const lanes::V3<double>& e3, double il, double keep) {
  const Beam& bm = beams_[b];
  DampingSlot& d = dslot_[b];
  d.e1 = e1;
  d.e2 = e2;
  d.e3 = e3;
  d.il = il;
  const double c[6] = {bm.beta[0] * bm.k_ax, bm.beta[1] * bm.k_t,  bm.beta[2] * bm.k2_d,
                       bm.beta[2] * bm.k2_o, bm.beta[3] * bm.k3_d, bm.beta[3] * bm.k3_o};
  for (int g = 0; g < 6; ++g) d.c[g] = keep * c[g];
  dlive_[b] = 1;
}

void BeamSet::add_damping_product(const ForceContext& ctx, const std::vector<Vec3>& du, const std::vector<Vec3>& dw,
                                  std::vector<Vec3>& f, std::vector<Vec3>& m) {
  if (!midpoint_) return;
  const std::int64_t n = static_cast<std::int64_t>(beams_.size());
  // The damping loads of one beam for the velocity field (du, dw), in the triad of the last evaluation: the rates
  // of lanes::rates, lanes::damping's forces with (1 - D) beta_g K_g taken from the slot, lanes::end_loads.
  auto product = [&](std::int64_t b) {
    const DampingSlot& d = dslot_[b];
    const auto& e = ends_[b];
    const lanes::Nat<double> r =
        lanes::rates(d.e1, d.e2, d.e3, d.il, v3(du[e[0]]), v3(dw[e[0]]), v3(du[e[1]]), v3(dw[e[1]]));
    const double* c = d.c;
    const lanes::Nat<double> fd{c[0] * r.N,
                                c[1] * r.T,
                                c[2] * r.M21 + c[3] * r.M22,
                                c[3] * r.M21 + c[2] * r.M22,
                                c[4] * r.M31 + c[5] * r.M32,
                                c[5] * r.M31 + c[4] * r.M32};
    lanes::V3<double> f1, m1, f2, m2;
    lanes::end_loads(d.e1, d.e2, d.e3, d.il, fd, f1, m1, f2, m2);
    EndLoads& L = dloads_[b];
    L.f1 = vec3(f1, 0);
    L.m1 = vec3(m1, 0);
    L.f2 = vec3(f2, 0);
    L.m2 = vec3(m2, 0);
  };
  const std::int64_t npairs = (n + 1) / 2;
  const std::size_t pairs_min = static_cast<std::size_t>(kParallelMin + 1) / 2;
  // The cuts of the last accumulate() (not moved here: scheduling only).
  const ThreadBlocks* blocks = pair_split_.runs().threads() == omp_get_max_threads() &&
                                       pair_split_.runs().size() == static_cast<std::size_t>(npairs)
                                   ? &pair_split_.runs()
                                   : (pair_blocks_.threads() == omp_get_max_threads() ? &pair_blocks_ : nullptr);
  for_each_owned(blocks, static_cast<std::size_t>(npairs), pairs_min, [&](std::size_t mm) {
    const std::int64_t b0 = 2 * static_cast<std::int64_t>(mm), b1 = std::min(b0 + 1, n - 1);
    if (dlive_[b0]) product(b0);
    if (b1 != b0 && dlive_[b1]) product(b1);
  });
  // Gathered over the particles with a damping slot only (dparticles_; an even split: scheduling only).
  const ThreadBlocks* none = nullptr;
  for_each_owned(none, dparticles_.size(), static_cast<std::size_t>(kParallelMin), [&](std::size_t k) {
    const std::int32_t p = dparticles_[k];
    Vec3 fs = Vec3::Zero(), ms = Vec3::Zero();
    gather_ends(dloads_, p, [&](std::int32_t b) { return !dlive_[b]; }, fs, ms);
    f[p] += fs;
    m[p] += ms;
  });
}

double BeamSet::elastic_energy() const {
  double e = 0.0;
  for (double v : stored_) e += v;
  return e;
}
double BeamSet::damping_energy() const {
  double e = 0.0;
  for (double v : damp_) e += v;
  return e;
}
double BeamSet::fracture_energy() const {
  double e = 0.0;
  for (double v : frac_) e += v;
  return e;
}

void BeamSet::add_to_ledger(EnergyLedger& ledger) const {
  ledger.beam_elastic += elastic_energy();
  ledger.beam_damping += damping_energy();
  ledger.fracture += fracture_energy();
}

StabilityHint BeamSet::stability(const ParticleState& s) const {
  // Two estimates, the more restrictive wins:
  // (1) the worst two-particle mode of a single beam (axial, torsion, two bending pairs) with its own damping ratio;
  // (2) a LATTICE BOUND. With M' = diag(m, m, m, I_min, I_min, I_min) per particle (I_min = smallest principal
  //     moment, so M' <= M and the eigenvalues of M'^-1 K bound those of M^-1 K from above) and
  //     K = Σ_b K_b with every K_b positive semi-definite on its two particles,
  //       x^T M'^-1/2 K M'^-1/2 x <= Σ_b λ_b (|x_i|² + |x_j|²) <= (max_p Σ_{b∋p} λ_b) |x|²,
  //     λ_b = λ_max of beam b's mass-scaled 12×12 local stiffness (rotation invariant since M' is isotropic per
  //     particle). So ω_max² <= max_p Σ_{b∋p} λ_b. A lattice mode is up to ~√(beams per particle) faster than the
  //     worst single pair, which (1) alone misses (measured: the pair estimate exceeded the true limit of a
  //     tessellated floe by 1.6–1.9×, verification/floe/test_floe_stable_step.cpp). The damping ratio at that
  //     frequency: the damping matrix C = Σ_b β_b K_b (axial-group β of each beam: the fastest lattice modes are
  //     axial-dominated) obeys the same bound, c = λ_max(M'^-1 C) <= max_p Σ_{b∋p} β_b λ_b, and ζ = c / (2 ω)
  //     at the bounding ω (the largest β at the particle times ω/2 instead gave 4× too small a step against the
  //     measured limit). Not rigorous for the damped limit (c and ω may belong to different modes): the floe
  //     rung checks it against the measured limit.
  // With mid-step damping (BeamSetOptions::midpoint_damping) the damping does not shorten the step: ζ = 0.
  static const char* group[4] = {"axial", "torsion", "bending about e2", "bending about e3"};
  const bool lagged_damping = damping_on_ && !midpoint_;
  StabilityHint best;
  double best_dt = std::numeric_limits<double>::infinity();
  std::vector<double> lam_sum(s.size(), 0.0), beta_max(s.size(), 0.0);
  for (std::size_t b = 0; b < beams_.size(); ++b) {
    const Beam& bm = beams_[b];
    if (bm.state == BondState::broken) continue;
    const auto modes = beam_modes(bm, s);
    for (int g = 0; g < 4; ++g) {
      const double zeta = lagged_damping ? modes[g].zeta : 0.0;
      const double dt = damped_step_limit(modes[g].omega, zeta);
      if (dt < best_dt) {
        best_dt = dt;
        best.omega = modes[g].omega;
        best.zeta = zeta;
        best.where = "beam " + std::to_string(b) + " " + group[g];
      }
    }
    const Eigen::Matrix<double, 12, 12> K = (1.0 - bm.D) * local_stiffness(bm);
    Eigen::Matrix<double, 12, 1> w;
    const int id[2] = {bm.i, bm.j};
    for (int a = 0; a < 2; ++a) {
      const int p = id[a];
      const bool free = s.is_free(p);
      const double wm = free ? 1.0 / std::sqrt(s.mass[p]) : 0.0;
      const double wi = free ? 1.0 / std::sqrt(s.inertia[p].minCoeff()) : 0.0;
      for (int d = 0; d < 3; ++d) {
        w(6 * a + d) = wm;
        w(6 * a + 3 + d) = wi;
      }
    }
    const Eigen::Matrix<double, 12, 12> A = w.asDiagonal() * K * w.asDiagonal();
    const double lam = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>>(A, Eigen::EigenvaluesOnly)
                           .eigenvalues()
                           .maxCoeff();
    const double beta = lagged_damping ? bm.beta[0] : 0.0;  // axial group: the fastest lattice modes are axial
    for (int p : id) {
      lam_sum[p] += std::max(lam, 0.0);
      beta_max[p] += beta * std::max(lam, 0.0);  // Σ β_b λ_b: the same bound for the damping matrix Σ β_b K_b
    }
  }
  for (std::size_t p = 0; p < s.size(); ++p) {
    if (!(lam_sum[p] > 0.0)) continue;
    const double omega = std::sqrt(lam_sum[p]);
    const double zeta = 0.5 * beta_max[p] / omega;  // c / (2 ω) with c <= Σ β_b λ_b
    const double dt = damped_step_limit(omega, zeta);
    if (dt < best_dt) {
      best_dt = dt;
      best.omega = omega;
      best.zeta = zeta;
      best.where = "beam lattice at particle " + std::to_string(p);
    }
  }
  best.covered = true;  // every beam mode is in add_linearisation()
  return best;
}

void BeamSet::add_linearisation(const ParticleState& s, Linearisation& out) const {
  // Mode group of each local dof (u1, w1, u2, w2; components along e1, e2, e3): 0 axial (u_1), 1 torsion (w_1),
  // 2 bending about e2 (u_3, w_2), 3 bending about e3 (u_2, w_3); local_stiffness() couples only dofs of one group,
  // so the damping matrix is C_ab = beta_g(a) K_ab (damping_forces(): beta_g K_g per group).
  static constexpr int group[12] = {0, 3, 2, 1, 2, 3, 0, 3, 2, 1, 2, 3};
  const std::size_t first = out.blocks.size();
  std::size_t n_live = 0;
  for (const Beam& bm : beams_) n_live += bm.state != BondState::broken;
  out.blocks.resize(first + n_live);
  std::size_t k = first;
  for (const Beam& bm : beams_) {
    if (bm.state == BondState::broken) continue;
    const BeamKinematics kin = beam_kinematics(bm, s.x[bm.i], s.q[bm.i], node2_position(bm, s.x[bm.j]), s.q[bm.j]);
    const double keep = 1.0 - bm.D;
    const Eigen::Matrix<double, 12, 12> Kl = keep * local_stiffness(bm);
    Eigen::Matrix<double, 12, 12> Cl = Eigen::Matrix<double, 12, 12>::Zero();
    // Mid-step damping (BeamSetOptions::midpoint_damping) does not limit the explicit step: its C is left out.
    if (damping_on_ && !midpoint_)
      for (int a = 0; a < 12; ++a) Cl.row(a) = bm.beta[group[a]] * Kl.row(a);
    Eigen::Matrix<double, 12, 12> T = Eigen::Matrix<double, 12, 12>::Zero();  // local -> world
    for (int d = 0; d < 4; ++d) T.block<3, 3>(3 * d, 3 * d) = kin.E;
    Linearisation::Block& b = out.blocks[k++];
    b.i = bm.i;
    b.j = bm.j;
    b.K = T * Kl * T.transpose();
    b.C = T * Cl * T.transpose();
  }
}

bool BeamSet::excludes_contact(std::int32_t i, std::int32_t j) const {
  if (i < 0 || j < 0 || static_cast<std::size_t>(std::max(i, j)) >= n_particles_) return false;
  for (auto e = incidence_begin(i); e != incidence_end(i); ++e) {
    const Beam& bm = beams_[*e >> 1];
    const std::int32_t other = (*e & 1) ? bm.i : bm.j;
    if (other == j && bm.state == BondState::intact) return true;
  }
  return false;
}

}  // namespace ridgedem::bonds

// ---------------------------------------------------------------------------------------------------------
// Checkpoint history: a flat little-endian-host byte image (same build and machine kind restart).
namespace ridgedem::bonds {
namespace {
template <class T>
void put(std::vector<std::uint8_t>& b, const T& v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  b.insert(b.end(), p, p + sizeof(T));
}
template <class T>
void put_vec(std::vector<std::uint8_t>& b, const std::vector<T>& v) {
  put(b, static_cast<std::uint64_t>(v.size()));
  const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
  b.insert(b.end(), p, p + sizeof(T) * v.size());
}
struct Reader {
  const std::vector<std::uint8_t>& b;
  std::size_t pos = 0;
  template <class T>
  T get() {
    if (pos + sizeof(T) > b.size()) throw Error("beams: checkpoint history is truncated");
    T v;
    std::memcpy(&v, b.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  template <class T>
  void get_vec(std::vector<T>& v) {
    const auto n = get<std::uint64_t>();
    if (pos + sizeof(T) * n > b.size()) throw Error("beams: checkpoint history is truncated");
    v.resize(n);
    std::memcpy(v.data(), b.data() + pos, sizeof(T) * n);
    pos += sizeof(T) * n;
  }
};
}  // namespace

// Layout: column by column, every double column first and each a multiple of 8 bytes long, so the blob is a
// sequence of aligned 8-byte words that the checkpoint's byte shuffle and deflate compress well; the per-beam
// states and the damping flag (single bytes) come last.
std::vector<std::uint8_t> BeamSet::save_history() const {
  std::vector<std::uint8_t> b;
  const std::size_t n = beams_.size();
  put(b, static_cast<std::uint64_t>(n));
  for (const Beam& bm : beams_) put(b, bm.kappa);
  for (const Beam& bm : beams_) put(b, bm.D);
  put_vec(b, damp_);
  put_vec(b, frac_);
  put_vec(b, onset_shares_);
  put_vec(b, events_);
  for (const Beam& bm : beams_) put(b, static_cast<std::uint8_t>(bm.state));
  put(b, static_cast<std::uint8_t>(damping_on_));
  put_vec(b, stored_);  // a frozen beam's stored energy is not a function of the state (accumulate())
  return b;
}

void BeamSet::restore_history(const std::vector<std::uint8_t>& blob) {
  Reader r{blob};
  const auto n = r.get<std::uint64_t>();
  if (n != beams_.size())
    throw Error("beams: checkpoint holds " + std::to_string(n) + " beams, the case " + std::to_string(beams_.size()));
  for (Beam& bm : beams_) bm.kappa = r.get<double>();
  for (Beam& bm : beams_) bm.D = r.get<double>();
  r.get_vec(damp_);
  r.get_vec(frac_);
  r.get_vec(onset_shares_);
  r.get_vec(events_);
  for (Beam& bm : beams_) bm.state = static_cast<BondState>(r.get<std::uint8_t>());
  damping_on_ = r.get<std::uint8_t>() != 0;
  stored_restored_ = r.pos != blob.size();  // absent in checkpoints of builds before the frozen beams
  if (stored_restored_) r.get_vec(stored_);
  if (r.pos != blob.size()) throw Error("beams: checkpoint history has trailing bytes");
}

// The same expressions, in the same order, as accumulate() evaluated at this state (after its failure update, whose
// result D and state are restored): stored = (1 − D) U0 and the previous damping forces fk = (1 − D) f_d(rates).
// A beam that broke keeps neither (accumulate skips it from then on).
void BeamSet::restored(const ParticleState& s) {
  const std::int64_t n = static_cast<std::int64_t>(beams_.size());
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
  for (std::int64_t b = 0; b < n; ++b) {
    const Beam& bm = beams_[b];
    if (!stored_restored_) stored_[b] = 0.0;
    fd_prev_[b] = NaturalForces{};
    if (bm.state == BondState::broken) continue;
    const int i = bm.i, j = bm.j;
    if (freeze_ && frozen_pair(s, i, j)) continue;
    const BeamKinematics k = beam_kinematics(bm, s.x[i], s.q[i], node2_position(bm, s.x[j]), s.q[j]);
    const double keep = 1.0 - bm.D;
    if (damping_on_) {
      const NaturalForces r = deformation_rates(k, s.v[i], s.omega[i], s.v[j], s.omega[j]);
      fd_prev_[b] = scaled_sum(damping_forces(bm, r), NaturalForces{}, keep);
    }
    if (!stored_restored_) stored_[b] = keep * strain_energy(bm, k);
  }
}

}  // namespace ridgedem::bonds
