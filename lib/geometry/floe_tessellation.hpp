// ridgedem/geometry/floe_tessellation.hpp — a level-ice floe cut into vertical Voronoi prisms (CVT).
//
// Provides tessellate_floe: the rectangle [0, L_f] × [0, W] is tessellated by a 2D centroidal Voronoi
// tessellation (Du, Faber & Gunzburger 1999, SIAM Rev. 41, 637–676) computed with Lloyd's iteration (Lloyd 1982,
// IEEE Trans. Inf. Theory 28, 129–137), each cell is extruded to a right prism z ∈ [z_bottom, z_top], and the
// face-sharing pairs (the beam graph) are listed with their shared rectangular faces. Model: model.md §1.2
// (items 1–6) and §2.1 (section = shared face b × h).
//
// Algorithm. N = round(L·W / ((√3/2) d̄²)) generators (hexagonal-cell area for mean neighbour distance d̄), seeded
// uniform random (ridgedem::Rng) in the generation domain. Each Lloyd step computes the Delaunay graph
// (geometry/cgal/delaunay_2, exact predicates), clips the domain rectangle by the bisector of every Delaunay
// neighbour (each cell is then exactly its Voronoi cell ∩ rectangle, up to round-off), records the Lloyd energy
// E = Σ_i ∫_{V_i} |x − z_i|² dA, and moves every generator to its cell's area centroid. E decreases
// monotonically (both half-steps of Lloyd's method minimise E). Stop when the RMS Lloyd move |c − z| <
// lloyd_tol·d̄ or after lloyd_max_iter steps; the final cells are the Voronoi cells of the final generators.
// Optional over-relaxation z += ω (c − z), ω ∈ [1, 2) (default 1 = Lloyd) converges in fewer steps on large
// floes; a relaxed step that does not lower E is redone as a plain Lloyd step, so E stays monotone. Optional correction passes
// rescale N by (d_realised/d̄)² and rerun until the realised mean neighbour distance is within size_tolerance.
// Uneven front (model.md §1.2 item 5): the CVT is built on [0, L_f + front_margin·d̄] × [0, W] and only the cells
// whose generator satisfies x < L_f + a(y) are kept, with a(y) a seeded random profile (|a| ≤ amplitude, smooth
// interpolation between random node values spaced by the correlation length); lateral and rear edges stay
// straight (clipped).
// Periodic along y (params.periodic_y, the ridging scene's `lateral = "periodic"`): the CVT is built on the
// y-periodic strip [0, L_f] × ℝ with period W. Generators live in y ∈ [0, W) (a Lloyd move that leaves it is
// wrapped by ±W); every Lloyd step triangulates the generators together with their images at y ± W, and cell i is
// the rectangle x ∈ [0, L_f], |y − z_i,y| ≤ W clipped by the bisectors of its Delaunay neighbours among all three
// copies, so cells near the seam are whole Voronoi cells of the periodic point set (they may reach past y = 0 or
// y = W: polygons are not wrapped, each cell stays in one piece around its generator). A face across the seam
// joins cell i to the copy of cell j translated by shift·W e_y (FloeFace::shift, FloeCell::edge_shift, ∈ {−1, 0,
// 1}). The cells tile the strip: Σ areas = L_f W. The uneven front's profile is then W-periodic (node spacing
// W / round(W / correlation)). Needs W ≥ 2 d̄ (a cell may not neighbour its own image); the rear and front edges
// are as above. With periodic_y = false every result is bit-identical to the non-periodic algorithm.
//
// Every dimensional number is an argument; the only built-in numbers are dimensionless (round-off guards relative
// to d̄). Deterministic: the same parameters give the same result bit for bit (the per-cell work is parallel but
// independent, all sums are taken serially in cell order). Allocates; a set-up step, not a per-step path.
#pragma once
#include <cstdint>
#include <vector>

#include "core/types.hpp"
#include "geometry/convex_polyhedron.hpp"

namespace ridgedem::geometry {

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

/// A pair of cells sharing a lateral face (one beam of model.md §1.2 item 6).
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
  std::vector<FloeCell> cells;
  std::vector<FloeFace> faces;  ///< sorted by (i, j, shift)
  FrontProfile front;           ///< empty unless params.uneven_front
  FloeTessellationStats stats;
};

/// Tessellates the floe. Throws InputError for inconsistent parameters and GeometryError if a cell would exceed
/// the ConvexPolyhedron capacity (more than 24 sides).
FloeTessellation tessellate_floe(const FloeTessellationParams& params);

}  // namespace ridgedem::geometry
