// ridgedem/io/result_file.cpp — a result file from a RunRecord (see result_file.hpp).
#include "io/result_file.hpp"

#include "core/error.hpp"
#include "io/hdf5_file.hpp"

namespace ridgedem::io {

bool is_result_file(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // probing: no HDF5 error stack on stderr
  if (H5Fis_hdf5(path.c_str()) <= 0) return false;
  try {
    h5::Id f = h5::open_file(path);
    return h5::has_attr(f, "run_token") && h5::has_attr(f, "complete");
  } catch (const Error&) {
    return false;
  }
}

void write_result(const std::string& path, const ResultContent& c, const RunRecord& record, const RunMeta& meta,
                  double wall_time_s, std::int64_t steps, double dt) {
  ResultWriter w(path, *c.shapes, *c.shape_of_body, record.series, c.vertices, c.xdmf, c.run_token);
  try {
    std::vector<geometry::ConvexPolyhedron> world(c.shape_of_body->size());
    for (const StateSnapshot& s : record.snapshots) {
      SnapshotView view{s.time, s.step, &s.x, &s.q, &s.v, &s.omega, nullptr};
      view.body_floe = c.body_floe;
      if (c.vertices) {
        for (std::size_t i = 0; i < world.size(); ++i)
          (*c.shapes)[static_cast<std::size_t>((*c.shape_of_body)[i])].transform_into(Pose{s.x[i], s.q[i]}, world[i]);
        view.world = &world;
      }
      if (!s.beam_state.empty()) {
        view.beam_state = &s.beam_state;
        view.beam_damage = &s.beam_damage;
        view.beam_i = c.beam_i;
        view.beam_j = c.beam_j;
      }
      w.write_snapshot(view);
    }
    for (const GroupData& g : record.groups) w.write_group(g);
    w.finish(meta, wall_time_s, steps, dt);
  } catch (...) {
    w.discard();
    throw;
  }
}

}  // namespace ridgedem::io
