// ridgedem/io/checkpoint.cpp — checkpoint files (see checkpoint.hpp). Every double is stored as IEEE float64,
// so reading back gives the same bits.
#include "io/checkpoint.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <type_traits>

#include "core/build_info.hpp"
#include "core/error.hpp"
#include "io/hdf5_file.hpp"

namespace ridgedem::io {
namespace {

constexpr int kCheckpointVersion = 3;
constexpr const char* kKind = "ridgedem checkpoint";
constexpr auto kPacked = h5::Storage::packed;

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
  h5::write_dataset(g, name, flat3(a).data(), {static_cast<hsize_t>(a.size()), 3}, kPacked);
}
std::vector<Vec3> read3(hid_t g, const std::string& name) { return unflat3(h5::read_dataset<double>(g, name)); }
void write4(hid_t g, const std::string& name, const std::vector<Quat>& a) {
  std::vector<double> q(4 * a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    q[4 * i] = a[i].w(); q[4 * i + 1] = a[i].x(); q[4 * i + 2] = a[i].y(); q[4 * i + 3] = a[i].z();
  }
  h5::write_dataset(g, name, q.data(), {static_cast<hsize_t>(a.size()), 4}, kPacked);
}
std::vector<Quat> read4(hid_t g, const std::string& name) {
  const auto q = h5::read_dataset<double>(g, name);
  std::vector<Quat> out(q.size() / 4);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Quat(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
  return out;
}
/// Text as a packed byte dataset (so that it carries a checksum too).
void write_text(hid_t g, const std::string& name, const std::string& text) {
  h5::write_dataset(g, name, std::vector<std::uint8_t>(text.begin(), text.end()), kPacked);
}
std::string read_text(hid_t g, const std::string& name) {
  const auto b = h5::read_dataset<std::uint8_t>(g, name);
  return std::string(b.begin(), b.end());
}
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& e : v) s += e + "\n";
  return s;
}
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) v.push_back(line);
  return v;
}

bool finite(const std::vector<Vec3>& a) {
  for (const Vec3& v : a)
    if (!v.allFinite()) return false;
  return true;
}
bool finite(const std::vector<Quat>& a) {
  for (const Quat& q : a)
    if (!q.coeffs().allFinite()) return false;
  return true;
}

void write_snapshot(hid_t parent, const std::string& name, const StateSnapshot& s) {
  h5::Id g = h5::create_group(parent, name);
  h5::write_attr(g, "time", s.time);
  h5::write_attr(g, "step", s.step);
  write3(g, "x", s.x);
  write4(g, "q", s.q);
  write3(g, "v", s.v);
  write3(g, "omega", s.omega);
  h5::write_dataset(g, "beam_state", s.beam_state, kPacked);
  h5::write_dataset(g, "beam_damage", s.beam_damage, kPacked);
}
StateSnapshot read_snapshot(hid_t parent, const std::string& name) {
  h5::Id g = h5::open_group(parent, name);
  StateSnapshot s;
  s.time = h5::read_attr_double(g, "time");
  s.step = h5::read_attr_int(g, "step");
  s.x = read3(g, "x");
  s.q = read4(g, "q");
  s.v = read3(g, "v");
  s.omega = read3(g, "omega");
  s.beam_state = h5::read_dataset<std::uint8_t>(g, "beam_state");
  s.beam_damage = h5::read_dataset<double>(g, "beam_damage");
  return s;
}

void write_group_data(hid_t parent, const std::string& name, const GroupData& gd) {
  h5::Id g = h5::create_group(parent, name);
  write_text(g, "path", gd.path);
  std::vector<std::string> attr_names, ds_names, ds_units;
  std::vector<double> attr_values;
  for (const auto& [k, v] : gd.attrs) {
    attr_names.push_back(k);
    attr_values.push_back(v);
  }
  write_text(g, "attr_names", join(attr_names));
  h5::write_dataset(g, "attr_values", attr_values, kPacked);
  for (std::size_t i = 0; i < gd.datasets.size(); ++i) {
    const auto& d = gd.datasets[i];
    ds_names.push_back(d.name);
    ds_units.push_back(d.unit);
    h5::write_dataset(g, "d" + std::to_string(i), d.values, kPacked);
    h5::write_dataset(g, "dims" + std::to_string(i), d.dims, kPacked);
  }
  write_text(g, "dataset_names", join(ds_names));
  write_text(g, "dataset_units", join(ds_units));
}
GroupData read_group_data(hid_t parent, const std::string& name) {
  h5::Id g = h5::open_group(parent, name);
  GroupData gd;
  gd.path = read_text(g, "path");
  const auto attr_names = split(read_text(g, "attr_names"));
  const auto attr_values = h5::read_dataset<double>(g, "attr_values");
  if (attr_names.size() != attr_values.size()) throw Error("inconsistent group attributes in " + name);
  for (std::size_t i = 0; i < attr_names.size(); ++i) gd.attrs.emplace_back(attr_names[i], attr_values[i]);
  const auto names = split(read_text(g, "dataset_names"));
  auto units = split(read_text(g, "dataset_units"));
  units.resize(names.size());
  for (std::size_t i = 0; i < names.size(); ++i)
    gd.datasets.push_back({names[i], h5::read_dataset<double>(g, "d" + std::to_string(i)),
                           h5::read_dataset<std::uint64_t>(g, "dims" + std::to_string(i)), units[i]});
  return gd;
}

