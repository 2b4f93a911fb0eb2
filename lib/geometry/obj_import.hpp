// ridgedem/geometry/obj_import.hpp — convex polyhedra from a multi-object Wavefront OBJ shape file.
//
// Provides import_obj (std::istream) and import_obj_file (path): one convex body per `o` statement. Reads `v x y z`
// and `f` lines (1-based indices, `i`, `i/t`, `i//n`, `i/t/n` forms, negative = relative to the vertices read so
// far); vertex indices are global across objects (Wavefront OBJ, Wavefront Technologies "Advanced Visualizer"
// appendix B1). Other statements (vt, vn, g, s, usemtl, mtllib, l, comments) are ignored.
//
// Repair model: a body is the convex hull of its vertices. Noise is repaired, relative to the body size D (its
// bounding-box diagonal):
//   1. vertices closer than merge_rel·D are merged (cluster mean); faces left with < 3 vertices are dropped;
//   2. the surface must be closed and consistently oriented (every directed edge matched by its reverse;
//      a globally inverted winding is accepted);
//   3. the convex hull is taken with exact predicates (geometry/cgal/convex_hull_3); the surface must not deviate
//      from it by more than convex_rel·D (vertex depth inside the hull) nor enclose less than (1 − convex_rel)
//      of its volume, otherwise the body is non-convex;
//   4. hull triangles are grouped into faces: adjacent triangles whose vertices lie within coplanar_rel·D of the
//      group's plane form one face (merges near-coplanar input faces and split faces); each face plane is fitted
//      from the input faces it absorbed (Newell normal, offset through the mean of their original vertices);
//   5. the body is rebuilt as the intersection of the face half-spaces, so every face is exactly planar and every
//      vertex is a plane intersection; faces narrower than sliver_rel·D (width = 2·area/perimeter) are dropped and
//      the intersection redone; the result goes through ConvexPolyhedron::from_faces (which checks capacity).
// What cannot be repaired is refused with a GeometryError naming the source, the object (name and `o` line) and
// the defect: open surface, inconsistent winding, non-convex beyond tolerance, zero volume, missing or malformed
// vertex index, capacity exceeded.
//
// This is geometry import of a shape file, not case I/O; it does not print. Allocates; not for per-step paths.
#pragma once
#include <istream>
#include <string>
#include <vector>

#include "geometry/convex_polyhedron.hpp"

namespace ridgedem::geometry {

/// Repair tolerances, all relative to the body's bounding-box diagonal D (dimensionless).
struct ObjImportOptions {
  double merge_rel = 1e-5;     ///< merge vertices closer than merge_rel·D
  double coplanar_rel = 1e-5;  ///< one face if every vertex is within coplanar_rel·D of the common plane
  double sliver_rel = 1e-4;    ///< drop faces narrower (2·area/perimeter) than sliver_rel·D
  double convex_rel = 1e-4;    ///< accepted deviation from the convex hull (depth / D, volume deficit / V)
};

/// One imported body and what the repair did to it.
struct ImportedBody {
  std::string name;          ///< the `o` name ("object<k>" if unnamed)
  int line = 0;              ///< line of the `o` statement (1-based; 0 if faces precede any `o`)
  ConvexPolyhedron shape;    ///< in file coordinates [m]
  double volume = 0.0;       ///< of `shape` [m^3]
  int input_vertices = 0;    ///< distinct vertex indices referenced by the object's faces
  int merged_vertices = 0;   ///< removed by merging near-duplicates
  int input_faces = 0;       ///< `f` lines of the object
  int dropped_faces = 0;     ///< degenerate after merging, or slivers
  int merged_faces = 0;      ///< input faces absorbed into a near-coplanar neighbour (input − output − dropped)
  bool reoriented = false;   ///< the input winding was clockwise from outside throughout
  double hull_deviation = 0; ///< largest depth of an input vertex inside the hull, relative to D
};

/// Imports every object of an OBJ stream. `source` names the stream in error messages.
std::vector<ImportedBody> import_obj(std::istream& in, const ObjImportOptions& options = {},
                                     const std::string& source = "<stream>");
/// Opens `path` and imports it (throws GeometryError if it cannot be opened).
std::vector<ImportedBody> import_obj_file(const std::string& path, const ObjImportOptions& options = {});

}  // namespace ridgedem::geometry
