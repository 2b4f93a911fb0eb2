// ridgedem/geometry/floe_tessellation.hpp — a level-ice floe cut into vertical Voronoi prisms by a 2D centroidal
// Voronoi tessellation (Lloyd's iteration, optionally over-relaxed), with an uneven front edge, an optional
// y-periodic strip, and the face-sharing pairs (the beam graph). Model: MODEL.md §1.2.
// Deterministic (parallel per-cell work, serial sums in cell order); a set-up step that allocates.
#pragma once
#include <cstdint>
#include <vector>

#include "core/types.hpp"
#include "geometry/convex_polyhedron.hpp"

namespace ridgedem::geometry {

// Every dimensional number is an argument; the built-in numbers are dimensionless (round-off guards relative to
// d̄). Periodic along y (periodic_y): generators live in y ∈ [0, W) and each Lloyd step triangulates them with
// their images at y ± W; cells are not wrapped (a cell stays in one piece around its generator) and a face across
// the seam joins cell i to the copy of cell j shifted by shift·W e_y (FloeFace::shift, FloeCell::edge_shift).
// Needs W ≥ 2 d̄. With periodic_y = false every result is bit-identical to the non-periodic algorithm.
struct FloeTessellationParams {
  double length = 0.0;      ///< L_f, floe length along x [m]
  double width = 0.0;       ///< W, floe width along y [m]
  double z_bottom = 0.0;    ///< prism bottom [m] (e.g. −0.93 h for floating equilibrium; the caller decides)
  double z_top = 0.0;       ///< prism top [m] (> z_bottom)
  double mean_size = 0.0;   ///< d̄, target mean neighbour (centroid–centroid) distance [m]
  std::uint64_t seed = 0;   ///< generators and front profile
  double lloyd_tol = 1e-3;  ///< stop when the RMS generator move < lloyd_tol·d̄ [-]
  int lloyd_max_iter = 200; ///< iteration cap
  double lloyd_relaxation = 1.0;  ///< ω: move z += ω (c − z); 1 = Lloyd; ω ∈ (1, 2) over-relaxes, a step that
                                  ///< does not lower the energy is redone with ω = 1 [-]
  int size_passes = 0;      ///< extra passes rescaling N so the realised mean distance hits d̄
  double size_tolerance = 0.01;  ///< accepted |d_realised/d̄ − 1| for the correction passes [-]
  double sliver_rel = 0.05; ///< shared faces narrower than sliver_rel·d̄ are not adjacencies [-]
  bool uneven_front = false;      ///< cut the x = L_f edge along whole cells (see header)
  double front_amplitude = 0.0;   ///< max |a(y)| [m]; must not exceed (front_margin − 1)·d̄
  double front_correlation = 0.0; ///< spacing of the profile's random nodes [m] (> 0 when uneven)
  double front_margin = 2.0;      ///< generation domain extends to L_f + front_margin·d̄ [-]
  bool periodic_y = false;        ///< periodic along y with period W (see header); needs W >= 2·d̄
};

/// The random front profile a(y) = A·g(y): node values u_k ∈ [−1, 1] at y_k = y0 + k·ℓ, smoothstep-interpolated,
/// so |a| ≤ A everywhere and a has continuous slope.
struct FrontProfile {
  double amplitude = 0.0;     ///< A [m]
  double spacing = 0.0;       ///< ℓ [m]
  double y0 = 0.0;            ///< first node [m]
  std::vector<double> nodes;  ///< u_k [-]
  double period = 0.0;        ///< > 0: a(y) is periodic with this period [m] (nodes.back() == nodes.front())
  double operator()(double y) const;  ///< a(y) [m]; 0 if no profile
};

struct FloeCell {
  std::vector<Vec2> polygon;  ///< counter-clockwise vertices [m]
  std::vector<int> edge_neighbour;  ///< per polygon edge k (vertex k → k+1): the neighbouring cell id, or −1 for
                                    ///< the domain boundary / a removed cell beyond the front
  std::vector<int> edge_shift;      ///< per polygon edge: the neighbour is cell edge_neighbour[k]'s copy at
                                    ///< y + edge_shift[k]·W (periodic_y; always 0 otherwise) [-]
  ConvexPolyhedron shape;     ///< the prism in world coordinates [m]
  Vec2 generator = Vec2::Zero();  ///< [m]
  Vec2 centroid = Vec2::Zero();   ///< area centroid [m]
  double area = 0.0;              ///< [m^2]
};

/// A pair of cells sharing a lateral face (one beam of MODEL.md §1.2 item 6).
struct FloeFace {
  int i = 0, j = 0;          ///< cell ids, i < j
  double width = 0.0;        ///< b, length of the shared Voronoi edge [m]
  double area = 0.0;         ///< b·h with h = z_top − z_bottom [m^2]
  Vec3 centroid = Vec3::Zero();  ///< of the shared rectangle [m]
  Vec3 normal = Vec3::Zero();    ///< unit, horizontal, pointing from i to j
  int shift = 0;             ///< periodic_y: the face joins cell i to cell j's copy at y + shift·W (−1, 0, 1);
                             ///< centroid and normal are those of cell i's side [-]
};

struct FloeTessellationStats {
  int cells = 0;                ///< N kept
  int generators = 0;           ///< N in the generation domain (≥ cells with an uneven front)
  double mean_neighbour_distance = 0.0;  ///< mean |c_j − c_i| over `faces` [m]
  double mean_generator_distance = 0.0;  ///< mean |z_j − z_i| over `faces` [m]
  int lloyd_iterations = 0;     ///< Lloyd moves performed in the final pass
  int lloyd_rejected = 0;       ///< over-relaxed steps redone as plain Lloyd steps (not in `energy`)
  bool converged = false;       ///< RMS move reached lloyd_tol·d̄ in the final pass
  std::vector<double> energy;   ///< Lloyd energy E_k of generators k = 0..iterations [m^4]
  std::vector<double> rms_move; ///< RMS |c_i − z_i| (the Lloyd move) at each energy evaluation [m]
  int size_passes = 0;          ///< correction passes performed
  int slivers_dropped = 0;      ///< shared edges of positive length < sliver_rel·d̄ (not in `faces`)
  int isolated_dropped = 0;     ///< kept-by-profile cells removed because they had no neighbour left
};

struct FloeTessellation {
  FloeTessellationParams params;
  std::vector<FloeCell> cells;  ///< numbered slab by slab along x (slabs d̄ wide, each along y, alternately up and
                                ///< down), so that neighbours have nearby ids (core/particle_owners.hpp)
  std::vector<FloeFace> faces;  ///< sorted by (i, j, shift)
  FrontProfile front;           ///< empty unless params.uneven_front
  FloeTessellationStats stats;
};

/// Tessellates the floe. Throws InputError for inconsistent parameters and GeometryError if a cell would exceed
/// the ConvexPolyhedron capacity (more than 24 sides).
FloeTessellation tessellate_floe(const FloeTessellationParams& params);

}  // namespace ridgedem::geometry
