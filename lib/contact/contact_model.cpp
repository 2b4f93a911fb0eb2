// ridgedem/contact/contact_model.cpp — see contact_model.hpp.
#include "contact/contact_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "geometry/overlap.hpp"
#include "contact/apart_certificate.hpp"
#include "contact/periodic_image.hpp"
#include "geometry/separation_gap.hpp"

namespace ridgedem::contact {

void ContactParams::validate() const {
  auto bad = [](const std::string& key, double v, const std::string& why) {
    throw InputError("contact." + key, std::to_string(v), why);
  };
  if (!(k_v > 0.0) || !std::isfinite(k_v)) bad("k_v", k_v, "volumetric stiffness must be positive [N/m^3]");
  if (!(damping_ratio >= 0.0)) bad("damping_ratio", damping_ratio, "must be >= 0");
  if (!(friction >= 0.0)) bad("friction", friction, "must be >= 0");
  if (!(tangential_ratio >= 0.0)) bad("tangential_ratio", tangential_ratio, "must be >= 0");
  if (!(skin >= 0.0)) bad("skin", skin, "must be >= 0 [m]");
  if (!(large_body_factor > 1.0)) bad("large_body_factor", large_body_factor, "must be > 1");
  if (torque != "exact" && torque != "centroid")
    throw InputError("contact.torque", torque, "expected \"exact\" or \"centroid\"");
}

ContactModel::ContactModel(geometry::PosedShapes& shapes, ContactParams params)
    : shapes_(shapes), params_(std::move(params)), broad_(params_.skin, params_.large_body_factor) {
  params_.validate();
  law_ = make_force_law(params_);
  settings_ = PairSettings::from(params_, *law_);
}

void ContactModel::rebuild_gather(std::size_t n) {
  const auto& recs = history_.records();
  gather_start_.assign(n + 1, 0);
  for (const auto& r : recs) {
    ++gather_start_[key_first(r.key) + 1];
    ++gather_start_[key_second(r.key) + 1];
  }
  for (std::size_t p = 0; p < n; ++p) gather_start_[p + 1] += gather_start_[p];
  gather_item_.resize(gather_start_[n]);
  std::vector<std::int32_t> fill(gather_start_.begin(), gather_start_.end() - 1);
  for (std::size_t k = 0; k < recs.size(); ++k) {  // ascending pair index per particle
    gather_item_[fill[key_first(recs[k].key)]++] = static_cast<std::int32_t>(2 * k);
    gather_item_[fill[key_second(recs[k].key)]++] = static_cast<std::int32_t>(2 * k + 1);
  }
}

void ContactModel::rebuild_schedules(const ParticleState& s, const ParticleOwners* owners) {
  const auto& recs = history_.records();
  const int threads = omp_get_max_threads();
  pair_blocks_.balance(recs.size(), threads, 1, [&](std::size_t k) {
    return shapes_.aabb[key_first(recs[k].key)].overlaps(shapes_.aabb[key_second(recs[k].key)]) ? 1.0 : 0.1;
  });
  // The gather's cuts: the integrator's lists (when they fit) weighted by the particle's pair count.
  const std::size_t n = s.size();
  gather_owners_seen_ = owners ? owners->generation() : ~std::uint64_t{0};
  if (owners && owners->fits(n, threads)) {
    const auto weight = [this](const std::vector<std::int32_t>& ids) {
      return [this, list = &ids](std::size_t k) {  // the owners' list, by address (it outlives the balance)
        const std::size_t p = static_cast<std::size_t>((*list)[k]);
        return 1.0 + static_cast<double>(gather_start_[p + 1] - gather_start_[p]);
      };
    };
    gather_free_runs_.balance(owners->free_ids().size(), threads, 2, weight(owners->free_ids()));
    gather_other_runs_.balance(owners->other_ids().size(), threads, 2, weight(owners->other_ids()));
    gather_owners_.assign(s.motion, gather_free_runs_, gather_other_runs_);
  } else {
    gather_owners_ = ParticleOwners{};  // for_each_owned then splits the ids evenly
  }
  // The prescribed ends of the candidate pairs, each once.
  prescribed_in_pairs_.clear();
  for (std::size_t p = 0; p < n; ++p)
    if (!s.is_free(p) && gather_start_[p + 1] > gather_start_[p])
      prescribed_in_pairs_.push_back(static_cast<std::int32_t>(p));
}

void ContactModel::accumulate(const ForceContext& ctx, ParticleState& s) {
  const std::size_t n = s.size();
  auto& recs = history_.records();
  if (broad_.update(s, shapes_, ctx.owners) || gather_start_.size() != n + 1) {
    history_.merge(broad_.pairs());
    rebuild_gather(n);
    rebuild_schedules(s, ctx.owners);
  } else if ((ctx.owners ? ctx.owners->generation() : ~std::uint64_t{0}) != gather_owners_seen_) {
    rebuild_schedules(s, ctx.owners);  // motions or the team changed (a release): new lists, new prescribed set
  }
  results_.resize(recs.size());
  // The narrow phase and the separation gap read world shapes: a fixed or kinematic end's may lag its pose
  // (geometry/prescribed_poses.hpp). Placed here for every prescribed body in a candidate pair (each once, so in
  // parallel): the far-field cells in none of them are never placed.
  for_each_owned(static_cast<const ThreadBlocks*>(nullptr), prescribed_in_pairs_.size(), 256, [&](std::size_t k) {
    shapes_.make_current(s, static_cast<std::size_t>(prescribed_in_pairs_[k]));  // nothing for a current shape
  });
  active_.resize(recs.size());
  // The bodies' travel bounds; restarted from zero (first step, body count or shape changed): old certificates
  // are void.
  const bool skip = params_.skip_apart;
  if (skip && travel_.update(s, shapes_, ctx.owners))
    for (auto& r : recs) r.apart_until = 0.0;
  const double* T = skip ? travel_.travel().data() : nullptr;

  thread_tests_.assign(static_cast<std::size_t>(omp_get_max_threads()) * kCountStride, 0);
  for_each_owned(&pair_blocks_, recs.size(), 65, [&](std::size_t kk) {
    const std::int64_t k = static_cast<std::int64_t>(kk);
    std::size_t* counts = &thread_tests_[static_cast<std::size_t>(omp_get_thread_num()) * kCountStride];
    ContactRecord& rec = recs[k];
    const std::int32_t i = key_first(rec.key), j = key_second(rec.key);
    // Periodic boundaries (broad_phase.hpp): the pair may be i with an image of j (periodic_image.hpp).
    const std::int32_t image = broad_.periodic() ? broad_.shift_of(static_cast<std::size_t>(k), rec.key) : 0;
    // Apart and cannot have closed the gap since (apart_certificate.hpp): exactly what the test would find. (A
    // pair keeps its image shift across rebuilds, broad_phase.hpp; the certificate is checked against it anyway.)
    if (skip && T[i] + T[j] < rec.apart_until && rec.apart_shift == image) {
      active_[k] = 0;
      ++counts[1];
      return;
    }
    geometry::Overlap ov;
    if (image == 0) {
      if (shapes_.aabb[i].overlaps(shapes_.aabb[j])) {
        ++counts[0];
        geometry::overlap(shapes_.world[i], shapes_.world[j], shapes_.aabb[i], shapes_.aabb[j], ov, &rec.hint);
      }
    } else if (overlap_with_image(shapes_, i, j, Vec3(0.0, image * broad_.period_y(), 0.0), ov, &rec.hint)) {
      ++counts[0];
    }
    if (!(ov.volume > 0.0)) {  // apart: evaluate_pair would reset the record and return zeros
      evaluate_apart(rec);
      active_[k] = 0;
      rec.apart_until = 0.0;
      if (skip && rec.hint.first_cut < 0) {
        double gap;
        const geometry::Aabb& bi = shapes_.aabb[i];
        geometry::Aabb bj = shapes_.aabb[j];
        if (image == 0) {
          gap = geometry::separation_gap(shapes_.world[i], shapes_.world[j], bi, bj, rec.hint.separating_face);
        } else {  // the image's box: the AABB gap only
          bj.lo.y() += image * broad_.period_y();
          bj.hi.y() += image * broad_.period_y();
          gap = geometry::box_gap(bi, bj);
        }
        rec.apart_until = apart_until(T[i], T[j], gap, pair_scale(bi, bj));
        rec.apart_shift = image;
      }
      return;
    }
    PairKinematics kin;
    kin.x_i = s.x[i];
    kin.x_j = s.x[j];
    if (image != 0) kin.x_j.y() += image * broad_.period_y();
    kin.v_i = s.v[i];
    kin.v_j = s.v[j];
    kin.w_i = s.omega[i];
    kin.w_j = s.omega[j];
    const bool fi = s.is_free(i), fj = s.is_free(j);
    kin.m_eff = (fi && fj) ? s.mass[i] * s.mass[j] / (s.mass[i] + s.mass[j]) : (fi ? s.mass[i] : s.mass[j]);
    evaluate_pair(settings_, ov, kin, ctx.dt, rec, results_[k]);
    active_[k] = 1;
  });
  std::size_t tests = 0, skipped = 0;
  for (std::size_t t = 0; t < thread_tests_.size(); t += kCountStride) {
    tests += thread_tests_[t];
    skipped += thread_tests_[t + 1];
  }
  narrow_tests_ = tests;
  skipped_ = skipped;

  // The gather by the integrator's particle lists, cut by pair count (gather_owners_, contact_model.hpp): each
  // particle's force lines stay with the thread that owns them in the other loops of the step, but near the cuts.
  for_each_owned(&gather_owners_, n, 256, [&](std::size_t p) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    for (std::int32_t e = gather_start_[p]; e < gather_start_[p + 1]; ++e) {
      const std::int32_t item = gather_item_[e];
      // An apart pair's zeros are left out: adding +-0 to a sum that starts at +0 never changes its bits.
      if (!active_[item >> 1]) continue;
      const PairForce& r = results_[item >> 1];
      if (item & 1) {
        f -= r.force_i;
        t += r.torque_j;
      } else {
        f += r.force_i;
        t += r.torque_i;
      }
    }
    s.force[p] += f;
    s.torque[p] += t;
  });

