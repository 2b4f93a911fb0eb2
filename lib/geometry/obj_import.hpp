// ridgedem/geometry/obj_import.hpp — convex polyhedra from a multi-object Wavefront OBJ file, one body per `o`,
// with noise repair relative to the body size (merge, closedness, convex hull with exact predicates, coplanar
// face grouping, rebuild from half-spaces; MODEL.md §1.3). What cannot be repaired is refused with a
// GeometryError naming the source, the object and the defect. Does not print; not for per-step paths.
#pragma once
#include <istream>
#include <string>
#include <vector>

#include "geometry/convex_polyhedron.hpp"

namespace ridgedem::geometry {

/// Repair tolerances, all relative to the body's bounding-box diagonal D (dimensionless).
/// Accepted syntax: `v x y z` and `f` lines (1-based, `i`, `i/t`, `i//n`, `i/t/n`, negative = relative), vertex
/// indices global across objects; vt, vn, g, s, usemtl, mtllib, l and comments are ignored. The repair steps use
/// the tolerances below, each relative to the body's bounding-box diagonal D.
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
