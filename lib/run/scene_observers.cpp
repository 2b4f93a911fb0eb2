// ridgedem/run/scene_observers.cpp — observers of contact, bonds and the ridging experiment (see the header).
#include "run/scene_observers.hpp"

#include <functional>

#include "io/result_layout.hpp"
#include "scene/ridge_probe.hpp"

namespace ridgedem::run {
namespace {

/// Bond state counts of the current step, computed once per row for both columns.
class BondCounts {
 public:
  explicit BondCounts(const bonds::BeamSet& b) : beams_(b) {}
  std::size_t broken(const integrate::Simulation& sim) { return update(sim).first; }
  std::size_t softening(const integrate::Simulation& sim) { return update(sim).second; }

 private:
  const std::pair<std::size_t, std::size_t>& update(const integrate::Simulation& sim) {
    if (step_ != sim.step_index() || !valid_) {
      counts_ = {0, 0};
      for (std::size_t b = 0; b < beams_.size(); ++b) {
        counts_.first += beams_.state(b) == bonds::BondState::broken;
        counts_.second += beams_.state(b) == bonds::BondState::softening;
      }
      step_ = sim.step_index();
      valid_ = true;
    }
    return counts_;
  }
  const bonds::BeamSet& beams_;
  std::int64_t step_ = 0;
  bool valid_ = false;
  std::pair<std::size_t, std::size_t> counts_;
};

std::vector<Column> bond_columns(const bonds::BeamSet& beams) {
  auto counts = std::make_shared<BondCounts>(beams);
  return {{"n_broken", "1", [counts](const Sample& s) { return static_cast<double>(counts->broken(s.sim)); }},
          {"n_softening", "1", [counts](const Sample& s) { return static_cast<double>(counts->softening(s.sim)); }}};
}

Column contact_column(const contact::ContactModel& c) {
  return {"n_contacts", "1", [&c](const Sample&) { return static_cast<double>(c.carrying_contacts()); }};
}

/// The beam list at the start (/beams) and every bond event at the end (/failures; δ = v t for ridging).
class BondObserver final : public Observer {
 public:
  BondObserver(const bonds::BeamSet& beams, const std::vector<scene::FloeInfo>& floes, std::function<double(double)> delta)
      : beams_(beams), floes_(floes), delta_(std::move(delta)) {}

  void start(const integrate::Simulation& sim, io::RunRecord& r) override {
    io::GroupData g;
    g.path = io::layout::kBeams;
    const ParticleState& s = sim.system().state;
    const std::size_t n = beams_.size();
    std::vector<double> i(n), j(n), L0(n), b(n), h(n), x0(3 * n), floe(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const bonds::Beam& bm = beams_.beam(k);
      i[k] = bm.i;
      j[k] = bm.j;
      L0[k] = bm.L0;
      b[k] = bm.sec.b;
      h[k] = bm.sec.h;
      const Vec3 c = s.pose(bm.i).to_world(bm.face_body);
      for (int d = 0; d < 3; ++d) x0[3 * k + d] = c[d];
    }
    for (std::size_t f = 0; f < floes_.size(); ++f)
      for (std::size_t k = floes_[f].first_beam; k < floes_[f].first_beam + floes_[f].n_beams && k < n; ++k)
        floe[k] = static_cast<double>(f);
    g.attrs = {{"count", static_cast<double>(n)}};
    g.datasets = {{"i", i, {}, "1"}, {"j", j, {}, "1"},      {"L0", L0, {}, "m"},      {"b", b, {}, "m"},
                  {"h", h, {}, "m"}, {"x0", x0, {n, 3}, "m"}, {"floe", floe, {}, "1"}};
    r.put_group(std::move(g));
  }

