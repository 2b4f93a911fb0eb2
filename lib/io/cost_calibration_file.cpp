// ridgedem/io/cost_calibration_file.cpp — TOML round trip of the cost coefficients (see the header).
#include "io/cost_calibration_file.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "core/error.hpp"

namespace ridgedem::io {
namespace fs = std::filesystem;

namespace {

const char* const kCoefficientKeys[] = {"intact_us", "rubble_us", "contact_us", "kinematic_us"};

std::string key_path(std::size_t i, const char* key) {
  return "calibration[" + std::to_string(i) + "]." + key;
}

std::string render(const toml::node* n) {
  if (!n) return "(missing)";
  std::ostringstream o;
  n->visit([&](auto&& x) { o << x; });
  return o.str();
}

std::string text(const toml::table& t, std::size_t i, const char* key, const std::string& path) {
  const toml::node* n = t.get(key);
  if (auto s = n ? n->as_string() : nullptr) return std::string(s->get());
  throw InputError(key_path(i, key), render(n), "expected a string in the cost calibration file " + path);
}

double coefficient(const toml::table& t, std::size_t i, const char* key, const std::string& path) {
  const toml::node* n = t.get(key);
  double x = std::nan("");
  if (auto f = n ? n->as_floating_point() : nullptr) x = f->get();
  else if (auto k = n ? n->as_integer() : nullptr) x = static_cast<double>(k->get());
  else throw InputError(key_path(i, key), render(n), "expected a number (µs) in the cost calibration file " + path);
  if (!std::isfinite(x) || x < 0.0)
    throw InputError(key_path(i, key), render(n), "must be a finite number >= 0 (µs) in the cost calibration file " + path);
  return x;
}

std::string number_text(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", x);
  std::string s = b;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
  }
  return o + "\"";
}

}  // namespace

std::string default_cost_calibration_path() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return (fs::path(x) / "ridgedem" / "cost.toml").string();
  if (const char* h = std::getenv("HOME"); h && *h) return (fs::path(h) / ".cache" / "ridgedem" / "cost.toml").string();
  return "";
}

std::vector<CostCalibration> read_cost_calibrations(const std::string& path) {
  std::vector<CostCalibration> out;
  if (path.empty() || !fs::exists(path)) return out;
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(path + ":" + std::to_string(b.line) + ":" + std::to_string(b.column), "(syntax)",
                     std::string(e.description()));
  }
  for (const auto& [k, v] : root)
    if (k.str() != "calibration")
      throw InputError(std::string(k.str()), render(&v),
                       "unknown key in the cost calibration file " + path + " (only [[calibration]] tables)");
  const toml::node* cal = root.get("calibration");
  if (!cal) return out;
  const toml::array* arr = cal->as_array();
  if (!arr || !arr->is_array_of_tables())
    throw InputError("calibration", render(cal), "expected [[calibration]] tables in the cost calibration file " + path);
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::table& t = *(*arr)[i].as_table();
    CostCalibration c;
    c.machine = text(t, i, "machine", path);
    const toml::node* th = t.get("threads");
    auto ti = th ? th->as_integer() : nullptr;
    if (!ti || ti->get() < 1)
      throw InputError(key_path(i, "threads"), render(th), "expected an integer >= 1 in the cost calibration file " + path);
    c.threads = static_cast<int>(ti->get());
    c.date = text(t, i, "date", path);
    c.commit = text(t, i, "commit", path);
    c.intact_us = coefficient(t, i, "intact_us", path);
    c.rubble_us = coefficient(t, i, "rubble_us", path);
    c.contact_us = coefficient(t, i, "contact_us", path);
    c.kinematic_us = coefficient(t, i, "kinematic_us", path);
    if (t.get("seconds")) c.seconds = coefficient(t, i, "seconds", path);
    if (t.get("midpoint_us")) c.midpoint_us = coefficient(t, i, "midpoint_us", path);
    if (t.get("step_us")) c.step_us = coefficient(t, i, "step_us", path);
    for (const auto& [k, v] : t) {
      const std::string name(k.str());
      bool known = name == "machine" || name == "threads" || name == "date" || name == "commit" || name == "seconds" ||
                   name == "midpoint_us" || name == "step_us";
      for (const char* ck : kCoefficientKeys) known = known || name == ck;
      if (!known)
        throw InputError(key_path(i, name.c_str()), render(&v), "unknown key in the cost calibration file " + path);
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::optional<CostCalibration> find_cost_calibration(const std::string& path, const std::string& machine, int threads) {
  std::optional<CostCalibration> found;
  for (const CostCalibration& c : read_cost_calibrations(path))
    if (c.machine == machine && c.threads == threads) found = c;
  return found;
}

void store_cost_calibration(const std::string& path, const CostCalibration& c) {
  if (path.empty()) throw Error("no path for the cost calibration file (set XDG_CACHE_HOME or HOME, or give --file)");
  std::vector<CostCalibration> all;
  for (CostCalibration& o : read_cost_calibrations(path))
    if (!(o.machine == c.machine && o.threads == c.threads)) all.push_back(std::move(o));
  all.push_back(c);
  const fs::path p(path);
  std::error_code ec;
  if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream f(tmp);
    if (!f) throw Error("cannot write the cost calibration file " + tmp);
    f << "# ridgedem cost calibration (`ridgedem bench --calibrate`): wall µs per step of each kind, per machine and\n"
         "# thread count; read by `ridgedem info` (lib/run/cost_model.hpp).\n";
    for (const CostCalibration& e : all)
      f << "\n[[calibration]]\nmachine = " << quoted(e.machine) << "\nthreads = " << e.threads
        << "\ndate = " << quoted(e.date) << "\ncommit = " << quoted(e.commit)
        << "\nintact_us = " << number_text(e.intact_us) << "\nrubble_us = " << number_text(e.rubble_us)
        << "\ncontact_us = " << number_text(e.contact_us) << "\nkinematic_us = " << number_text(e.kinematic_us)
        << "\nmidpoint_us = " << number_text(e.midpoint_us) << "\nstep_us = " << number_text(e.step_us)
        << "\nseconds = " << number_text(e.seconds) << "\n";
    if (!f) throw Error("cannot write the cost calibration file " + tmp);
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error("cannot write the cost calibration file " + path);
  }
}

MachineCpu machine_cpu() {
  std::ifstream in("/proc/stat");
  std::string cpu;
  double f[8] = {0};  // user nice system idle iowait irq softirq steal
  if (!(in >> cpu) || cpu != "cpu") return {};
  for (double& x : f)
    if (!(in >> x)) return {};
  const double hz = static_cast<double>(::sysconf(_SC_CLK_TCK));
  if (!(hz > 0)) return {};
  const double busy = f[0] + f[1] + f[2] + f[5] + f[6] + f[7];
  return {busy / hz, (busy + f[3] + f[4]) / hz};
}

double process_cpu_seconds() {
  rusage u{};
  if (::getrusage(RUSAGE_SELF, &u) != 0) return 0.0;
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec + 1e-6 * u.ru_stime.tv_usec;
}

std::string machine_name() {
  char b[256] = {0};
  if (::gethostname(b, sizeof b - 1) != 0 || !b[0]) return "unknown";
  return b;
}

}  // namespace ridgedem::io
