// ridgedem/io/result_export.cpp
#include "io/result_export.hpp"

#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "core/error.hpp"
#include "core/types.hpp"
#include "io/hdf5_file.hpp"
#include "io/result_layout.hpp"

namespace ridgedem::io {

namespace fs = std::filesystem;

ExportSummary export_result(const std::string& path, const std::string& out_dir, long snapshot) {
  ExportSummary sum;
  h5::Id file = h5::open_file(path);
  if (!h5::exists(file, layout::kSeries)) throw Error(path + ": no " + std::string(layout::kSeries) + " group");
  fs::create_directories(out_dir);

  // Series.
  {
    h5::Id g = h5::open_group(file, layout::kSeries);
    std::vector<std::string> names = h5::list(file, layout::kSeries);
    // time first, then the file's order.
    std::stable_partition(names.begin(), names.end(), [](const std::string& n) { return n == "time"; });
    std::vector<std::vector<double>> cols;
    std::vector<std::string> heads;
    for (const auto& n : names) {
      cols.push_back(h5::read_dataset<double>(g, n));
      h5::Id d(H5Dopen2(g, n.c_str(), H5P_DEFAULT));
      const std::string unit = h5::has_attr(d, "unit") ? h5::read_attr_string(d, "unit") : "";
      heads.push_back(n + (unit.empty() ? "" : " [" + unit + "]"));
    }
    std::ofstream o(fs::path(out_dir) / "series.csv");
    for (std::size_t c = 0; c < heads.size(); ++c) o << (c ? "," : "") << heads[c];
    o << "\n" << std::setprecision(10);
    const std::size_t rows = cols.empty() ? 0 : cols[0].size();
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < cols.size(); ++c) o << (c ? "," : "") << (r < cols[c].size() ? cols[c][r] : NAN);
      o << "\n";
    }
    sum.series_rows = rows;
    sum.series_columns = cols.size();
  }

  // Views of one snapshot.
  const auto snaps = h5::exists(file, layout::kSnapshots) ? h5::list(file, layout::kSnapshots) : std::vector<std::string>{};
  std::size_t count = 0;
  for (const auto& s : snaps) count += !s.empty() && std::isdigit(static_cast<unsigned char>(s[0]));
  if (count == 0) throw Error(path + ": no snapshots to draw");
  const std::size_t k = snapshot < 0 ? count - 1 : static_cast<std::size_t>(snapshot);
  if (k >= count) throw Error(path + ": snapshot " + std::to_string(k) + " does not exist (" + std::to_string(count) + " snapshots)");
  sum.snapshot = k;
  sum.snapshots = count;
  h5::Id shapes = h5::open_group(file, layout::kShapes);
  const auto topo = h5::read_dataset<std::int64_t>(shapes, "xdmf_topology");
  const auto face_body = h5::read_dataset<std::int64_t>(shapes, "face_body");
  const std::string gk = std::string(layout::kSnapshots) + "/" + std::to_string(k);
  const std::string g0 = std::string(layout::kSnapshots) + "/0";
  h5::Id snap = h5::open_group(file, gk);
  if (!h5::exists(snap, "vertices")) throw Error(path + ": snapshot " + std::to_string(k) + " has no vertices (output.vertices = false)");
  sum.snapshot_time = h5::read_attr_double(snap, "time");
  const auto verts = h5::read_dataset<double>(snap, "vertices");
  h5::Id snap0 = h5::open_group(file, g0);
  const auto x0 = h5::read_dataset<double>(snap0, "x");
  const auto xk = h5::read_dataset<double>(snap, "x");
  const std::size_t nb = xk.size() / 3;
  sum.bodies = nb;
  std::vector<char> fixed(nb, 0);
  for (std::size_t b = 0; b < nb; ++b) {
    fixed[b] = x0[3 * b] == xk[3 * b] && x0[3 * b + 1] == xk[3 * b + 1] && x0[3 * b + 2] == xk[3 * b + 2];
    sum.fixed_bodies += fixed[b];
  }
  std::ofstream side(fs::path(out_dir) / "side.dat"), top(fs::path(out_dir) / "top.dat"),
      side_f(fs::path(out_dir) / "side_fixed.dat"), top_f(fs::path(out_dir) / "top_fixed.dat");
  for (auto* o : {&side, &top, &side_f, &top_f}) *o << std::setprecision(7) << "# x z|y of face polygons, snapshot " << k << "\n";
  std::size_t pos = 0, face = 0;
  std::vector<Vec3> poly;
  while (pos < topo.size()) {
    const std::int64_t n = topo[pos + 1];
    poly.clear();
    for (std::int64_t j = 0; j < n; ++j) {
      const std::size_t v = static_cast<std::size_t>(topo[pos + 2 + j]);
      poly.emplace_back(verts[3 * v], verts[3 * v + 1], verts[3 * v + 2]);
    }
    pos += 2 + static_cast<std::size_t>(n);
    const std::size_t b = static_cast<std::size_t>(face_body[face++]);
    Vec3 nrm = Vec3::Zero();
    for (std::size_t j = 0; j < poly.size(); ++j) nrm += poly[j].cross(poly[(j + 1) % poly.size()]);
    std::ofstream& os = fixed[b] ? side_f : side;
    std::ofstream& ot = fixed[b] ? top_f : top;
    if (nrm.y() < 0.0) {
      for (const auto& p : poly) os << p.x() << " " << p.z() << "\n";
      os << poly[0].x() << " " << poly[0].z() << "\n\n";
    }
    if (nrm.z() > 0.0) {
      for (const auto& p : poly) ot << p.x() << " " << p.y() << "\n";
      ot << poly[0].x() << " " << poly[0].y() << "\n\n";
    }
  }
  return sum;
}

}  // namespace ridgedem::io
