// ridgedem/hydro/prism_part_below.cpp — closed-form submerged part of a right prism (see the header and
// MODEL.md §5 for the derivation).
#include "hydro/prism_part_below.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridgedem::hydro {

bool prism_part_below(const geometry::RightPrism& P, const Vec3& n, double d, BodyPartBelow& out) {
  // r = c + u e1 + v e2 + t a: n·r − d = σ(w) + γ t − d', σ = α u + β v, d' = d − n·c.
  const double gam = n.dot(P.axis);
  const double g = std::abs(gam);
  if (!(g > 0.0)) return false;
  const double al = n.dot(P.e1), be = n.dot(P.e2);
  const double dp = d - n.dot(P.centre);
  const double half = 0.5 * g * P.length;
  // Lower end (t' = sign(γ) t = −L/2) wholly below: max σ <= d' + gL/2; upper end wholly above: min σ >= d' − gL/2.
  const double hi = dp + half, lo = dp - half;
  const double rho = P.radius * std::sqrt(al * al + be * be);  // |σ_k| <= rho
  if (!(rho <= hi && -rho >= lo)) {
    double smin = std::numeric_limits<double>::infinity(), smax = -smin;
    for (int k = 0; k < P.m; ++k) {
      const double s = al * P.base[k].x() + be * P.base[k].y();
      smin = std::min(smin, s);
      smax = std::max(smax, s);
    }
    if (!(smax <= hi && smin >= lo)) return false;
  }
  // Below the plane: t' <= h(w) = (d' − σ(w))/g, so the wetted length over w is p(w) = ℓ − γ̂·w with
  // ℓ = d'/g + L/2 (at the base centroid) and γ̂ = (α, β)/g.
  const double ell = dp / g + 0.5 * P.length;
  const double V = P.area * ell;
  if (!(V > 0.0)) return false;
  const double gx = al / g, gy = be / g;
  const double jg1 = P.j11 * gx + P.j12 * gy, jg2 = P.j12 * gx + P.j22 * gy;  // J γ̂
  const double gjg = gx * jg1 + gy * jg2;                                     // γ̂ᵀ J γ̂
  // ∫ w dV = −J γ̂; ∫ t' dV = (ℓ (ℓ − L) A + γ̂ᵀ J γ̂)/2.
  const double tc = 0.5 * (ell - P.length) + 0.5 * gjg / V;
  out.volume = V;
  out.centroid = P.centre - (jg1 / V) * P.e1 - (jg2 / V) * P.e2 + (gam > 0.0 ? tc : -tc) * P.axis;
  out.section_area = P.area / g;
  return true;
}

}  // namespace ridgedem::hydro
