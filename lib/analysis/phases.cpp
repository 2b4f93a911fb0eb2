// ridgedem/analysis/phases.cpp — Appendix A of Muchow & Polojärvi (2024); criterion documented in phases.hpp.
#include "analysis/phases.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace ridgedem::analysis {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

void check_record(const ForceRecord& r) {
  const std::string who = r.meta.source.empty() ? "record" : r.meta.source;
  if (r.delta.size() != r.F.size())
    throw InputError(who, std::to_string(r.delta.size()) + " delta / " + std::to_string(r.F.size()) + " F",
                     "series delta and F must have equal length");
  if (r.delta.size() < 2) throw InputError(who, std::to_string(r.delta.size()) + " samples", "need at least 2 samples");
  for (std::size_t i = 0; i < r.delta.size(); ++i) {
    if (!std::isfinite(r.delta[i]) || !std::isfinite(r.F[i]))
      throw InputError(who, "sample " + std::to_string(i), "non-finite delta or F");
    if (i && r.delta[i] < r.delta[i - 1])
      throw InputError(who, "sample " + std::to_string(i), "delta must be non-decreasing");
  }
  if (!(r.delta.back() > r.delta.front())) throw InputError(who, "delta", "the record covers no distance");
}

double median_spacing(const std::vector<double>& d) {
  std::vector<double> s;
  for (std::size_t i = 1; i < d.size(); ++i)
    if (d[i] > d[i - 1]) s.push_back(d[i] - d[i - 1]);
  if (s.empty()) return 0;
  std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
  return s[s.size() / 2];
}

}  // namespace

PhaseOptions paper_phase_options(double length_scale) {
  PhaseOptions o;
  o.running_window = 10.0 * length_scale;
  o.slope_interval = 20.0 * length_scale;
  return o;
}

std::string to_string(PhaseCriterion c) {
  return c == PhaseCriterion::initial_slope ? "initial_slope" : "relative_change";
}

PhaseCriterion parse_phase_criterion(const std::string& s) {
  if (s == "initial_slope") return PhaseCriterion::initial_slope;
  if (s == "relative_change") return PhaseCriterion::relative_change;
  throw InputError("phase criterion", s, "expected initial_slope or relative_change");
}