  void finish(const integrate::Simulation&, io::RunRecord& r, io::RunMeta&) override {
    io::GroupData g;
    g.path = io::layout::kFailures;
    std::vector<double> t, delta, beam, x, y, z, mode, kind, ts, ss;
    for (const auto& e : beams_.events()) {
      t.push_back(e.time);
      if (delta_) delta.push_back(delta_(e.time));
      beam.push_back(e.beam);
      x.push_back(e.position.x());
      y.push_back(e.position.y());
      z.push_back(e.position.z());
      mode.push_back(static_cast<double>(e.mode));
      kind.push_back(static_cast<double>(e.kind));
      ts.push_back(e.tension_share);
      ss.push_back(e.shear_share);
    }
    g.attrs = {{"count", static_cast<double>(t.size())}};
    g.datasets = {{"time", t, {}, "s"}};
    if (delta_) g.datasets.push_back({"delta", delta, {}, "m"});
    for (io::GroupData::Dataset d : std::vector<io::GroupData::Dataset>{
             {"beam", beam, {}, "1"},        {"x", x, {}, "m"},       {"y", y, {}, "m"},
             {"z", z, {}, "m"},              {"mode", mode, {}, "1"}, {"kind", kind, {}, "1"},
             {"tension_share", ts, {}, "1"}, {"shear_share", ss, {}, "1"}})
      g.datasets.push_back(std::move(d));
    r.put_group(std::move(g));
  }

 private:
  const bonds::BeamSet& beams_;
  std::vector<scene::FloeInfo> floes_;
  std::function<double(double)> delta_;
};

/// The ridging experiment: δ, F, pusher force, D and W in the series, ridge profiles at the requested δ
/// (taken at the first step with δ >= the request), and the scene's facts in /meta.
class RidgingObserver final : public Observer {
 public:
  RidgingObserver(const scene::RidgingScene& rs, const scene::RidgingCase& rc, std::size_t particles)
      : rs_(rs), probe_(rs, rc.profile_bin, rc.profile_bin), requests_(rc.profile_delta), particles_(particles) {}

  std::vector<Column> columns() {
    auto self = this;  // the observer outlives the sampler's rows (both live for the whole run)
    return {{"delta", "m", [self](const Sample& s) { return self->probe_.delta(s.sim.time()); }},
            {"F", "N", [self](const Sample& s) { return self->probe_.ridging_force(s.sim.system().state); }},
            {"pusher_force", "N", [self](const Sample& s) { return self->probe_.pusher_force(s.sim.system().state); }},
            {"D", "m", [self](const Sample& s) { return self->profile(s.sim).D; }},
            {"W", "m", [self](const Sample& s) { return self->profile(s.sim).W; }}};
  }

  void start(const integrate::Simulation& sim, io::RunRecord& r) override { take_profiles(sim, r); }
  Action after_step(const integrate::Simulation& sim, io::RunRecord& r) override {
    take_profiles(sim, r);
    return Action::none;
  }
  void rewind(double t, std::int64_t, double, io::RunRecord& r) override {
    std::vector<io::GroupData> kept;
    std::int64_t profiles = 0;
    for (auto& g : r.groups) {
      const bool profile = g.path.rfind(std::string(io::layout::kProfiles) + "/", 0) == 0;
      double taken = 0.0;
      for (const auto& [k, v] : g.attrs)
        if (k == "time") taken = v;
      if (profile && taken > t) continue;
      profiles += profile;
      kept.push_back(std::move(g));
    }
    r.groups = std::move(kept);
    r.next_profile = profiles;
  }
  void finish(const integrate::Simulation& sim, io::RunRecord&, io::RunMeta& meta) override {
    const auto& p = rs_.params;
    meta.extra.insert(meta.extra.end(), {{io::layout::kAttrH, p.h},
                  {io::layout::kAttrRidgeLength, p.floe_width},
                  {io::layout::kAttrRigidThickness, p.rigid_thickness},
                  {"velocity", p.velocity},
                  {"cell_size", p.cell_size},
                  {"particles", static_cast<double>(particles_)},
                  {"beams", static_cast<double>(rs_.n_beams)}});
  }
  void describe(const integrate::Simulation& sim, Progress& p) const override {
    p.values.push_back({"delta", probe_.delta(sim.time())});
    p.values.push_back({"F", probe_.ridging_force(sim.system().state)});
  }