void write_file(const std::string& tmp, const Checkpoint& cp) {
  h5::Id f = h5::create_file(tmp, h5::Format::v110);
  h5::write_attr(f, "kind", kKind);
  h5::write_attr(f, "checkpoint_version", kCheckpointVersion);
  h5::write_attr(f, "ridgedem_version", build_info::version());
  h5::write_attr(f, "commit", build_info::commit());
  h5::write_attr(f, "case_source", cp.case_source);
  h5::write_attr(f, "base_dir", cp.base_dir);
  h5::write_attr(f, "result_name", cp.result_name);
  h5::write_attr(f, "run_token", cp.run_token);
  h5::write_attr(f, "scene_hash", cp.scene_hash);
  h5::write_attr(f, "threads", cp.threads);
  h5::write_attr(f, "wall_time_s", cp.wall_time_s);
  h5::write_attr(f, "reason", cp.reason);
  h5::write_attr(f, "duration", cp.duration);
  h5::write_attr(f, "delta", cp.delta);
  // Progress at a glance (also in /integrator): what `scripts/campaign --status` reads.
  h5::write_attr(f, "time", cp.sim.time);
  h5::write_attr(f, "step", cp.sim.step);
  h5::write_attr(f, "particles", static_cast<std::int64_t>(cp.state.size()));
  write_text(f, "case_text", cp.case_text);
  h5::write_attr(f, "fidelity_changes", cp.fidelity_changes);
  {
    h5::Id g = h5::create_group(f, "state");
    write3(g, "x", cp.state.x);
    write4(g, "q", cp.state.q);
    write3(g, "v", cp.state.v);
    write3(g, "omega", cp.state.omega);
    write3(g, "force", cp.state.force);
    write3(g, "torque", cp.state.torque);
  }
  {
    const auto& sim = cp.sim;
    h5::Id g = h5::create_group(f, "integrator");
    h5::write_attr(g, "time", sim.time);
    h5::write_attr(g, "step", sim.step);
    h5::write_attr(g, "dt", sim.dt);
    h5::write_attr(g, "work_in", sim.work_in);
    h5::write_attr(g, "midpoint_damping", sim.midpoint_damping);
    write3(g, "angular_momentum", sim.angular_momentum);
    h5::write_attr(g, "drag_has_previous", std::int64_t{sim.drag.has_previous ? 1 : 0});
    h5::write_attr(g, "drag_dissipated", sim.drag.dissipated);
    write3(g, "drag_force", sim.drag.force);
    write3(g, "drag_torque", sim.drag.torque);
    // Particles set free during the run (Simulation::release), in release order; the scene is rebuilt with its
    // initial motions, so these are all a restart needs to know about motions.
    h5::write_dataset(g, "released", sim.released, kPacked);
    // The guard's records are plain doubles; stored as raw bytes so the checkpoint follows the struct.
    using Record = integrate::InstabilityGuard::Record;
    static_assert(std::is_trivially_copyable_v<Record>);
    std::vector<std::uint8_t> gh(sim.guard_history.size() * sizeof(Record));
    for (std::size_t i = 0; i < sim.guard_history.size(); ++i)
      std::memcpy(gh.data() + i * sizeof(Record), &sim.guard_history[i], sizeof(Record));
    h5::write_dataset(g, "guard_history", gh, kPacked);
    h5::write_attr(g, "guard_record_size", static_cast<std::int64_t>(sizeof(Record)));
  }
  {
    h5::Id g = h5::create_group(f, "terms");
    h5::write_attr(g, "count", static_cast<std::int64_t>(cp.terms.size()));
    for (std::size_t i = 0; i < cp.terms.size(); ++i) {
      const std::string name = std::to_string(i);
      // As 8-byte words: the terms lay their histories out as aligned doubles, which the shuffle then groups.
      const auto& blob = cp.terms[i].blob;
      std::vector<std::uint64_t> words((blob.size() + 7) / 8, 0);
      if (!blob.empty()) std::memcpy(words.data(), blob.data(), blob.size());
      h5::write_dataset(g, name, words, kPacked);
      h5::Id d(H5Dopen2(g, name.c_str(), H5P_DEFAULT));
      h5::write_attr(d, "name", cp.terms[i].name);
      h5::write_attr(d, "bytes", static_cast<std::int64_t>(blob.size()));
    }
  }
  {
    const RunRecord& r = cp.record;
    h5::Id g = h5::create_group(f, "output");
    h5::write_attr(g, "next_series", r.next_series);
    h5::write_attr(g, "next_snapshot", r.next_snapshot);
    h5::write_attr(g, "next_profile", r.next_profile);
    h5::Id sg = h5::create_group(g, "series");
    h5::write_attr(sg, "count", static_cast<std::int64_t>(r.series.size()));
    for (std::size_t c = 0; c < r.series.size(); ++c) {
      const std::string name = std::to_string(c);
      h5::write_dataset(sg, name, r.series[c].values, kPacked);
      h5::Id d(H5Dopen2(sg, name.c_str(), H5P_DEFAULT));
      h5::write_attr(d, "name", r.series[c].name);
      h5::write_attr(d, "unit", r.series[c].unit);
    }
    h5::Id ng = h5::create_group(g, "snapshots");
    h5::write_attr(ng, "count", static_cast<std::int64_t>(r.snapshots.size()));
    for (std::size_t k = 0; k < r.snapshots.size(); ++k) write_snapshot(ng, std::to_string(k), r.snapshots[k]);
    h5::Id gg = h5::create_group(g, "groups");
    h5::write_attr(gg, "count", static_cast<std::int64_t>(r.groups.size()));
    for (std::size_t k = 0; k < r.groups.size(); ++k) write_group_data(gg, std::to_string(k), r.groups[k]);
  }
  if (H5Fflush(f, H5F_SCOPE_GLOBAL) < 0) throw Error("HDF5: cannot flush " + tmp);
}

}  // namespace

