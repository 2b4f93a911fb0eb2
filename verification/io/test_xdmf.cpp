// Rung `io` — the XDMF beside a result describes the HDF5 file exactly (issue 12).
//
// Claims, for a [[floe]] driven into a fixed [[body]] pier (beams, breakage) and for a small [ridging] scene:
//  (1) Every DataItem names a dataset of the HDF5 file beside it whose shape is the DataItem's Dimensions (same
//      rank, same extents) and whose type is its NumberType and Precision (Int ↔ integer, Float ↔ floating
//      point, Precision = bytes). XDMF readers take Dimensions as the shape to read; ParaView's Xdmf3 readers
//      abort on a rank mismatch.
//  (2) Each grid's Topology lists NumberOfElements polygon cells ("Mixed": type 3, vertex count, vertex ids)
//      whose ids index the rows of the grid's Geometry; every cell attribute has NumberOfElements rows, a
//      Vector attribute 3 columns.
//  (3) The temporal collection has one grid per snapshot with the snapshot's time, bit for bit.
//  (4) The fields users colour by are there and are what they say: body, floe (the [[floe]] index, −1 for the
//      pier; for ridging 0 ice, 1 rigid floe, 2 side floes, 3 pusher strip), velocity (v of the cell's body),
//      damage_max and damage_mean (largest and mean D of the beams ending at the cell's body, recomputed here
//      from /beams and beam_damage). Values are copies, so they are compared exactly.
// The check parses the XDMF text with regular expressions: the writer emits one element per line and no
// comments, which is all this test relies on.
#include <hdf5.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "io/hdf5_file.hpp"
#include "io/result_layout.hpp"
#include "run/run_case.hpp"

using namespace ridgedem;
namespace fs = std::filesystem;
namespace h5 = ridgedem::io::h5;