 private:
  const scene::RidgeProfile& profile(const integrate::Simulation& sim) {
    if (!profile_valid_ || profile_step_ != sim.step_index()) {
      profile_ = probe_.profile(sim.system().state, *sim.system().shapes, sim.time());
      profile_step_ = sim.step_index();
      profile_valid_ = true;
    }
    return profile_;
  }

  void take_profiles(const integrate::Simulation& sim, io::RunRecord& r) {
    const double d = probe_.delta(sim.time());
    while (r.next_profile < static_cast<std::int64_t>(requests_.size()) &&
           d >= requests_[static_cast<std::size_t>(r.next_profile)]) {
      const scene::RidgeProfile& p = profile(sim);
      io::GroupData g;
      g.path = std::string(io::layout::kProfiles) + "/" + std::to_string(r.next_profile);
      g.attrs = {{"delta", p.delta}, {"time", sim.time()}, {"D", p.D}, {"W", p.W}};
      const std::uint64_t nb = p.x.size();
      std::vector<double> top, bottom;
      for (int l = 0; l < 3; ++l) {
        top.insert(top.end(), p.top[l].begin(), p.top[l].end());
        bottom.insert(bottom.end(), p.bottom[l].begin(), p.bottom[l].end());
      }
      g.datasets = {{"x", p.x, {}, "m"},
                    {"line_y", std::vector<double>(p.line_y.begin(), p.line_y.end()), {}, "m"},
                    {"top", top, {3, nb}, "m"},
                    {"bottom", bottom, {3, nb}, "m"}};
      r.put_group(std::move(g));
      ++r.next_profile;
    }
  }

  const scene::RidgingScene& rs_;
  scene::RidgeProbe probe_;
  std::vector<double> requests_;
  std::size_t particles_;
  scene::RidgeProfile profile_;
  std::int64_t profile_step_ = 0;
  bool profile_valid_ = false;
};

/// /meta facts of a [[floe]] scene.
class FloeMeta final : public Observer {
 public:
  FloeMeta(std::size_t particles, std::size_t floes, std::size_t beams) : p_(particles), f_(floes), b_(beams) {}
  void finish(const integrate::Simulation&, io::RunRecord&, io::RunMeta& meta) override {
    meta.extra.insert(meta.extra.end(), {{"particles", static_cast<double>(p_)}, {"floes", static_cast<double>(f_)},
                                         {"beams", static_cast<double>(b_)}});
  }

 private:
  std::size_t p_, f_, b_;
};

}  // namespace

SceneObservers scene_observers(const scene::BuiltScene& built, const scene::CaseSpec& spec, std::size_t particles) {
  SceneObservers out;
  const scene::Interactions& ix = built.interactions;
  if (built.ridging) {
    const scene::RidgingScene& rs = *built.ridging;
    auto ridging = std::make_unique<RidgingObserver>(rs, *spec.ridging, particles);
    const std::vector<Column> rc = ridging->columns();
    // Column order of a ridging result: delta, F, pusher_force, n_contacts, n_broken, n_softening, D, W.
    out.columns = {rc[0], rc[1], rc[2], contact_column(*rs.contact)};
    for (Column& c : bond_columns(*rs.beams)) out.columns.push_back(std::move(c));
    out.columns.push_back(rc[3]);
    out.columns.push_back(rc[4]);
    const double v = rs.params.velocity;
    out.observers.push_back(std::move(ridging));
    out.observers.push_back(std::make_unique<BondObserver>(*rs.beams, built.floes, [v](double t) { return v * t; }));
    return out;
  }
  if (ix.contact) out.columns.push_back(contact_column(*ix.contact));
  if (ix.beams) {
    for (Column& c : bond_columns(*ix.beams)) out.columns.push_back(std::move(c));
    out.observers.push_back(std::make_unique<BondObserver>(*ix.beams, built.floes, nullptr));
  }
  if (!built.floes.empty())
    out.observers.push_back(
        std::make_unique<FloeMeta>(particles, built.floes.size(), ix.beams ? ix.beams->size() : 0));
  return out;
}

}  // namespace ridgedem::run
