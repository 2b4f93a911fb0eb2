// Rung `io` — a ridging run in chunks equals the run in one go (issue: campaign runs advance in wall-budget
// chunks across sessions). Reference: the uninterrupted run of cases/mini (257 particles, beams, contact, water,
// profiles) for 240 steps; the same run stopped after steps 70 and 150 and resumed twice from its checkpoint
// alone (moved between folders, no case file) must give identical /series, /snapshots, /shapes, /profiles,
// /failures and /beams. Tolerance: none (== on every double).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "common/result_compare.hpp"
#include "run/run_case.hpp"

using namespace ridgedem;
namespace fs = std::filesystem;

TEST_CASE("cases/mini in three chunks is bit-identical to one run", "[io][checkpoint][ridging]") {
  const fs::path dir = fs::temp_directory_path() / ("ridgedem_chunks_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "one");
  fs::create_directories(dir / "chunks");
  const std::string case_file = std::string(RIDGEDEM_SOURCE_DIR) + "/cases/mini/case.toml";
  // 240 steps of the auto step (about 1.1e-4 s); profiles at the start and near the end so /profiles is compared
  const std::vector<std::string> sets = {"run.dt=1e-4", "run.duration=0.024", "output.series_interval=0.001",
                                         "output.snapshot_interval=0.008", "ridging.profile_delta=[0.0, 0.004]"};
  run::RunOptions one;
  one.case_path = case_file;
  one.overrides = sets;
  one.out_path = (dir / "one" / "r.h5").string();
  one.threads = 2;
  REQUIRE(run::run_case(one).status == run::RunReport::Status::completed);

  run::RunOptions c1 = one;
  c1.out_path = (dir / "chunks" / "r.h5").string();
  c1.interrupt_after_steps = 70;
  const run::RunReport r1 = run::run_case(c1);
  REQUIRE(r1.status == run::RunReport::Status::unfinished);
  const std::string moved = (dir / "cp.h5").string();
  fs::rename(r1.checkpoint_path, moved);

  run::RunOptions c2;
  c2.resume_path = moved;
  c2.out_path = c1.out_path;
  c2.threads = 2;
  c2.interrupt_after_steps = 150;
  REQUIRE(run::run_case(c2).status == run::RunReport::Status::unfinished);
  run::RunOptions c3 = c2;
  c3.interrupt_after_steps = -1;
  const run::RunReport r3 = run::run_case(c3);
  REQUIRE(r3.status == run::RunReport::Status::completed);
  CHECK(r3.steps == 240);
  verify::require_identical_results(one.out_path, c1.out_path, {"/profiles", "/failures", "/beams"});
  fs::remove_all(dir);
}
