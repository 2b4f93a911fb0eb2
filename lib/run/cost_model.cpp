// ridgedem/run/cost_model.cpp — see cost_model.hpp.
#include "run/cost_model.hpp"

#include <cmath>

#include "core/particle_owners.hpp"

namespace ridgedem::run {

double step_cost_us(const io::CostCalibration& c, const KindCounts& k, bool midpoint) {
  return c.intact_us * k.intact + c.rubble_us * k.rubble + c.contact_us * k.contacts + c.kinematic_us * k.kinematic +
         (midpoint ? c.midpoint_us * (k.intact + k.rubble) : 0.0);
}

WallTime predict_wall_time(const ParticleSteps& ps, const io::CostCalibration& c, double dt, double setup_s,
                           double estimate_s, double estimate_interval, std::size_t bodies, bool midpoint) {
  WallTime w;
  const double per_step = bodies >= kParallelMinParticles ? c.step_us : 0.0;  // serial loops start no threads
  w.steps_s = 1e-6 * (step_cost_us(c, ps.total, midpoint) + per_step * ps.steps);
  w.setup_s = setup_s;
  const double duration = ps.steps * dt;
  if (estimate_interval > 0.0 && std::isfinite(duration)) w.estimates = std::floor(duration / estimate_interval);
  // The estimate's work (linearisation and Lanczos over the free bodies, beams and contacts) grows with the
  // integrated bodies and the contacts: scaled from the state it was timed on (the built scene) to the run's mean.
  const auto size = [](const KindCounts& k) { return k.intact + k.rubble + k.contacts; };
  const double timed = size(ps.now);
  const double mean = ps.steps > 0.0 ? size(ps.total) / ps.steps : timed;
  w.estimates_s = w.estimates * estimate_s * (timed > 0.0 ? mean / timed : 1.0);
  w.total_s = w.steps_s + w.setup_s + w.estimates_s;
  return w;
}

}  // namespace ridgedem::run
