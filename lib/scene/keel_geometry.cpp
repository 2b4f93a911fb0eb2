// ridgedem/scene/keel_geometry.cpp — D and W of a binned ridge profile (definitions in keel_geometry.hpp).
#include "scene/keel_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace ridgedem::scene {

std::vector<double> keel_depth(const std::vector<double>& bottom, double water_level, double rigid_thickness) {
  std::vector<double> d(bottom.size());
  for (std::size_t i = 0; i < bottom.size(); ++i)
    d[i] = (std::isfinite(bottom[i]) ? water_level - bottom[i] : 0.0) - rigid_thickness;
  return d;
}

KeelLine keel_line(const std::vector<double>& x, const std::vector<double>& d, double threshold) {
  if (x.empty() || x.size() != d.size()) throw Error("keel_line: " + std::to_string(x.size()) + " bin centres for " + std::to_string(d.size()) +
                                                 " depths (need the same number, at least one)");
  KeelLine g;
  std::size_t k = 0;
  for (std::size_t i = 1; i < d.size(); ++i)
    if (d[i] > d[k]) k = i;
  g.D = d[k];
  g.x_deepest = x[k];
  if (!(d[k] > threshold)) {
    g.x_left = g.x_right = x[k];
    return g;
  }
  std::size_t a = k, b = k;
  while (a > 0 && d[a - 1] > threshold) --a;
  while (b + 1 < d.size() && d[b + 1] > threshold) ++b;
  g.x_left = a == 0 ? x[0] : x[a - 1] + (threshold - d[a - 1]) / (d[a] - d[a - 1]) * (x[a] - x[a - 1]);
  g.x_right = b + 1 == d.size() ? x[b] : x[b] + (d[b] - threshold) / (d[b] - d[b + 1]) * (x[b + 1] - x[b]);
  g.W = g.x_right - g.x_left;
  return g;
}

KeelGeometry keel_geometry(const std::vector<double>& x, const std::vector<std::vector<double>>& bottom,
                           double water_level, double rigid_thickness, double h, double depth_factor) {
  if (bottom.empty()) throw Error("keel_geometry: a profile needs at least one line");
  KeelGeometry g;
  double sum_d = 0, sum_w = 0;
  g.D_max = -INFINITY;
  for (const auto& line : bottom) {
    const KeelLine l = keel_line(x, keel_depth(line, water_level, rigid_thickness), depth_factor * h);
    sum_d += l.D;
    sum_w += l.W;
    g.D_max = std::max(g.D_max, l.D);
    g.lines.push_back(l);
  }
  const double n = static_cast<double>(bottom.size());
  g.D = sum_d / n;
  g.W = sum_w / n;
  return g;
}

}  // namespace ridgedem::scene
