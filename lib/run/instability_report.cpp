// ridgedem/run/instability_report.cpp — see instability_report.hpp.
#include "run/instability_report.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "bonds/beam_set.hpp"
#include "contact/contact_model.hpp"

namespace ridgedem::run {

std::string instability_report(const integrate::Simulation& sim) {
  const ParticleState& s = sim.system().state;
  const bonds::BeamSet* beams = nullptr;
  const contact::ContactModel* contacts = nullptr;
  for (const auto& t : sim.system().terms) {
    if (const auto* b = dynamic_cast<const bonds::BeamSet*>(t.get())) beams = b;
    if (const auto* c = dynamic_cast<const contact::ContactModel*>(t.get())) contacts = c;
  }
  // The motion of an unstable mode is relative: against the mean velocity of the particle's bonded neighbours
  // (the pushed floe's drift cancels), or against the mean of all free particles for a particle without beams.
  std::vector<double> masses;
  Vec3 v_mean = Vec3::Zero(), w_mean = Vec3::Zero();
  double m_sum = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.is_free(i)) {
      masses.push_back(s.mass[i]);
      v_mean += s.mass[i] * s.v[i];
      w_mean += s.mass[i] * s.omega[i];
      m_sum += s.mass[i];
    }
  if (masses.empty()) return "no free particle";
  v_mean /= m_sum;
  w_mean /= m_sum;
  std::size_t best = s.size();
  double e_best = -1.0, e_rot = 0.0, e_total = 0.0;
  int n_beams = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.is_free(i)) continue;
    Vec3 vb = v_mean, wb = w_mean;
    int k = 0;
    if (beams && i < s.size()) {
      Vec3 sv = Vec3::Zero(), sw = Vec3::Zero();
      const auto p = static_cast<std::int32_t>(i);
      for (auto e = beams->incidence_begin(p); e != beams->incidence_end(p); ++e) {
        const bonds::Beam& bm = beams->beam(static_cast<std::size_t>(*e >> 1));
        if (bm.state == bonds::BondState::broken) continue;
        const std::size_t o = static_cast<std::size_t>(bm.i == p ? bm.j : bm.i);
        sv += s.v[o];
        sw += s.omega[o];
        ++k;
      }
      if (k > 0) {
        vb = sv / k;
        wb = sw / k;
      }
    }
    const Mat3 R = s.q[i].toRotationMatrix();
    const Vec3 dw = s.omega[i] - wb;
    const double et = 0.5 * s.mass[i] * (s.v[i] - vb).squaredNorm();
    const double er = 0.5 * dw.dot(R * s.inertia[i].asDiagonal() * R.transpose() * dw);
    e_total += et + er;
    if (et + er > e_best) {
      e_best = et + er;
      e_rot = er;
      best = i;
      n_beams = k;
    }
  }
  std::nth_element(masses.begin(), masses.begin() + masses.size() / 2, masses.end());
  const double median = masses[masses.size() / 2];
  int n_contacts = 0;
  if (contacts)
    for (const auto& r : contacts->history().records())
      if (r.touching && (contact::key_first(r.key) == static_cast<std::int32_t>(best) ||
                         contact::key_second(r.key) == static_cast<std::int32_t>(best)))
        ++n_contacts;
  std::ostringstream m;
  m.precision(3);
  const Vec3& x = s.x[best];
  m << "largest motion relative to its bonded neighbours at particle " << best << " (x = " << x.x() << ", "
    << x.y() << ", " << x.z() << " m; " << 100.0 * e_best / std::max(e_total, 1e-300)
    << " % of all relative kinetic energy, " << 100.0 * e_rot / std::max(e_best, 1e-300)
    << " % of it rotational; mass " << s.mass[best] / median << " x the median; " << n_beams
    << " unbroken beams, " << n_contacts << " touching contacts); the estimate at this state: "
    << sim.current_stable_step().where;
  return m.str();
}

}  // namespace ridgedem::run