  std::size_t carrying = 0;
  for (std::size_t k = 0; k < results_.size(); ++k) {
    if (!active_[k]) continue;  // zeros, see the gather
    const PairForce& r = results_[k];
    w_viscous_ += r.d_viscous;
    w_plastic_ += r.d_plastic;
    w_friction_ += r.d_friction;
    carrying += r.carrying ? 1 : 0;
  }
  carrying_ = carrying;
}

std::vector<std::uint8_t> ContactModel::save_history() const {
  std::vector<std::uint8_t> b;
  const std::uint64_t counts[2] = {carrying_, narrow_tests_};
  const double totals[3] = {w_viscous_, w_plastic_, w_friction_};
  b.resize(sizeof counts + sizeof totals);
  std::memcpy(b.data(), counts, sizeof counts);
  std::memcpy(b.data() + sizeof counts, totals, sizeof totals);
  history_.append_to(b);
  return b;
}

void ContactModel::restore_history(const std::vector<std::uint8_t>& blob) {
  std::uint64_t counts[2];
  double totals[3];
  if (blob.size() < sizeof counts + sizeof totals) throw Error("contact: checkpoint history is truncated");
  std::memcpy(counts, blob.data(), sizeof counts);
  std::memcpy(totals, blob.data() + sizeof counts, sizeof totals);
  if (history_.read_from(blob, sizeof counts + sizeof totals) != blob.size())
    throw Error("contact: checkpoint history has trailing bytes");
  carrying_ = counts[0];
  narrow_tests_ = counts[1];
  w_viscous_ = totals[0];
  w_plastic_ = totals[1];
  w_friction_ = totals[2];
  broad_.invalidate();    // rebuilt from x^n at the next accumulate(), then merged with the restored records
  travel_.reset();        // the restored records have no apart certificates; the travels restart
  gather_start_.clear();  // and the gather lists (and the schedules with them) rebuilt
}