namespace {

struct Item {
  std::vector<hsize_t> dims;
  std::string type, path;
  int precision = 0;
};

std::string attr(const std::string& tag, const std::string& name) {
  const std::regex re(name + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(tag, m, re) ? m[1].str() : std::string();
}

std::vector<hsize_t> parse_dims(const std::string& s) {
  std::istringstream in(s);
  std::vector<hsize_t> d;
  for (hsize_t v; in >> v;) d.push_back(v);
  return d;
}

/// Checks claim (1) for one DataItem and returns it; `h5name` must be the file beside the XDMF.
Item check_item(const std::string& tag, const std::string& content, hid_t file, const std::string& h5name) {
  Item it;
  it.dims = parse_dims(attr(tag, "Dimensions"));
  it.type = attr(tag, "NumberType");
  it.precision = std::stoi(attr(tag, "Precision"));
  REQUIRE(attr(tag, "Format") == "HDF");
  const auto colon = content.find(':');
  REQUIRE(colon != std::string::npos);
  CHECK(content.substr(0, colon) == h5name);  // relative: the pair can be moved together
  it.path = content.substr(colon + 1);
  INFO("DataItem " << content);
  REQUIRE(h5::exists(file, it.path));
  h5::Id ds(H5Dopen2(file, it.path.c_str(), H5P_DEFAULT));
  h5::Id space(H5Dget_space(ds));
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> shape(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space, shape.data(), nullptr);
  CHECK(shape == it.dims);
  const hid_t t = H5Dget_type(ds);
  const H5T_class_t cls = H5Tget_class(t);
  CHECK(static_cast<int>(H5Tget_size(t)) == it.precision);
  CHECK(((it.type == "Int" && cls == H5T_INTEGER) || (it.type == "Float" && cls == H5T_FLOAT)));
  H5Tclose(t);
  return it;
}

struct Grid {
  double time = 0;
  std::int64_t elements = 0;
  Item topology, geometry;
  std::map<std::string, std::pair<std::string, Item>> attributes;  // name -> (AttributeType, item)
};

/// Parses the writer's XDMF (one element per line) and checks every DataItem against the HDF5 file.
std::vector<Grid> read_xdmf(const fs::path& xdmf, hid_t file, const std::string& h5name) {
  std::ifstream in(xdmf);
  REQUIRE(in);
  const std::regex item_re("<DataItem([^>]*)>([^<]*)</DataItem>");
  std::vector<Grid> grids;
  std::string line, where, attr_name, attr_type;
  bool in_collection = false;
  while (std::getline(in, line)) {
    std::smatch m;
    if (line.find("CollectionType=\"Temporal\"") != std::string::npos) {
      in_collection = true;
    } else if (line.find("GridType=\"Uniform\"") != std::string::npos) {
      REQUIRE(in_collection);
      grids.emplace_back();
    } else if (line.find("<Time ") != std::string::npos) {
      grids.back().time = std::stod(attr(line, "Value"));
    } else if (line.find("<Topology ") != std::string::npos) {
      REQUIRE(attr(line, "TopologyType") == "Mixed");
      grids.back().elements = std::stoll(attr(line, "NumberOfElements"));
      where = "topology";
    } else if (line.find("<Geometry ") != std::string::npos) {
      REQUIRE(attr(line, "GeometryType") == "XYZ");
      where = "geometry";
    } else if (line.find("<Attribute ") != std::string::npos) {
      CHECK(attr(line, "Center") == "Cell");
      attr_name = attr(line, "Name");
      attr_type = attr(line, "AttributeType");
      where = "attribute";
    } else if (std::regex_search(line, m, item_re)) {
      const Item it = check_item(m[1].str(), m[2].str(), file, h5name);
      if (where == "topology") grids.back().topology = it;
      else if (where == "geometry") grids.back().geometry = it;
      else grids.back().attributes[attr_name] = {attr_type, it};
    }
  }
  return grids;
}

fs::path run_case_text(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("ridgedem_xdmf_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "case.toml") << text;
  run::RunOptions opt;
  opt.case_path = (dir / "case.toml").string();
  opt.out_path = (dir / (name + ".h5")).string();
  opt.threads = 1;
  const run::RunReport rep = run::run_case(opt);
  INFO(rep.message);
  REQUIRE(rep.status == run::RunReport::Status::completed);
  return opt.out_path;
}

/// Claims (1)–(4) for one result (`damaged`: some beam must have softened); returns the per-body floe ids it holds.
std::vector<std::int32_t> check_result(const fs::path& result, bool beams, bool damaged) {
  const fs::path xdmf = fs::path(result).replace_extension(".xdmf");
  h5::Id f = h5::open_file(result.string());
  const std::vector<Grid> grids = read_xdmf(xdmf, f, result.filename().string());
  const auto times = h5::read_dataset<double>(f, std::string(io::layout::kSnapshots) + "/times");
  REQUIRE(times.size() >= 2);
  REQUIRE(grids.size() == times.size());
  h5::Id shapes = h5::open_group(f, io::layout::kShapes);
  const auto topo = h5::read_dataset<std::int64_t>(shapes, "xdmf_topology");
  const auto face_body = h5::read_dataset<std::int64_t>(shapes, "face_body");
  const auto body_floe = h5::read_dataset<std::int32_t>(shapes, "body_floe");
  const auto face_floe = h5::read_dataset<std::int32_t>(shapes, "face_floe");
  REQUIRE(face_floe.size() == face_body.size());
  for (std::size_t c = 0; c < face_body.size(); ++c) REQUIRE(face_floe[c] == body_floe.at(face_body[c]));
  std::vector<double> bi, bj;
  if (beams) {
    h5::Id b = h5::open_group(f, io::layout::kBeams);
    bi = h5::read_dataset<double>(b, "i");
    bj = h5::read_dataset<double>(b, "j");
  }
  double damage_seen = 0.0;
  for (std::size_t k = 0; k < grids.size(); ++k) {
    const Grid& g = grids[k];
    INFO("snapshot " << k);
    CHECK(g.time == times[k]);
    // (2) the polygon list: NumberOfElements cells over the geometry's rows.
    REQUIRE(g.geometry.dims.size() == 2);
    REQUIRE(g.geometry.dims[1] == 3);
    std::int64_t cells = 0;
    std::size_t p = 0;
    bool ids_ok = true;
    while (p + 1 < topo.size()) {
      REQUIRE(topo[p] == 3);  // XDMF Polygon
      const std::int64_t n = topo[p + 1];
      REQUIRE(n >= 3);
      for (std::int64_t q = 0; q < n; ++q) {
        const std::int64_t id = topo.at(p + 2 + q);
        ids_ok = ids_ok && id >= 0 && static_cast<hsize_t>(id) < g.geometry.dims[0];
      }
      p += 2 + static_cast<std::size_t>(n);
      ++cells;
    }
    CHECK(p == topo.size());
    CHECK(ids_ok);
    CHECK(cells == g.elements);
    for (const auto& [name, a] : g.attributes) {
      INFO("attribute " << name);
      CHECK(a.second.dims.at(0) == static_cast<hsize_t>(g.elements));
      CHECK(a.second.dims.size() == (a.first == "Vector" ? 2u : 1u));
      if (a.first == "Vector") CHECK(a.second.dims[1] == 3);
    }
    // (4) the fields and their values.
    std::vector<std::string> want = {"body", "floe", "velocity"};
    if (beams) want.insert(want.end(), {"damage_max", "damage_mean"});
    for (const auto& w : want) REQUIRE(g.attributes.count(w) == 1);
    const std::string snap = std::string(io::layout::kSnapshots) + "/" + std::to_string(k);
    const auto v = h5::read_dataset<double>(f, snap + "/v");
    const auto fv = h5::read_dataset<double>(f, g.attributes.at("velocity").second.path);
    for (std::size_t c = 0; c < face_body.size(); ++c)
      for (int d = 0; d < 3; ++d) REQUIRE(fv[3 * c + d] == v[3 * face_body[c] + d]);
    if (!beams) continue;
    const auto dmg = h5::read_dataset<double>(f, snap + "/beam_damage");
    REQUIRE(dmg.size() == bi.size());
    const std::size_t nbody = body_floe.size();
    std::vector<double> dmax(nbody, 0.0), dsum(nbody, 0.0), cnt(nbody, 0.0);
    for (std::size_t b = 0; b < dmg.size(); ++b)
      for (const double e : {bi[b], bj[b]}) {
        const auto i = static_cast<std::size_t>(e);
        dmax[i] = std::max(dmax[i], dmg[b]);
        dsum[i] += dmg[b];
        cnt[i] += 1.0;
      }
    const auto fmax = h5::read_dataset<double>(f, g.attributes.at("damage_max").second.path);
    const auto fmean = h5::read_dataset<double>(f, g.attributes.at("damage_mean").second.path);
    for (std::size_t c = 0; c < face_body.size(); ++c) {
      const auto i = static_cast<std::size_t>(face_body[c]);
      REQUIRE(fmax[c] == dmax[i]);
      // the mean is a sum in beam order divided by the count: the same operations, so the same bits
      REQUIRE(fmean[c] == (cnt[i] > 0 ? dsum[i] / cnt[i] : 0.0));
      damage_seen = std::max(damage_seen, fmax[c]);
    }
  }
  if (damaged) CHECK(damage_seen > 0.0);  // the floe is damaged: the field is not trivially zero
  return body_floe;
}

}  // namespace

TEST_CASE("XDMF of a [[floe]] hitting a pier matches its HDF5 file and carries the colour fields", "[io][xdmf]") {
  const fs::path r = run_case_text("floe", R"(
[run]
dt = "auto"
duration = 0.3
seed = 5

[[floe]]
name = "f"
length = 1.2
width = 0.8
thickness = 0.1
cell_size = 0.15
E = 27e6
sigma_f = 10e3
position = [-1.25, -0.4, 0.0]
velocity = [0.4, 0.0, 0.0]

[[body]]
shape = "box"
size = [0.2, 0.2, 0.6]
motion = "fixed"

[output]
series_interval = 0.01
snapshot_interval = 0.1
)");
  const auto floe = check_result(r, true, true);
  // The pier belongs to no floe; every cell of the floe is floe 0.
  CHECK(std::count(floe.begin(), floe.end(), -1) == 1);
  CHECK(std::count(floe.begin(), floe.end(), 0) == static_cast<long>(floe.size()) - 1);
  fs::remove_all(r.parent_path());
}

TEST_CASE("XDMF of a small ridging run matches its HDF5 file; floe marks ice, rigid floe, sides, pusher",
          "[io][xdmf]") {
  const fs::path r = run_case_text("ridging", R"(
[run]
dt = "auto"
duration = 0.02
seed = 1

[ridging]
h = 0.095
floe_length = 1.0
floe_width = 0.6
cell_size_ratio = 1.5
velocity = 0.2
rigid_length = 1.0
side_gap = 0.01

[ice]
density = 930.0
E = 27e6
sigma_f = 10e3

[output]
series_interval = 0.01
snapshot_interval = 0.01
)");
  const auto floe = check_result(r, true, false);
  std::map<int, long> count;
  for (int g : floe) ++count[g];
  CHECK(count.count(-1) == 0);  // every body of a ridging scene is in a group
  CHECK(count[1] == 1);         // one rigid floe
  CHECK(count[2] >= 2);         // side floes on both sides
  CHECK(count[3] >= 1);         // the pusher strip
  CHECK(count[0] > count[3]);   // the free deformable ice
  fs::remove_all(r.parent_path());
}
