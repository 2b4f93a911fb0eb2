// ridgedem/analysis/failure_simultaneity.cpp — failure maps and simultaneity measures (see the header).
#include "analysis/failure_simultaneity.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace ridgedem::analysis {

FailureMap failure_map(const FailureRecord& f, const FailureOptions& opt) {
  if (!(opt.window > 0)) throw InputError("failure window", std::to_string(opt.window), "must be positive [m]");
  if (opt.bins < 2) throw InputError("failure bins", std::to_string(opt.bins), "need at least 2 bins along the ridge");
  if (f.delta.size() != f.y.size()) throw InputError("failures", "delta/y", "series must have equal length");
  FailureMap m;
  m.window = opt.window;
  double ylo = opt.y_min, yhi = opt.y_max, dlo = std::numeric_limits<double>::infinity(), dhi = -dlo;
  const bool auto_y = !std::isfinite(ylo) || !std::isfinite(yhi);
  if (auto_y) { ylo = std::numeric_limits<double>::infinity(); yhi = -ylo; }
  for (std::size_t i = 0; i < f.delta.size(); ++i) {
    if (!(f.delta[i] >= opt.delta_min)) continue;
    dlo = std::min(dlo, f.delta[i]);
    dhi = std::max(dhi, f.delta[i]);
    if (auto_y) { ylo = std::min(ylo, f.y[i]); yhi = std::max(yhi, f.y[i]); }
  }
  if (!(dhi >= dlo)) return m;  // no events
  if (!(yhi > ylo)) yhi = ylo + 1.0;
  m.delta0 = std::isfinite(opt.delta_min) ? opt.delta_min : dlo;
  m.y_min = ylo;
  m.y_max = yhi;
  const std::size_t nw = static_cast<std::size_t>(std::floor((dhi - m.delta0) / opt.window)) + 1;
  m.count.assign(nw, std::vector<int>(static_cast<std::size_t>(opt.bins), 0));
  for (std::size_t i = 0; i < f.delta.size(); ++i) {
    if (!(f.delta[i] >= opt.delta_min)) continue;
    const auto w = static_cast<std::size_t>(std::floor((f.delta[i] - m.delta0) / opt.window));
    long b = static_cast<long>(std::floor((f.y[i] - ylo) / (yhi - ylo) * opt.bins));
    b = std::clamp(b, 0L, static_cast<long>(opt.bins) - 1);
    m.count[std::min(w, nw - 1)][static_cast<std::size_t>(b)]++;
  }
  return m;
}

Simultaneity simultaneity(const FailureMap& m) {
  Simultaneity s;
  if (m.count.empty()) return s;
  const std::size_t nw = m.count.size(), nb = m.count.front().size();
  for (const auto& row : m.count) {
    int hit = 0, ev = 0;
    for (int c : row) { hit += c > 0; ev += c; }
    s.events += ev;
    const double fr = static_cast<double>(hit) / static_cast<double>(nb);
    s.window_fraction.push_back(fr);
    if (ev > 0) {
      ++s.active_windows;
      s.mean_fraction += fr;
      s.max_fraction = std::max(s.max_fraction, fr);
    }
  }
  if (s.active_windows) s.mean_fraction /= s.active_windows;

  // Normalised count series per bin (zero-variance bins excluded from pairs).
  std::vector<std::vector<double>> z(nb, std::vector<double>(nw));
  std::vector<bool> ok(nb, false);
  for (std::size_t j = 0; j < nb; ++j) {
    double mu = 0;
    for (std::size_t t = 0; t < nw; ++t) mu += m.count[t][j];
    mu /= static_cast<double>(nw);
    double var = 0;
    for (std::size_t t = 0; t < nw; ++t) var += (m.count[t][j] - mu) * (m.count[t][j] - mu);
    if (var <= 0) continue;
    ok[j] = true;
    for (std::size_t t = 0; t < nw; ++t) z[j][t] = (m.count[t][j] - mu) / std::sqrt(var);
  }
  const double dy = (m.y_max - m.y_min) / static_cast<double>(nb);
  s.correlation.assign(nb, std::nan(""));
  for (std::size_t k = 0; k < nb; ++k) {
    double sum = 0;
    int pairs = 0;
    for (std::size_t j = 0; j + k < nb; ++j) {
      if (!ok[j] || !ok[j + k]) continue;
      double c = 0;
      for (std::size_t t = 0; t < nw; ++t) c += z[j][t] * z[j + k][t];
      sum += c;
      ++pairs;
    }
    if (pairs) s.correlation[k] = sum / pairs;
  }
  const double e1 = std::exp(-1.0);
  s.correlation_length = m.y_max - m.y_min;
  for (std::size_t k = 1; k < nb; ++k) {
    if (!std::isfinite(s.correlation[k]) || !std::isfinite(s.correlation[k - 1])) continue;
    if (s.correlation[k] < e1) {
      const double r0 = s.correlation[k - 1], r1 = s.correlation[k];
      s.correlation_length = dy * (static_cast<double>(k - 1) + (r0 - e1) / (r0 - r1));
      s.correlation_length_bounded = true;
      break;
    }
  }
  return s;
}

}  // namespace ridgedem::analysis