double ContactModel::stored() const {
  double e = 0.0;
  for (const auto& r : history_.records()) e += r.stored;
  return e;
}

void ContactModel::add_to_ledger(EnergyLedger& ledger) const {
  ledger.contact_elastic += stored();
  ledger.contact_viscous += w_viscous_;
  ledger.contact_plastic += w_plastic_;
  ledger.contact_friction += w_friction_;
}

StabilityHint ContactModel::stability(const ParticleState& s) const {
  StabilityHint h;
  h.zeta = params_.damping_ratio;
  h.where = "contact stiffness";
  double w2 = 0.0;
  for (const auto& r : history_.records())
    if (r.touching && r.m_eff > 0.0) w2 = std::max(w2, r.k_n / r.m_eff);
  h.covered = w2 > 0.0;  // touching pairs are in add_linearisation(); a prospective contact is not
  if (w2 == 0.0) {
    // No contact yet: a flat contact of area A_ref (or of the smallest face scale) on the lightest free body.
    double m_min = std::numeric_limits<double>::infinity(), a = params_.a_ref;
    for (std::size_t k = 0; k < s.size(); ++k)
      if (s.is_free(k)) {
        m_min = std::min(m_min, s.mass[k]);
        if (!(a > 0.0)) {
          const auto& b = shapes_.aabb.size() > k ? shapes_.aabb[k] : geometry::Aabb{};
          const Vec3 e = b.hi - b.lo;
          if (std::isfinite(e.maxCoeff())) a = std::max(a, e.maxCoeff() * e.maxCoeff());
        }
      }
    if (std::isfinite(m_min) && a > 0.0) {
      const double aref = params_.a_ref > 0.0 ? params_.a_ref : a;
      w2 = law_->normal_stiffness(0.0, a, aref) / (0.5 * m_min);
    }
  }
  h.omega = std::sqrt(w2);
  return h;
}

