// ridgedem/run/series_table.hpp — the result's /series as a table of columns, each a name, a unit and a getter,
// so that the columns and the values of a row cannot drift apart (io/result_layout.hpp lists them).
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/energy_ledger.hpp"
#include "integrate/simulation.hpp"

namespace ridgedem::run {

/// One row's view of the simulation; values needed by several columns are computed once per row.
class Sample {
 public:
  explicit Sample(const integrate::Simulation& s) : sim(s) {}
  const integrate::Simulation& sim;
  const EnergyLedger& ledger() const {
    if (!ledger_) ledger_ = sim.ledger();
    return *ledger_;
  }

 private:
  mutable std::optional<EnergyLedger> ledger_;
};

struct Column {
  std::string name, unit;
  std::function<double(const Sample&)> value;
};

/// time, step and every energy of the ledger with its balance (E_balance = stored + dissipated − work_in).
std::vector<Column> base_columns();

}  // namespace ridgedem::run
