// ridgedem/io/checkpoint.cpp — checkpoint files (see checkpoint.hpp). Every double is stored as IEEE float64,
// so reading back gives the same bits.
#include "io/checkpoint.hpp"

#include <cstring>
#include <filesystem>
#include <type_traits>

#include "core/build_info.hpp"
#include "core/error.hpp"
#include "io/hdf5_file.hpp"

namespace ridgedem::io {
namespace {

constexpr int kCheckpointVersion = 1;
constexpr const char* kKind = "ridgedem checkpoint";

std::vector<double> flat3(const std::vector<Vec3>& a) {
  std::vector<double> out(3 * a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) out[3 * i + c] = a[i][c];
  return out;
}
std::vector<Vec3> unflat3(const std::vector<double>& a) {
  std::vector<Vec3> out(a.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
  return out;
}
void write3(hid_t g, const std::string& name, const std::vector<Vec3>& a) {
  h5::write_dataset(g, name, flat3(a).data(), {static_cast<hsize_t>(a.size()), 3});
}
std::vector<Vec3> read3(hid_t g, const std::string& name) { return unflat3(h5::read_dataset<double>(g, name)); }

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& cp) {
  const std::string tmp = path + ".tmp";
  {
    h5::Id f = h5::create_file(tmp);
    h5::write_attr(f, "kind", kKind);
    h5::write_attr(f, "checkpoint_version", kCheckpointVersion);
    h5::write_attr(f, "ridgedem_version", build_info::version());
    h5::write_attr(f, "commit", build_info::commit());
    h5::write_attr(f, "case_source", cp.case_source);
    h5::write_attr(f, "base_dir", cp.base_dir);
    h5::write_attr(f, "result_path", cp.result_path);
    h5::write_attr(f, "run_token", cp.run_token);
    h5::write_attr(f, "threads", cp.threads);
    h5::write_attr(f, "wall_time_s", cp.wall_time_s);
    h5::write_attr(f, "reason", cp.reason);
    h5::write_string_dataset(f, "case_text", cp.case_text);

    const ParticleState& s = cp.state;
    const hsize_t n = s.size();
    {
      h5::Id g = h5::create_group(f, "state");
      write3(g, "x", s.x);
      std::vector<double> q(4 * n);
      for (std::size_t i = 0; i < n; ++i) {
        q[4 * i] = s.q[i].w(); q[4 * i + 1] = s.q[i].x(); q[4 * i + 2] = s.q[i].y(); q[4 * i + 3] = s.q[i].z();
      }
      h5::write_dataset(g, "q", q.data(), {n, 4});
      write3(g, "v", s.v);
      write3(g, "omega", s.omega);
      h5::write_dataset(g, "mass", s.mass);
      write3(g, "inertia", s.inertia);
      h5::write_dataset(g, "shape", s.shape);
      std::vector<std::uint8_t> motion(n);
      for (std::size_t i = 0; i < n; ++i) motion[i] = static_cast<std::uint8_t>(s.motion[i]);
      h5::write_dataset(g, "motion", motion);
      write3(g, "force", s.force);
      write3(g, "torque", s.torque);
    }
    {
      const auto& sim = cp.sim;
      h5::Id g = h5::create_group(f, "integrator");
      h5::write_attr(g, "time", sim.time);
      h5::write_attr(g, "step", sim.step);
      h5::write_attr(g, "dt", sim.dt);
      h5::write_attr(g, "work_in", sim.work_in);
      write3(g, "angular_momentum", sim.angular_momentum);
      h5::write_attr(g, "drag_has_previous", std::int64_t{sim.drag.has_previous ? 1 : 0});
      h5::write_attr(g, "drag_dissipated", sim.drag.dissipated);
      write3(g, "drag_force", sim.drag.force);
      write3(g, "drag_torque", sim.drag.torque);
      // The guard's records are plain doubles; stored as raw bytes so the checkpoint follows the struct.
      using Record = integrate::InstabilityGuard::Record;
      static_assert(std::is_trivially_copyable_v<Record>);
      std::vector<std::uint8_t> gh(sim.guard_history.size() * sizeof(Record));
      for (std::size_t i = 0; i < sim.guard_history.size(); ++i)
        std::memcpy(gh.data() + i * sizeof(Record), &sim.guard_history[i], sizeof(Record));
      h5::write_dataset(g, "guard_history", gh);
      h5::write_attr(g, "guard_record_size", static_cast<std::int64_t>(sizeof(Record)));
    }
    {
      h5::Id g = h5::create_group(f, "terms");
      h5::write_attr(g, "count", static_cast<std::int64_t>(cp.terms.size()));
      for (std::size_t i = 0; i < cp.terms.size(); ++i) {
        const std::string name = std::to_string(i);
        h5::write_dataset(g, name, cp.terms[i].blob);
        h5::Id d(H5Dopen2(g, name.c_str(), H5P_DEFAULT));
        h5::write_attr(d, "name", cp.terms[i].name);
      }
    }
    {
      h5::Id g = h5::create_group(f, "output");
      h5::write_attr(g, "next_series", cp.next_series);
      h5::write_attr(g, "next_snapshot", cp.next_snapshot);
      h5::write_dataset(g, "snapshot_times", cp.snapshot_times);
      h5::Id sg = h5::create_group(g, "series");
      h5::write_attr(sg, "count", static_cast<std::int64_t>(cp.series.size()));
      for (std::size_t c = 0; c < cp.series.size(); ++c) {
        const std::string name = std::to_string(c);
        h5::write_dataset(sg, name, cp.series[c].values);
        h5::Id d(H5Dopen2(sg, name.c_str(), H5P_DEFAULT));
        h5::write_attr(d, "name", cp.series[c].name);
        h5::write_attr(d, "unit", cp.series[c].unit);
      }
    }
    if (H5Fflush(f, H5F_SCOPE_GLOBAL) < 0) throw Error("HDF5: cannot flush " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

Checkpoint read_checkpoint(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error("checkpoint " + path + " not found");
  h5::Id f = h5::open_file(path);
  if (!h5::has_attr(f, "kind") || h5::read_attr_string(f, "kind") != kKind)
    throw Error(path + " is not a ridgedem checkpoint");
  if (h5::read_attr_int(f, "checkpoint_version") != kCheckpointVersion)
    throw Error(path + ": checkpoint version " + std::to_string(h5::read_attr_int(f, "checkpoint_version")) +
                " is not the version this build reads (" + std::to_string(kCheckpointVersion) + ")");
  Checkpoint cp;
  cp.case_source = h5::read_attr_string(f, "case_source");
  cp.base_dir = h5::read_attr_string(f, "base_dir");
  cp.result_path = h5::read_attr_string(f, "result_path");
  cp.run_token = h5::read_attr_uint(f, "run_token");
  cp.threads = static_cast<int>(h5::read_attr_int(f, "threads"));
  cp.wall_time_s = h5::read_attr_double(f, "wall_time_s");
  cp.reason = h5::read_attr_string(f, "reason");
  cp.case_text = h5::read_string_dataset(f, "case_text");
  {
    h5::Id g = h5::open_group(f, "state");
    ParticleState& s = cp.state;
    s.x = read3(g, "x");
    const auto q = h5::read_dataset<double>(g, "q");
    s.q.resize(q.size() / 4);
    for (std::size_t i = 0; i < s.q.size(); ++i) s.q[i] = Quat(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
    s.v = read3(g, "v");
    s.omega = read3(g, "omega");
    s.mass = h5::read_dataset<double>(g, "mass");
    s.inertia = read3(g, "inertia");
    s.shape = h5::read_dataset<std::int32_t>(g, "shape");
    for (auto m : h5::read_dataset<std::uint8_t>(g, "motion")) s.motion.push_back(static_cast<Motion>(m));
    s.force = read3(g, "force");
    s.torque = read3(g, "torque");
    const std::size_t n = s.x.size();
    if (s.q.size() != n || s.v.size() != n || s.omega.size() != n || s.mass.size() != n || s.inertia.size() != n ||
        s.shape.size() != n || s.motion.size() != n || s.force.size() != n || s.torque.size() != n)
      throw Error(path + ": inconsistent particle arrays");
  }
  {
    h5::Id g = h5::open_group(f, "integrator");
    auto& sim = cp.sim;
    sim.time = h5::read_attr_double(g, "time");
    sim.step = h5::read_attr_int(g, "step");
    sim.dt = h5::read_attr_double(g, "dt");
    sim.work_in = h5::read_attr_double(g, "work_in");
    sim.angular_momentum = read3(g, "angular_momentum");
    sim.drag.has_previous = h5::read_attr_int(g, "drag_has_previous") != 0;
    sim.drag.dissipated = h5::read_attr_double(g, "drag_dissipated");
    sim.drag.force = read3(g, "drag_force");
    sim.drag.torque = read3(g, "drag_torque");
    using Record = integrate::InstabilityGuard::Record;
    if (h5::read_attr_int(g, "guard_record_size") != static_cast<std::int64_t>(sizeof(Record)))
      throw Error(path + ": written by a build with another instability-guard record");
    const auto gh = h5::read_dataset<std::uint8_t>(g, "guard_history");
    for (std::size_t i = 0; i + sizeof(Record) <= gh.size(); i += sizeof(Record)) {
      Record r;
      std::memcpy(&r, gh.data() + i, sizeof(Record));
      sim.guard_history.push_back(r);
    }
  }
  {
    h5::Id g = h5::open_group(f, "terms");
    const auto count = h5::read_attr_int(g, "count");
    for (std::int64_t i = 0; i < count; ++i) {
      const std::string name = std::to_string(i);
      TermHistory t;
      t.blob = h5::read_dataset<std::uint8_t>(g, name);
      h5::Id d(H5Dopen2(g, name.c_str(), H5P_DEFAULT));
      t.name = h5::read_attr_string(d, "name");
      cp.terms.push_back(std::move(t));
    }
  }
  {
    h5::Id g = h5::open_group(f, "output");
    cp.next_series = h5::read_attr_int(g, "next_series");
    cp.next_snapshot = h5::read_attr_int(g, "next_snapshot");
    cp.snapshot_times = h5::read_dataset<double>(g, "snapshot_times");
    h5::Id sg = h5::open_group(g, "series");
    const auto count = h5::read_attr_int(sg, "count");
    for (std::int64_t c = 0; c < count; ++c) {
      const std::string name = std::to_string(c);
      SeriesColumn col;
      col.values = h5::read_dataset<double>(sg, name);
      h5::Id d(H5Dopen2(sg, name.c_str(), H5P_DEFAULT));
      col.name = h5::read_attr_string(d, "name");
      col.unit = h5::read_attr_string(d, "unit");
      cp.series.push_back(std::move(col));
    }
  }
  return cp;
}

}  // namespace ridgedem::io
