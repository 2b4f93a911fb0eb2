// ridgedem/analysis/ensemble.cpp — set checks and per-run thickness points (see ensemble.hpp).
#include "analysis/ensemble.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace ridgedem::analysis {

void require_single_set(const std::vector<ForceRecord>& records) {
  if (records.empty()) throw InputError("records", "0", "no force record to analyse");
  const auto& a = records.front().meta;
  for (const auto& r : records) {
    if (r.meta.set != a.set)
      throw InputError("set", "'" + a.set + "' (" + a.source + ") and '" + r.meta.set + "' (" + r.meta.source + ")",
                       "mixed sets in one ensemble of repeats; analyse each set separately or use the thickness ensemble mode");
    if (std::abs(r.meta.lambda - a.lambda) > 1e-12 * std::abs(a.lambda)) {
      std::ostringstream s;
      s << a.lambda << " (" << a.source << ") and " << r.meta.lambda << " (" << r.meta.source << ")";
      throw InputError("lambda", s.str(), "repeats at different scales; upscale them to one scale first");
    }
  }
}

ThicknessPoint thickness_point(const ForceRecord& r, const PhaseOptions& opt) {
  const std::string who = r.meta.source.empty() ? "record" : r.meta.source;
  if (!(r.meta.h > 0)) throw InputError(who + " h", std::to_string(r.meta.h), "ice thickness unknown; give it in the record");
  if (!(r.meta.L > 0)) throw InputError(who + " ridge_length", std::to_string(r.meta.L), "ridge length unknown; give it in the record");
  const PhaseAnalysis pa = analyse_phases({r}, opt);
  if (!pa.phase.found) throw InputError(who, "phase", "no phase change found (" + pa.phase.criterion_text + ")");
  ThicknessPoint p;
  p.set = r.meta.set;
  p.source = r.meta.source;
  p.commit = r.meta.commit;
  p.seed = r.meta.seed;
  p.lambda = r.meta.lambda;
  p.h = r.meta.h;
  p.L = r.meta.L;
  p.delta_II = pa.phase.delta_II;
  p.F_II = pa.phase.repeat_mean.front();
  p.F_II_std = pa.phase.repeat_std.front();
  p.q = p.F_II / p.L;
  p.synthetic = r.meta.synthetic;
  return p;
}

}  // namespace ridgedem::analysis
