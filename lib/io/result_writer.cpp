// ridgedem/io/result_writer.cpp — HDF5 result file + XDMF (see result_writer.hpp and result_layout.hpp).
#include "io/result_writer.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/build_info.hpp"
#include "core/error.hpp"
#include "io/hdf5_file.hpp"
#include "io/result_layout.hpp"
#include "scene/case_schema.hpp"

namespace ridgedem::io {
namespace fs = std::filesystem;

struct ResultWriter::Impl {
  std::string final_path, part_path;
  h5::Id file;
  std::vector<SeriesColumn> columns;
  std::vector<double> snapshot_times;
  bool write_vertices = true, write_xdmf = true;
  std::uint64_t token = 0;
  std::size_t n_bodies = 0;
  std::int64_t n_world_vertices = 0, n_world_faces = 0, topology_length = 0;
  std::vector<std::int64_t> body_vertex_offset;  // N+1
};

namespace {

/// Shape table and XDMF topology; also fills the world-vertex bookkeeping of impl.
void write_shapes(h5::Id& file, const std::vector<geometry::ConvexPolyhedron>& shapes,
                  const std::vector<std::int32_t>& shape_of_body, std::int64_t& n_world_vertices,
                  std::int64_t& n_world_faces, std::int64_t& topology_length, std::vector<std::int64_t>& body_voff,
                  bool write) {
  std::vector<double> verts;
  std::vector<std::int64_t> faces, face_off{0}, shape_voff{0}, shape_foff{0};
  for (const auto& s : shapes) {
    const std::int64_t base = shape_voff.back();
    for (int i = 0; i < s.num_vertices(); ++i)
      for (int c = 0; c < 3; ++c) verts.push_back(s.vertex(i)[c]);
    for (int f = 0; f < s.num_faces(); ++f) {
      for (int k = 0; k < s.face_size(f); ++k) faces.push_back(base + s.face_vertex(f, k));
      face_off.push_back(static_cast<std::int64_t>(faces.size()));
    }
    shape_voff.push_back(base + s.num_vertices());
    shape_foff.push_back(shape_foff.back() + s.num_faces());
  }
  std::vector<std::int64_t> topo, face_body;
  body_voff.assign(1, 0);
  n_world_faces = 0;
  for (std::size_t b = 0; b < shape_of_body.size(); ++b) {
    const auto& s = shapes.at(static_cast<std::size_t>(shape_of_body[b]));
    const std::int64_t base = body_voff.back();
    for (int f = 0; f < s.num_faces(); ++f) {
      topo.push_back(3);  // XDMF cell type: Polygon
      topo.push_back(s.face_size(f));
      for (int k = 0; k < s.face_size(f); ++k) topo.push_back(base + s.face_vertex(f, k));
      face_body.push_back(static_cast<std::int64_t>(b));
      ++n_world_faces;
    }
    body_voff.push_back(base + s.num_vertices());
  }
  n_world_vertices = body_voff.back();
  topology_length = static_cast<std::int64_t>(topo.size());
  if (!write) return;
  h5::Id g = h5::create_group(file, layout::kShapes);
  h5::write_dataset(g, "vertices", verts.data(), {static_cast<hsize_t>(verts.size() / 3), 3});
  h5::write_dataset(g, "faces", faces);
  h5::write_dataset(g, "face_offsets", face_off);
  h5::write_dataset(g, "shape_vertex_offsets", shape_voff);
  h5::write_dataset(g, "shape_face_offsets", shape_foff);
  h5::write_dataset(g, "shape_of_body", shape_of_body);
  h5::write_dataset(g, "body_vertex_offsets", body_voff);
  h5::write_dataset(g, "xdmf_topology", topo);
  h5::write_dataset(g, "face_body", face_body);
}

std::vector<double> flatten(const std::vector<Vec3>& a) {
  std::vector<double> out(3 * a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) out[3 * i + c] = a[i][c];
  return out;
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
    if (!o) throw Error("cannot write " + tmp);
    o << text;
    if (!o) throw Error("cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

}  // namespace

ResultWriter::ResultWriter(const std::string& final_path, const std::vector<geometry::ConvexPolyhedron>& shapes,
                           const std::vector<std::int32_t>& shape_of_body, std::vector<SeriesColumn> columns,
                           bool write_vertices, bool write_xdmf, std::uint64_t run_token)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.final_path = final_path;
  m.part_path = partial_path(final_path);
  m.columns = std::move(columns);
  m.write_vertices = write_vertices;
  m.write_xdmf = write_xdmf && write_vertices;
  m.token = run_token;
  m.n_bodies = shape_of_body.size();
  m.file = h5::create_file(m.part_path);
  h5::write_attr(m.file, "run_token", m.token);
  h5::write_attr(m.file, "complete", std::int64_t{0});
  write_shapes(m.file, shapes, shape_of_body, m.n_world_vertices, m.n_world_faces, m.topology_length,
               m.body_vertex_offset, true);
  h5::create_group(m.file, layout::kSnapshots);
}

ResultWriter::~ResultWriter() = default;

void ResultWriter::write_snapshot(const SnapshotView& s) {
  Impl& m = *impl_;
  const std::string name = std::string(layout::kSnapshots) + "/" + std::to_string(m.snapshot_times.size());
  h5::Id g = h5::create_group(m.file, name);
  h5::write_attr(g, "time", s.time);
  h5::write_attr(g, "step", s.step);
  const hsize_t n = s.x->size();
  h5::write_dataset(g, "x", flatten(*s.x).data(), {n, 3});
  std::vector<double> q(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Quat& qi = (*s.q)[i];
    q[4 * i] = qi.w(); q[4 * i + 1] = qi.x(); q[4 * i + 2] = qi.y(); q[4 * i + 3] = qi.z();
  }
  h5::write_dataset(g, "q", q.data(), {n, 4});
  h5::write_dataset(g, "v", flatten(*s.v).data(), {n, 3});
  h5::write_dataset(g, "omega", flatten(*s.omega).data(), {n, 3});
  if (m.write_vertices && s.world) {
    std::vector<double> verts;
    verts.reserve(3 * static_cast<std::size_t>(m.n_world_vertices));
    for (const auto& p : *s.world)
      for (int i = 0; i < p.num_vertices(); ++i)
        for (int c = 0; c < 3; ++c) verts.push_back(p.vertex(i)[c]);
    h5::write_dataset(g, "vertices", verts.data(), {static_cast<hsize_t>(verts.size() / 3), 3});
  }
  if (s.beam_state) {
    h5::write_dataset(g, "beam_state", s.beam_state->data(), {static_cast<hsize_t>(s.beam_state->size())});
    if (s.beam_damage)
      h5::write_dataset(g, "beam_damage", s.beam_damage->data(), {static_cast<hsize_t>(s.beam_damage->size())});
  }
  m.snapshot_times.push_back(s.time);
}

void ResultWriter::write_group(const GroupData& gd) {
  Impl& m = *impl_;
  if (h5::exists(m.file, gd.path)) h5::remove(m.file, gd.path);
  // Create the parents one by one.
  std::string partial;
  std::size_t pos = 1;
  while ((pos = gd.path.find('/', pos)) != std::string::npos) {
    partial = gd.path.substr(0, pos);
    if (!h5::exists(m.file, partial)) h5::create_group(m.file, partial);
    ++pos;
  }
  h5::Id g = h5::create_group(m.file, gd.path);
  for (const auto& [k, v] : gd.attrs) h5::write_attr(g, k, v);
  for (const auto& d : gd.datasets) {
    std::vector<hsize_t> dims(d.dims.begin(), d.dims.end());
    if (dims.empty()) dims = {static_cast<hsize_t>(d.values.size())};
    h5::write_dataset(g, d.name, d.values.data(), dims);
    if (!d.unit.empty()) {
      h5::Id ds(H5Dopen2(g, d.name.c_str(), H5P_DEFAULT));
      h5::write_attr(ds, "unit", d.unit);
    }
  }
}

void ResultWriter::discard() {
  impl_->file.reset();
  std::error_code ec;
  fs::remove(impl_->part_path, ec);
}

std::string ResultWriter::xdmf_path(const std::string& final_path) {
  fs::path p(final_path);
  p.replace_extension(".xdmf");
  return p.string();
}

void ResultWriter::finish(const RunMeta& meta, double wall_time_s, std::int64_t steps, double dt) {
  Impl& m = *impl_;
  {
    h5::Id g = h5::exists(m.file, layout::kMeta) ? h5::open_group(m.file, layout::kMeta)
                                                 : h5::create_group(m.file, layout::kMeta);
    h5::write_attr(g, "layout_version", layout::kLayoutVersion);
    h5::write_attr(g, "ridgedem_version", build_info::version());
    h5::write_attr(g, "commit", build_info::commit());
    h5::write_attr(g, "seed", meta.seed);
    h5::write_attr(g, "threads", meta.threads);
    h5::write_attr(g, "wall_time_s", wall_time_s);
    h5::write_attr(g, "case_text", meta.case_text);
    h5::write_attr(g, "case_name", meta.case_name);
    h5::write_attr(g, "case_source", meta.case_source);
    h5::write_attr(g, "lambda", meta.lambda);
    h5::write_attr(g, "set", meta.set);
    h5::write_attr(g, "steps", steps);
    h5::write_attr(g, "dt", dt);
    h5::write_attr(g, "run_token", m.token);
    for (const auto& [k, v] : meta.extra) h5::write_attr(g, k, v);
  }
  {
    h5::Id g = h5::exists(m.file, layout::kSeries) ? h5::open_group(m.file, layout::kSeries)
                                                   : h5::create_group(m.file, layout::kSeries);
    for (const auto& c : m.columns) {
      h5::write_dataset(g, c.name, c.values);
      h5::Id d(H5Dopen2(g, c.name.c_str(), H5P_DEFAULT));
      h5::write_attr(d, "unit", c.unit);
    }
  }
  {
    h5::Id g = h5::open_group(m.file, layout::kSnapshots);
    h5::write_attr(g, "count", static_cast<std::int64_t>(m.snapshot_times.size()));
    h5::write_dataset(g, "times", m.snapshot_times);
  }
  h5::write_attr(m.file, "complete", std::int64_t{1});
  if (H5Fflush(m.file, H5F_SCOPE_GLOBAL) < 0) throw Error("HDF5: cannot flush " + m.part_path);
  m.file.reset();
  fs::rename(m.part_path, m.final_path);

  if (!m.write_xdmf) return;
  const std::string h5name = xml_escape(fs::path(m.final_path).filename().string());
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"" << xml_escape(meta.case_name.empty() ? "bodies" : meta.case_name)
    << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < m.snapshot_times.size(); ++k) {
    const std::string snap = h5name + ":" + layout::kSnapshots + "/" + std::to_string(k);
    x << "   <Grid Name=\"snapshot " << k << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << scene::format_number(m.snapshot_times[k]) << "\"/>\n"
      << "    <Topology TopologyType=\"Mixed\" NumberOfElements=\"" << m.n_world_faces << "\">\n"
      << "     <DataItem Dimensions=\"" << m.topology_length
      << "\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">" << h5name << ":" << layout::kShapes
      << "/xdmf_topology</DataItem>\n    </Topology>\n"
      << "    <Geometry GeometryType=\"XYZ\">\n     <DataItem Dimensions=\"" << m.n_world_vertices
      << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << snap << "/vertices</DataItem>\n"
      << "    </Geometry>\n"
      << "    <Attribute Name=\"body\" AttributeType=\"Scalar\" Center=\"Cell\">\n     <DataItem Dimensions=\""
      << m.n_world_faces << "\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">" << h5name << ":"
      << layout::kShapes << "/face_body</DataItem>\n    </Attribute>\n   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  write_text_atomically(xdmf_path(m.final_path), x.str());
}

std::string hdf5_library_version() { return h5::library_version(); }

}  // namespace ridgedem::io