DynamicState dynamic_state(const ParticleState& s) { return {s.x, s.v, s.omega, s.force, s.torque, s.q}; }

void restore_dynamic_state(const DynamicState& d, ParticleState& s) {
  s.x = d.x;
  s.q = d.q;
  s.v = d.v;
  s.omega = d.omega;
  s.force = d.force;
  s.torque = d.torque;
}

void write_checkpoint(const std::string& path, const Checkpoint& cp) {
  const DynamicState& s = cp.state;
  if (!finite(s.x) || !finite(s.q) || !finite(s.v) || !finite(s.omega) || !finite(s.force) || !finite(s.torque) ||
      !finite(cp.sim.angular_momentum))
    throw Error("refusing to write checkpoint " + path + ": the state holds non-finite values (the last checkpoint "
                "on disk, if any, is kept)");
  const std::string tmp = path + ".tmp";
  try {
    write_file(tmp, cp);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::filesystem::rename(tmp, path);
}

Checkpoint read_checkpoint(const std::string& path) {
  namespace fs = std::filesystem;
  if (fs::is_directory(path)) throw Error("checkpoint " + path + " is a directory, not a checkpoint file");
  if (!fs::exists(path)) throw Error("checkpoint " + path + " not found");
  Checkpoint cp;
  try {
    h5::Id f = h5::open_file(path);
    if (!h5::has_attr(f, "kind") || h5::read_attr_string(f, "kind") != kKind)
      throw Error(path + " is not a ridgedem checkpoint");
    if (h5::read_attr_int(f, "checkpoint_version") != kCheckpointVersion)
      throw Error(path + ": checkpoint version " + std::to_string(h5::read_attr_int(f, "checkpoint_version")) +
                  " is not the version this build reads (" + std::to_string(kCheckpointVersion) + ")");
    cp.case_source = h5::read_attr_string(f, "case_source");
    cp.base_dir = h5::read_attr_string(f, "base_dir");
    cp.result_name = h5::read_attr_string(f, "result_name");
    cp.run_token = h5::read_attr_uint(f, "run_token");
    cp.scene_hash = h5::read_attr_uint(f, "scene_hash");
    cp.threads = static_cast<int>(h5::read_attr_int(f, "threads"));
    cp.wall_time_s = h5::read_attr_double(f, "wall_time_s");
    cp.reason = h5::read_attr_string(f, "reason");
    cp.duration = h5::read_attr_double(f, "duration");
    cp.delta = h5::read_attr_double(f, "delta");
    cp.case_text = read_text(f, "case_text");
    // Absent in checkpoints written before run.fidelity (their case text has no preset applied).
    if (h5::has_attr(f, "fidelity_changes")) cp.fidelity_changes = h5::read_attr_string(f, "fidelity_changes");
    {
      h5::Id g = h5::open_group(f, "state");
      DynamicState& s = cp.state;
      s.x = read3(g, "x");
      s.q = read4(g, "q");
      s.v = read3(g, "v");
      s.omega = read3(g, "omega");
      s.force = read3(g, "force");
      s.torque = read3(g, "torque");
      const std::size_t n = s.x.size();
      if (s.q.size() != n || s.v.size() != n || s.omega.size() != n || s.force.size() != n || s.torque.size() != n)
        throw Error(path + ": inconsistent particle arrays");
    }
    {
      h5::Id g = h5::open_group(f, "integrator");
      auto& sim = cp.sim;
      sim.time = h5::read_attr_double(g, "time");
      sim.step = h5::read_attr_int(g, "step");
      sim.dt = h5::read_attr_double(g, "dt");
      sim.work_in = h5::read_attr_double(g, "work_in");
      // Absent in checkpoints of builds before the mid-step damping (they ran with lagged damping: 0).
      sim.midpoint_damping = h5::has_attr(g, "midpoint_damping") ? h5::read_attr_double(g, "midpoint_damping") : 0.0;
      sim.angular_momentum = read3(g, "angular_momentum");
      sim.drag.has_previous = h5::read_attr_int(g, "drag_has_previous") != 0;
      sim.drag.dissipated = h5::read_attr_double(g, "drag_dissipated");
      sim.drag.force = read3(g, "drag_force");
      sim.drag.torque = read3(g, "drag_torque");
      if (h5::exists(g, "released")) sim.released = h5::read_dataset<std::int32_t>(g, "released");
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
        const auto words = h5::read_dataset<std::uint64_t>(g, name);
        h5::Id d(H5Dopen2(g, name.c_str(), H5P_DEFAULT));
        t.name = h5::read_attr_string(d, "name");
        const auto bytes = static_cast<std::size_t>(h5::read_attr_int(d, "bytes"));
        if (bytes > 8 * words.size()) throw Error(path + ": force-term history " + name + " is truncated");
        t.blob.resize(bytes);
        if (bytes > 0) std::memcpy(t.blob.data(), words.data(), bytes);
        cp.terms.push_back(std::move(t));
      }
    }
    {
      RunRecord& r = cp.record;
      h5::Id g = h5::open_group(f, "output");
      r.next_series = h5::read_attr_int(g, "next_series");
      r.next_snapshot = h5::read_attr_int(g, "next_snapshot");
      r.next_profile = h5::read_attr_int(g, "next_profile");
      h5::Id sg = h5::open_group(g, "series");
      for (std::int64_t c = 0, n = h5::read_attr_int(sg, "count"); c < n; ++c) {
        const std::string name = std::to_string(c);
        SeriesColumn col;
        col.values = h5::read_dataset<double>(sg, name);
        h5::Id d(H5Dopen2(sg, name.c_str(), H5P_DEFAULT));
        col.name = h5::read_attr_string(d, "name");
        col.unit = h5::read_attr_string(d, "unit");
        r.series.push_back(std::move(col));
      }
      h5::Id ng = h5::open_group(g, "snapshots");
      for (std::int64_t k = 0, n = h5::read_attr_int(ng, "count"); k < n; ++k)
        r.snapshots.push_back(read_snapshot(ng, std::to_string(k)));
      h5::Id gg = h5::open_group(g, "groups");
      for (std::int64_t k = 0, n = h5::read_attr_int(gg, "count"); k < n; ++k)
        r.groups.push_back(read_group_data(gg, std::to_string(k)));
    }
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0 || what.find("checkpoint") == 0) throw;
    throw Error("checkpoint " + path + " cannot be read (" + what + ")");
  }
  return cp;
}

}  // namespace ridgedem::io
