// Rung `cost` — the cost calibration file (io/cost_calibration_file.hpp) that `ridgedem bench --calibrate` writes
// and `ridgedem info` reads.
//
// Claims:
//  (1) Round trip: two entries (machines × thread counts) written and read back are the same values to the 6
//      significant digits the file keeps (relative 1e-5), and find_cost_calibration picks the entry of the
//      machine and thread count asked for, none for another count.
//  (2) Storing an entry of the same machine and thread count replaces it and keeps the others.
//  (3) A malformed file is refused with an InputError naming the key: a missing coefficient
//      ("calibration[1].contact_us"), a negative one, a string where a number belongs, an unknown key, a syntax
//      error (file:line:column). An absent file is no entry (not an error).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/cost_calibration_file.hpp"

using namespace ridgedem;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("ridgedem-cost-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

io::CostCalibration entry(const std::string& machine, int threads, double a) {
  io::CostCalibration c;
  c.machine = machine;
  c.threads = threads;
  c.date = "2026-12-21T23:00:00Z";
  c.commit = "abc1234";
  c.intact_us = a;
  c.rubble_us = 2.0 * a;
  c.contact_us = 0.123456789;
  c.kinematic_us = 0.05;
  c.midpoint_us = 0.07;
  c.step_us = 12.5;
  c.seconds = 4.5;
  return c;
}

std::string key_of_error(const std::string& path) {
  try {
    io::read_cost_calibrations(path);
  } catch (const InputError& e) {
    return e.key;
  }
  return "(no error)";
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

const char* const kGood = R"([[calibration]]
machine = "m"
threads = 1
date = "d"
commit = "c"
intact_us = 1.0
rubble_us = 2.0
contact_us = 0.5
kinematic_us = 0.1
)";

}  // namespace

TEST_CASE("the calibration file round trip", "[cost]") {
  const fs::path dir = temp_dir();
  const std::string path = (dir / "sub" / "cost.toml").string();  // the folder is created
  CHECK(io::read_cost_calibrations(path).empty());
  io::store_cost_calibration(path, entry("host-a", 1, 1.5));
  io::store_cost_calibration(path, entry("host-a", 2, 0.9));
  io::store_cost_calibration(path, entry("host-b", 2, 3.0));
  const auto all = io::read_cost_calibrations(path);
  REQUIRE(all.size() == 3);
  const auto a2 = io::find_cost_calibration(path, "host-a", 2);
  REQUIRE(a2);
  CHECK(a2->intact_us == Approx(0.9).epsilon(1e-5));
  CHECK(a2->rubble_us == Approx(1.8).epsilon(1e-5));
  CHECK(a2->contact_us == Approx(0.123456789).epsilon(1e-5));
  CHECK(a2->kinematic_us == Approx(0.05).epsilon(1e-5));
  CHECK(a2->midpoint_us == Approx(0.07).epsilon(1e-5));
  CHECK(a2->step_us == Approx(12.5).epsilon(1e-5));
  CHECK(a2->date == "2026-12-21T23:00:00Z");
  CHECK(a2->commit == "abc1234");
  CHECK(a2->seconds == Approx(4.5));
  CHECK_FALSE(io::find_cost_calibration(path, "host-a", 4));
  CHECK_FALSE(io::find_cost_calibration(path, "host-c", 1));
  // (2) replace one entry, keep the others
  io::store_cost_calibration(path, entry("host-a", 2, 7.0));
  CHECK(io::read_cost_calibrations(path).size() == 3);
  CHECK(io::find_cost_calibration(path, "host-a", 2)->intact_us == Approx(7.0).epsilon(1e-5));
  CHECK(io::find_cost_calibration(path, "host-a", 1)->intact_us == Approx(1.5).epsilon(1e-5));
  fs::remove_all(dir);
}

TEST_CASE("a malformed calibration file names the key", "[cost]") {
  const fs::path dir = temp_dir();
  const std::string path = (dir / "bad.toml").string();
  write(path, kGood);
  CHECK(key_of_error(path) == "(no error)");
  CHECK(io::read_cost_calibrations(path).front().midpoint_us == 0.0);  // optional: files of builds before it
  CHECK(io::read_cost_calibrations(path).front().step_us == 0.0);
  write(path, std::string(kGood) + "midpoint_us = -1.0\n");
  CHECK(key_of_error(path) == "calibration[0].midpoint_us");
  std::string missing = std::string(kGood) + "\n" + kGood;
  missing.erase(missing.rfind("contact_us = 0.5\n"), 17);
  write(path, missing);
  CHECK(key_of_error(path) == "calibration[1].contact_us");
  std::string negative = kGood;
  negative.replace(negative.find("rubble_us = 2.0"), 15, "rubble_us = -2.0");
  write(path, negative);
  CHECK(key_of_error(path) == "calibration[0].rubble_us");
  std::string text = kGood;
  text.replace(text.find("intact_us = 1.0"), 15, "intact_us = \"fast\"");
  write(path, text);
  CHECK(key_of_error(path) == "calibration[0].intact_us");
  write(path, std::string(kGood) + "speed = 3.0\n");
  CHECK(key_of_error(path) == "calibration[0].speed");
  write(path, std::string(kGood) + "threads = = 2\n");
  CHECK(key_of_error(path).find(path + ":") == 0);
  fs::remove_all(dir);
}
