// ridgedem/run/ledger_monitor.cpp — see ledger_monitor.hpp.
#include "run/ledger_monitor.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "run/instability_report.hpp"

namespace ridgedem::run {
namespace {

double first(const io::RunRecord& r, const char* name) {
  for (const auto& c : r.series)
    if (c.name == name && !c.values.empty()) return c.values.front();
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

double LedgerMonitor::closure(const integrate::Simulation& sim, const io::RunRecord& r) {
  // The start from the record's first row (t = 0: work_in = 0), so every chunk of a run measures from the same H0.
  const LedgerStart start{first(r, "E_balance"), 0.0,
                          std::abs(first(r, "E_kinetic")) + std::abs(first(r, "E_beam_elastic")) +
                              std::abs(first(r, "E_contact_elastic"))};
  return ledger_closure(start, sim.ledger());
}

void LedgerMonitor::rebase(const integrate::Simulation& sim) {
  rebased_ = true;
  start_ = LedgerStart::of(sim.ledger());
}

double LedgerMonitor::tested(const integrate::Simulation& sim, const io::RunRecord& r) const {
  return rebased_ ? ledger_closure(start_, sim.ledger()) : closure(sim, r);
}

Action LedgerMonitor::after_step(const integrate::Simulation& sim, io::RunRecord& r) {
  if (tol_ <= 0.0 || interval_ <= 0 || sim.step_index() % interval_ != 0) return Action::none;
  const double c = tested(sim, r);
  if (std::isfinite(c) && c > tol_) {
    std::ostringstream m;
    m.precision(3);
    m << "instability at t = " << sim.time() << " s (step " << sim.step_index() << ", dt = " << sim.dt()
      << " s): the energy ledger drifted by " << 100.0 * c << " % of the energy put in"
      << (rebased_ ? " since the step changed" : "") << " (run.ledger_tolerance = "
      << 100.0 * tol_ << " %); an explicit step beyond the stability limit makes up energy that fracture can "
         "absorb without a runaway — reduce run.dt; "
      << instability_report(sim);
    throw InstabilityError(m.str());
  }
  return Action::none;
}

void LedgerMonitor::finish(const integrate::Simulation& sim, io::RunRecord& r, io::RunMeta& meta) {
  const double c = closure(sim, r);
  meta.extra.push_back({"ledger_closure", std::isfinite(c) ? c : 0.0});
}

}  // namespace ridgedem::run
