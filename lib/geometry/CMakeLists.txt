# geometry: convex polyhedra, mass properties, plane clip, overlap, OBJ import, floe tessellation.
# CGAL is used only in geometry/cgal/ (tessellation, import checks) and never in the per-step path.
ridgedem_module(geometry DEPS core PRIVATE_LIBS CGAL::CGAL)
