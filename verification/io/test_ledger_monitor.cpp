// Rung `io` — the ledger monitor stops a run whose lattice is unstable but breaks itself (run/ledger_monitor.hpp).
//
// Claim: cases/mini (257 particles, beams with cohesive softening) at dt = 3.2e-4 s — about 2.8x its former auto step
// (1.13e-4 s, lattice bound; 1.65x today's 1.94e-4 s) and beyond the measured limit (2.63e-4 s) — is stopped as unstable within its first 100 steps (the ledger makes up ~60 % of
// the energy put in) although no particle runs away; with the monitor off (run.ledger_tolerance = 0) the same
// run completes without a word, which is the defect this guards against. At 2.4e-4 s (2.1x the former auto step, still
// stable: its ledger drifts only negatively) the run completes with the default tolerance (10 %) and its /meta
// ledger_closure is not positive beyond round-off. Reference: the energy ledger itself (H = stored + dissipated − work_in must stay constant).
// Claim (step changed at a resume, lib/MODEL.md §6): cases/mini pushed for 1 s at 1e-4 s (its front in contact)
// and resumed at 3.2e-4 s is stopped within 0.1 s by the drift measured since the change (the message says so);
// resumed at 2.0e-4 s (below the limit of 2.6e-4 s measured for such a pile, validation/stability) it completes.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "core/error.hpp"
#include "io/hdf5_file.hpp"
#include "io/result_layout.hpp"
#include "run/run_case.hpp"

using namespace ridgedem;
namespace fs = std::filesystem;

namespace {
run::RunReport run_mini(const fs::path& out, const std::string& dt, const std::string& tol = "") {
  run::RunOptions o;
  o.case_path = std::string(RIDGEDEM_SOURCE_DIR) + "/cases/mini/case.toml";
  o.overrides = {"run.dt=" + dt, "run.allow_unstable=true", "run.duration=0.1", "output.snapshot_interval=0"};
  if (!tol.empty()) o.overrides.push_back("run.ledger_tolerance=" + tol);
  o.out_path = out.string();
  o.threads = 2;
  return run::run_case(o);
}
}  // namespace

TEST_CASE("an unstable lattice that fracture caps is stopped by its ledger", "[io][stability]") {
  const fs::path dir = fs::temp_directory_path() / ("ridgedem_ledger_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);

  const auto unstable = run_mini(dir / "a.h5", "3.2e-4");
  REQUIRE(unstable.status == run::RunReport::Status::unstable);
  CHECK(unstable.message.find("energy ledger drifted") != std::string::npos);
  // What went unstable and where (run/instability_report.hpp): the particle moving most against its bonded
  // neighbours (a lattice mode: it still has its beams) and the estimate's limiting mode at that state.
  INFO(unstable.message);
  CHECK(unstable.message.find("largest motion relative to its bonded neighbours at particle") != std::string::npos);
  CHECK(unstable.message.find(" 0 unbroken beams") == std::string::npos);
  CHECK(unstable.message.find("the estimate at this state: spectral") != std::string::npos);
  CHECK(unstable.steps <= 100);
  CHECK_FALSE(fs::exists(dir / "a.h5"));

  const auto unguarded = run_mini(dir / "b.h5", "3.2e-4", "0");  // the old behaviour: the runaway test is silent
  CHECK(unguarded.status == run::RunReport::Status::completed);

  const auto stable = run_mini(dir / "c.h5", "2.4e-4");
  REQUIRE(stable.status == run::RunReport::Status::completed);
  io::h5::Id f = io::h5::open_file((dir / "c.h5").string());
  io::h5::Id meta = io::h5::open_group(f, io::layout::kMeta);
  const double closure = io::h5::read_attr_double(meta, "ledger_closure");
  INFO("ledger closure " << closure);
  CHECK(closure < 1e-3);  // stable and damped: the ledger loses energy (numerical dissipation), it makes none up
  CHECK(closure > -0.05);  // numerical dissipation of the damped lattice: a few per cent at most
  fs::remove_all(dir);
}

TEST_CASE("a step changed at a resume is judged from the change on", "[io][stability]") {
  const fs::path dir = fs::temp_directory_path() / ("ridgedem_ledger_resume_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  run::RunOptions o;
  o.case_path = std::string(RIDGEDEM_SOURCE_DIR) + "/cases/mini/case.toml";
  o.overrides = {"run.dt=1e-4", "output.snapshot_interval=0", "output.checkpoint_wall_interval=0"};
  o.out_path = (dir / "pile.h5").string();
  o.threads = 2;
  o.interrupt_after_steps = 10000;  // t = 1 s, delta = 0.2 m
  const auto pushed = run::run_case(o);
  REQUIRE(pushed.status == run::RunReport::Status::unfinished);
  for (const std::string dt : {"3.2e-4", "2.0e-4"}) {
    fs::copy_file(pushed.checkpoint_path, dir / "probe.checkpoint.h5", fs::copy_options::overwrite_existing);
    run::RunOptions r;
    r.resume_path = (dir / "probe.checkpoint.h5").string();
    r.out_path = (dir / "probe.h5").string();
    r.overrides = {"run.dt=" + dt, "run.allow_unstable=true", "run.duration=1.1"};
    r.threads = 2;
    const auto probe = run::run_case(r);
    INFO("dt " << dt << ": " << probe.message);
    if (dt == "3.2e-4") {
      REQUIRE(probe.status == run::RunReport::Status::unstable);
      CHECK(probe.message.find("since the step changed") != std::string::npos);
    } else {
      CHECK(probe.status == run::RunReport::Status::completed);
    }
    fs::remove(dir / "probe.h5");
    fs::remove(dir / "probe.checkpoint.unstable.h5");
  }
  fs::remove_all(dir);
}