double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (xs.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const std::size_t j = static_cast<std::size_t>(it - xs.begin());
  const std::size_t i = j - 1;
  const double dx = xs[j] - xs[i];
  if (dx <= 0) return ys[j];
  const double t = (x - xs[i]) / dx;
  return ys[i] + t * (ys[j] - ys[i]);
}

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double std_of(const std::vector<double>& v) {
  if (v.size() < 2) return v.empty() ? std::numeric_limits<double>::quiet_NaN() : 0.0;
  const double m = mean_of(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

SetMean set_mean(const std::vector<ForceRecord>& repeats, double grid_step) {
  if (repeats.empty()) throw InputError("records", "0", "no force record to analyse");
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  double step = std::numeric_limits<double>::infinity();
  for (const auto& r : repeats) {
    check_record(r);
    lo = std::max(lo, r.delta.front());
    hi = std::min(hi, r.delta.back());
    step = std::min(step, median_spacing(r.delta));
  }
  if (grid_step > 0) step = grid_step;
  if (!(hi > lo))
    throw InputError("records", "delta ranges", "the repeats share no common delta range");
  const std::size_t n = static_cast<std::size_t>(std::floor((hi - lo) / step * (1 + 1e-12))) + 1;
  SetMean m;
  m.repeats = repeats.size();
  m.delta.resize(n);
  m.mean.assign(n, 0);
  m.std.assign(n, 0);
  std::vector<double> vals(repeats.size());
  for (std::size_t i = 0; i < n; ++i) {
    // Grid points as lo + i·step (not accumulated), so that lab and upscaled grids correspond exactly.
    m.delta[i] = std::min(lo + static_cast<double>(i) * step, hi);
    for (std::size_t k = 0; k < repeats.size(); ++k) vals[k] = interpolate(repeats[k].delta, repeats[k].F, m.delta[i]);
    m.mean[i] = mean_of(vals);
    m.std[i] = std_of(vals);
  }
  return m;
}

std::vector<double> running_mean(const std::vector<double>& delta, const std::vector<double>& F, double window) {
  const std::size_t n = delta.size();
  std::vector<double> prefix(n + 1, 0.0), out(n);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + F[i];
  std::size_t a = 0, b = 0;  // window [a, b)
  const double half = 0.5 * window;
  for (std::size_t i = 0; i < n; ++i) {
    while (a < n && delta[a] < delta[i] - half * (1 + 1e-12)) ++a;
    if (b < i + 1) b = i + 1;
    while (b < n && delta[b] <= delta[i] + half * (1 + 1e-12)) ++b;
    out[i] = (prefix[b] - prefix[a]) / static_cast<double>(b - a);
  }
  return out;
}

std::vector<double> sliding_slope(const std::vector<double>& delta, const std::vector<double>& R, double interval) {
  std::vector<double> s(delta.size(), std::numeric_limits<double>::quiet_NaN());
  if (delta.empty()) return s;
  const double h = 0.5 * interval, eps = 1e-9 * interval;
  for (std::size_t i = 0; i < delta.size(); ++i) {
    if (delta[i] - h < delta.front() - eps || delta[i] + h > delta.back() + eps) continue;
    s[i] = (interpolate(delta, R, delta[i] + h) - interpolate(delta, R, delta[i] - h)) / interval;
  }
  return s;
}

PhaseAnalysis analyse_phases(const std::vector<ForceRecord>& repeats, const PhaseOptions& opt) {
  if (!(opt.running_window > 0))
    throw InputError("running window", num(opt.running_window), "must be positive [m]");
  if (!(opt.slope_interval > 0))
    throw InputError("slope interval", num(opt.slope_interval), "must be positive [m]");
  if (!(opt.fraction > 0)) throw InputError("phase fraction", num(opt.fraction), "must be positive");
  PhaseAnalysis pa;
  pa.options = opt;
  pa.mean = set_mean(repeats, opt.grid_step);
  const auto& d = pa.mean.delta;
  pa.running = running_mean(d, pa.mean.mean, opt.running_window);
  pa.slope = sliding_slope(d, pa.running, opt.slope_interval);

  const double D = opt.slope_interval;
  const double d0 = d.front();
  for (std::size_t k = 0;; ++k) {
    SlopeInterval iv;
    iv.start = d0 + static_cast<double>(k) * D;
    iv.end = d0 + static_cast<double>(k + 1) * D;
    if (iv.end > d.back() + 1e-9 * D) break;
    iv.slope = (interpolate(d, pa.running, iv.end) - interpolate(d, pa.running, iv.start)) / D;
    double s = 0;
    int c = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
      if (d[i] >= iv.start && d[i] <= iv.end) { s += pa.running[i]; ++c; }
    iv.level = c ? s / c : interpolate(d, pa.running, 0.5 * (iv.start + iv.end));
    pa.intervals.push_back(iv);
  }

  PhaseResult& ph = pa.phase;
  if (std::isfinite(opt.fixed_start)) {
    ph.found = true;
    ph.imposed = true;
    ph.delta_II = opt.fixed_start;
    ph.criterion_text = "phase II start imposed at delta = " + num(opt.fixed_start) + " m";
  } else if (!pa.intervals.empty()) {
    std::size_t kmax = 0;
    for (std::size_t k = 0; k < pa.intervals.size(); ++k)
      if (pa.intervals[k].slope > pa.intervals[kmax].slope) kmax = k;
    ph.reference_slope = pa.intervals[kmax].slope;
    for (std::size_t k = kmax + 1; k < pa.intervals.size(); ++k) {
      auto& iv = pa.intervals[k];
      iv.negligible = opt.criterion == PhaseCriterion::initial_slope
                          ? std::abs(iv.slope) < opt.fraction * ph.reference_slope
                          : std::abs(iv.slope) * D < opt.fraction * std::abs(iv.level);
      if (iv.negligible && !ph.found) {
        ph.found = true;
        ph.delta_II = iv.start;
      }
    }
    if (opt.criterion == PhaseCriterion::initial_slope)
      ph.criterion_text = "first " + num(D) + " m interval after the steepest (slope " + num(ph.reference_slope) +
                          " N/m) with |dF/ddelta| < " + num(opt.fraction) + " x that slope, running mean window " +
                          num(opt.running_window) + " m";
    else
      ph.criterion_text = "first " + num(D) + " m interval after the steepest with |dF/ddelta| x " + num(D) +
                          " m < " + num(opt.fraction) + " x the interval's mean force, running mean window " +
                          num(opt.running_window) + " m";
  }
  if (!ph.found) return pa;

  std::vector<double> v;
  for (std::size_t i = 0; i < d.size(); ++i)
    if (d[i] >= ph.delta_II) v.push_back(pa.mean.mean[i]);
  ph.F_II = mean_of(v);
  ph.F_II_std_delta = std_of(v);
  for (const auto& r : repeats) {
    std::vector<double> w;
    for (std::size_t i = 0; i < r.delta.size(); ++i)
      if (r.delta[i] >= ph.delta_II) w.push_back(r.F[i]);
    ph.repeat_mean.push_back(mean_of(w));
    ph.repeat_std.push_back(std_of(w));
  }
  ph.F_II_std_repeats = std_of(ph.repeat_mean);
  ph.F_std_II_mean = mean_of(ph.repeat_std);
  return pa;
}

}  // namespace ridgedem::analysis