void ContactModel::add_linearisation(const ParticleState& s, Linearisation& out) const {
  for (const auto& r : history_.records()) {
    if (!r.touching || !(r.k_n > 0.0)) continue;
    const std::int32_t i = key_first(r.key), j = key_second(r.key);
    Vec3 d = s.x[static_cast<std::size_t>(j)] - s.x[static_cast<std::size_t>(i)];
    if (!(d.norm() > 0.0)) continue;
    d.normalize();
    const Mat3 P = d * d.transpose();
    const Mat3 k = r.k_n * P + params_.tangential_ratio * r.k_n * (Mat3::Identity() - P);
    const Mat3 c = (2.0 * params_.damping_ratio * std::sqrt(r.m_eff * r.k_n)) * P;  // normal damping only
    Linearisation::Block b;
    b.i = i;
    b.j = j;
    b.K.block<3, 3>(0, 0) = k;
    b.K.block<3, 3>(6, 6) = k;
    b.K.block<3, 3>(0, 6) = -k;
    b.K.block<3, 3>(6, 0) = -k;
    b.C.block<3, 3>(0, 0) = c;
    b.C.block<3, 3>(6, 6) = c;
    b.C.block<3, 3>(0, 6) = -c;
    b.C.block<3, 3>(6, 0) = -c;
    out.blocks.push_back(b);
  }
}

}  // namespace ridgedem::contact
