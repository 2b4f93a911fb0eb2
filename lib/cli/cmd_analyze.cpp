// `ridgedem analyze` — the analysis of ridging results after Muchow & Polojärvi (2024), §3–4 and Appendix A:
// the set-mean F–δ record, its phases and F̄_II; ridge profiles, D* and W*; failure simultaneity; the thickness
// law F̄_II/L against h. Reads HDF5 results (io/result_reader) or CSV force records; writes CSV, JSON and
// gnuplot variable files (every number with its unit, plus the inputs' commits and seeds).
// `--synthetic paper|regression` writes SYNTHETIC placeholder inputs (analysis/synthetic.hpp) and their analyses,
// for the paper's figures and the regression rung until real runs exist.
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "analysis/ensemble.hpp"
#include "analysis/failure_simultaneity.hpp"
#include "analysis/phases.hpp"
#include "analysis/ridge_profile.hpp"
#include "analysis/synthetic.hpp"
#include "analysis/thickness_law.hpp"
#include "analysis/upscaling.hpp"
#include "cli/args.hpp"
#include "core/build_info.hpp"
#include "core/error.hpp"
#include "io/result_reader.hpp"

namespace ridgedem::cli {
namespace {

namespace fs = std::filesystem;
using namespace ridgedem::analysis;

const char* kUsage =
    "usage: ridgedem analyze RESULT... --out DIR [options]\n"
    "       ridgedem analyze --synthetic paper|regression --out DIR\n"
    "\n"
    "Analyses ridging runs after Muchow & Polojarvi (2024), Appendix A. RESULT is an HDF5 result file or a CSV\n"
    "force record ('# ridgedem force record csv 1' header, columns 'delta [m],F [N]', '# key = value' meta).\n"
    "Default: the RESULTs are repeats of ONE set at one scale (refused otherwise): set-mean F-delta record on a\n"
    "common grid, running mean, slopes on intervals, end of phase I, F_II with its std over delta and repeats;\n"
    "mean ridge profile (last snapshot), D* and W* against delta, failure simultaneity when the results have them.\n"
    "\n"
    "options:\n"
    "  --out DIR               output folder (created if missing)\n"
    "  --lambda L              lab-to-full-scale factor [-] (default 10); a record with meta lambda = l is at\n"
    "                          length scale l/L of full scale and gets the paper's windows times l/L\n"
    "  --upscale               first upscale every record to full scale (F x (L/l)^3, delta x L/l; Eq. 3)\n"
    "  --phase-window W        running-mean window [m] (default 10 m at full scale, 10/L m at lab scale)\n"
    "  --slope-interval S      slope interval [m] (default 20 m at full scale, 20/L m at lab scale)\n"
    "  --phase-criterion C     initial_slope (default): first interval after the steepest with |slope| <\n"
    "                          fraction x steepest slope; relative_change: |slope| x interval < fraction x F\n"
    "  --phase-fraction F      the criterion's fraction (default 0.15)\n"
    "  --phase-start D         impose the start of phase II [m, at the analysed scale: 40 FS, 4 LS] instead of\n"
    "                          detecting it (Fig. 7 uses delta > 40 m at full scale)\n"
    "  --grid-step D           step of the common delta grid [m] (default: finest median spacing)\n"
    "  --h H                   ice thickness [m] for records that lack it\n"
    "  --ridge-length L        ridge length [m] for records that lack it\n"
    "  --rigid-thickness T     rigid floe thickness [m] subtracted from profiles (default: from the record)\n"
    "  --failure-window W      delta window of the failure simultaneity [m] (default slope interval / 20)\n"
    "  --failure-bins N        bins along the ridge length (default 12)\n"
    "  --thickness-ensemble    RESULTs are runs of any sets: F_II/L of each run against h, fitted with a line\n"
    "                          through the origin, a line with intercept, h^1.5 and a free power law\n"
    "  --confidence C          level of the fit intervals (default 0.95)\n"
    "  --synthetic KIND        write SYNTHETIC placeholder data instead: 'paper' (inputs and analyses behind the\n"
    "                          paper's figures) or 'regression' (the regression rung's thickness ensemble)\n"
    "\n"
    "outputs (set mode): inputs.csv, records.csv, set_mean.csv, intervals.csv, phase.json, phase.gp,\n"
    "  [mean_profile.csv, keel.csv], [failure_map.csv, simultaneity.json], summary.json\n"
    "outputs (thickness mode): inputs.csv, thickness_points.csv, thickness_fit.json, thickness_fit.gp, fit_row.csv";

// ---------------------------------------------------------------------------------------------- formatting

std::string g(double v) {
  if (!std::isfinite(v)) return "nan";
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string jstr(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') { o += "\\n"; continue; }
    o += c;
  }
  return o + "\"";
}

/// {"value": v, "unit": u}; NaN → null.
std::string jq(double v, const std::string& unit) {
  return "{\"value\": " + (std::isfinite(v) ? g(v) : std::string("null")) + ", \"unit\": " + jstr(unit) + "}";
}

struct Json {
  std::vector<std::pair<std::string, std::string>> kv;
  Json& add(const std::string& k, const std::string& raw) { kv.emplace_back(k, raw); return *this; }
  Json& q(const std::string& k, double v, const std::string& unit) { return add(k, jq(v, unit)); }
  Json& s(const std::string& k, const std::string& v) { return add(k, jstr(v)); }
  std::string str(int indent = 0) const {
    const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
    std::string o = "{\n";
    for (std::size_t i = 0; i < kv.size(); ++i)
      o += pad + jstr(kv[i].first) + ": " + kv[i].second + (i + 1 < kv.size() ? ",\n" : "\n");
    return o + std::string(static_cast<std::size_t>(indent), ' ') + "}";
  }
};

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream o(p);
  if (!o) throw Error("cannot write " + p.string());
  o << text;
}

// ---------------------------------------------------------------------------------------------- options

struct Options {
  double lambda = 10.0;
  bool upscale_all = false;
  double window = NAN, interval = NAN, fraction = 0.15, phase_start = NAN, grid_step = 0;
  PhaseCriterion criterion = PhaseCriterion::initial_slope;
  double h = NAN, L = NAN, rigid = NAN;
  double failure_window = NAN;
  int failure_bins = 12;
  double confidence = 0.95;
  std::string cmdline;
};

double num_opt(const Args& a, const std::string& name, double dflt) {
  auto v = a.value(name);
  if (!v) return dflt;
  char* end = nullptr;
  const double x = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || !std::isfinite(x))
    throw UsageError("analyze: option " + name + " needs a number, got '" + *v + "'");
  return x;
}

/// The phase options for records at length scale `scale` (= record lambda / Options::lambda).
PhaseOptions phase_options(const Options& o, double scale) {
  PhaseOptions p = paper_phase_options(scale);
  if (std::isfinite(o.window)) p.running_window = o.window;
  if (std::isfinite(o.interval)) p.slope_interval = o.interval;
  p.criterion = o.criterion;
  p.fraction = o.fraction;
  p.fixed_start = o.phase_start;
  p.grid_step = o.grid_step;
  return p;
}

// ---------------------------------------------------------------------------------------------- inputs

RunRecord to_run(const io::ResultData& d, const Options& o) {
  RunRecord r;
  auto& m = r.force.meta;
  m.set = d.meta.set;
  m.seed = d.meta.seed;
  m.commit = d.meta.commit;
  m.lambda = d.meta.lambda;
  m.h = d.meta.h > 0 ? d.meta.h : (std::isfinite(o.h) ? o.h : 0.0);
  m.L = d.meta.ridge_length > 0 ? d.meta.ridge_length : (std::isfinite(o.L) ? o.L : 0.0);
  m.rigid_thickness = std::isfinite(o.rigid) ? o.rigid : d.meta.rigid_thickness;
  m.source = d.meta.source;
  m.synthetic = d.meta.synthetic;
  r.force.delta = d.series.at("delta").values;
  r.force.F = d.series.at("F").values;
  for (const auto& p : d.profiles) r.profiles.push_back(ProfileSnapshot{p.delta, p.x, p.top, p.bottom});
  if (d.has_failures) {
    r.failures.delta = d.failures.delta;
    r.failures.x = d.failures.x;
    r.failures.y = d.failures.y;
    r.failures.z = d.failures.z;
    r.failures.mode = d.failures.mode;
  }
  return r;
}

/// Upscales a run to full scale when asked (a record at lambda l < L gets the factor L/l).
RunRecord maybe_upscale(RunRecord r, const Options& o) {
  if (!o.upscale_all) return r;
  const double f = o.lambda / r.force.meta.lambda;
  if (std::abs(f - 1.0) < 1e-12) return r;
  return upscale(r, f);
}

std::string inputs_csv(const std::vector<RunRecord>& runs) {
  std::string s = "# inputs of this analysis (ridgedem " + std::string(build_info::version()) + ", commit " +
                  build_info::commit() + ")\nsource,set,seed,commit,lambda [-],h [m],L [m],rigid_thickness [m],"
                  "synthetic,samples\n";
  for (const auto& r : runs) {
    const auto& m = r.force.meta;
    s += m.source + "," + m.set + "," + std::to_string(m.seed) + "," + m.commit + "," + g(m.lambda) + "," + g(m.h) +
         "," + g(m.L) + "," + g(m.rigid_thickness) + "," + (m.synthetic ? "true" : "false") + "," +
         std::to_string(r.force.delta.size()) + "\n";
  }
  return s;
}

std::string inputs_json(const std::vector<RunRecord>& runs) {
  std::string s = "[";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& m = runs[i].force.meta;
    Json j;
    j.s("source", m.source).s("set", m.set).add("seed", std::to_string(m.seed)).s("commit", m.commit)
        .q("lambda", m.lambda, "1").q("h", m.h, "m").q("L", m.L, "m").add("synthetic", m.synthetic ? "true" : "false");
    s += (i ? ", " : "") + j.str(2);
  }
  return s + "]";
}

bool any_synthetic(const std::vector<RunRecord>& runs) {
  for (const auto& r : runs)
    if (r.force.meta.synthetic) return true;
  return false;
}

std::string header_note(const std::vector<RunRecord>& runs, const Options& o) {
  std::string s = "# ridgedem analyze (ridgedem " + std::string(build_info::version()) + ", commit " +
                  build_info::commit() + "): " + o.cmdline + "\n";
  if (any_synthetic(runs)) s += "# SYNTHETIC placeholder data (generated, not simulated)\n";
  return s;
}

// ---------------------------------------------------------------------------------------------- set mode

void analyse_set(const std::vector<RunRecord>& runs, const Options& o, const fs::path& out) {
  std::vector<ForceRecord> recs;
  for (const auto& r : runs) recs.push_back(r.force);
  require_single_set(recs);
  const double scale = recs.front().meta.lambda / o.lambda;
  const PhaseOptions popt = phase_options(o, scale);
  const PhaseAnalysis pa = analyse_phases(recs, popt);
  const PhaseResult& ph = pa.phase;
  const std::string note = header_note(runs, o);
  fs::create_directories(out);
  write_text(out / "inputs.csv", inputs_csv(runs));

  {  // records on the common grid (for plotting all repeats)
    std::string s = note + "delta [m]";
    for (std::size_t k = 0; k < recs.size(); ++k) s += ",F_" + std::to_string(k + 1) + " [N]";
    s += "\n";
    for (double d : pa.mean.delta) {
      s += g(d);
      for (const auto& r : recs) s += "," + g(interpolate(r.delta, r.F, d));
      s += "\n";
    }
    write_text(out / "records.csv", s);
  }
  {
    std::string s = note + "delta [m],F_mean [N],F_std [N],F_running [N],dF_ddelta [N/m]\n";
    for (std::size_t i = 0; i < pa.mean.delta.size(); ++i)
      s += g(pa.mean.delta[i]) + "," + g(pa.mean.mean[i]) + "," + g(pa.mean.std[i]) + "," + g(pa.running[i]) + "," +
           g(pa.slope[i]) + "\n";
    write_text(out / "set_mean.csv", s);
  }
  {
    std::string s = note + "start [m],end [m],mid [m],slope [N/m],level [N],negligible\n";
    for (const auto& iv : pa.intervals)
      s += g(iv.start) + "," + g(iv.end) + "," + g(0.5 * (iv.start + iv.end)) + "," + g(iv.slope) + "," + g(iv.level) +
           "," + (iv.negligible ? "1" : "0") + "\n";
    write_text(out / "intervals.csv", s);
  }
  Json phase;
  phase.s("set", recs.front().meta.set).q("lambda_record", recs.front().meta.lambda, "1")
      .q("length_scale_vs_full", scale, "1").add("repeats", std::to_string(recs.size()))
      .q("running_window", popt.running_window, "m").q("slope_interval", popt.slope_interval, "m")
      .s("criterion", to_string(popt.criterion)).q("fraction", popt.fraction, "1").s("criterion_text", ph.criterion_text)
      .add("phase_change_found", ph.found ? "true" : "false").add("imposed", ph.imposed ? "true" : "false")
      .q("delta_II", ph.delta_II, "m").q("reference_slope", ph.reference_slope, "N/m").q("F_II", ph.F_II, "N")
      .q("F_II_std_over_delta", ph.F_II_std_delta, "N").q("F_II_std_over_repeats", ph.F_II_std_repeats, "N")
      .q("F_std_in_phase_II_mean_over_repeats", ph.F_std_II_mean, "N");
  {
    std::string rm = "[", rs = "[";
    for (std::size_t k = 0; k < ph.repeat_mean.size(); ++k) {
      rm += (k ? ", " : "") + g(ph.repeat_mean[k]);
      rs += (k ? ", " : "") + g(ph.repeat_std[k]);
    }
    phase.add("F_II_per_repeat", "{\"values\": " + rm + "], \"unit\": \"N\"}");
    phase.add("F_std_in_phase_II_per_repeat", "{\"values\": " + rs + "], \"unit\": \"N\"}");
    const double L = recs.front().meta.L;
    if (L > 0) phase.q("F_II_per_length", ph.F_II / L, "N/m").q("L", L, "m");
  }
  phase.add("synthetic", any_synthetic(runs) ? "true" : "false");
  write_text(out / "phase.json", phase.str() + "\n");
  write_text(out / "phase.gp", note + "delta_II = " + g(ph.delta_II) + "  # [m]\nF_II = " + g(ph.F_II) +
                                   "  # [N]\nF_II_std = " + g(ph.F_II_std_delta) + "  # [N] over delta\nF_II_std_rep = " +
                                   g(ph.F_II_std_repeats) + "  # [N] over repeats\n");

  Json summary;
  summary.s("command", o.cmdline).s("ridgedem_commit", build_info::commit()).add("inputs", inputs_json(runs))
      .add("phase", phase.str(2));

  // Ridge profiles (when every run has some).
  bool have_profiles = true;
  for (const auto& r : runs) have_profiles = have_profiles && !r.profiles.empty();
  if (have_profiles) {
    ProfileOptions po;
    po.h = recs.front().meta.h;
    po.rigid_thickness = recs.front().meta.rigid_thickness;
    if (!(po.h > 0)) throw InputError("h", g(po.h), "profiles need the ice thickness (give --h)");
    std::vector<const ProfileSnapshot*> last;
    for (const auto& r : runs) last.push_back(&r.profiles.back());
    const MeanProfile mp = mean_profile(last, po);
    std::string s = note + "# mean profile at the last snapshot, lines centred on their deepest keel point; depth =" +
                    " -bottom - rigid_thickness (" + g(po.rigid_thickness) + " m)\n" +
                    "x_centred [m],depth_mean [m],depth_std [m],top_mean [m],top_std [m],lines\n";
    for (std::size_t i = 0; i < mp.xc.size(); ++i)
      s += g(mp.xc[i]) + "," + g(mp.depth[i]) + "," + g(mp.depth_std[i]) + "," + g(mp.top[i]) + "," + g(mp.top_std[i]) +
           "," + std::to_string(mp.count[i]) + "\n";
    write_text(out / "mean_profile.csv", s);
    const auto ev = keel_evolution(runs, po);
    std::string k = note + "# per line D = deepest keel point - rigid thickness, W = connected width of rubble deeper than 2h around" +
                    " it (scene/keel_geometry.hpp); D, W = mean over lines x repeats; h = " +
                    g(po.h) + " m\ndelta [m],D [m],D_std [m],W [m],W_std [m],D_star [-],D_star_std [-],W_star [-]," +
                    "W_star_std [-],lines\n";
    for (const auto& e : ev)
      k += g(e.delta) + "," + g(e.D) + "," + g(e.D_std) + "," + g(e.W) + "," + g(e.W_std) + "," + g(e.D_star) + "," +
           g(e.D_star_std) + "," + g(e.W_star) + "," + g(e.W_star_std) + "," + std::to_string(e.lines) + "\n";
    write_text(out / "keel.csv", k);
    if (!ev.empty())
      summary.add("keel_final", Json().q("delta", ev.back().delta, "m").q("D", ev.back().D, "m")
                                    .q("W", ev.back().W, "m").q("D_max", ev.back().D_max, "m")
                                    .q("D_star", ev.back().D_star, "1")
                                    .q("W_star", ev.back().W_star, "1").str(2));
  }

  // Failure simultaneity (phase II, all runs pooled per run and averaged).
  bool have_failures = true;
  for (const auto& r : runs) have_failures = have_failures && !r.failures.delta.empty();
  if (have_failures) {
    FailureOptions fo;
    fo.window = std::isfinite(o.failure_window) ? o.failure_window : popt.slope_interval / 20.0;
    fo.bins = o.failure_bins;
    if (ph.found) fo.delta_min = ph.delta_II;
    std::vector<double> mf, cl;
    std::string map = note + "# failures per (delta window, y bin), run 1\ndelta [m],y [m],count\n";
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const auto m = failure_map(runs[k].failures, fo);
      const auto si = simultaneity(m);
      mf.push_back(si.mean_fraction);
      cl.push_back(si.correlation_length);
      if (k == 0)
        for (std::size_t w = 0; w < m.count.size(); ++w) {
          for (std::size_t b = 0; b < m.count[w].size(); ++b)
            map += g(m.delta0 + (w + 0.5) * m.window) + "," +
                   g(m.y_min + (b + 0.5) * (m.y_max - m.y_min) / m.count[w].size()) + "," +
                   std::to_string(m.count[w][b]) + "\n";
          map += "\n";
        }
    }
    write_text(out / "failure_map.csv", map);
    Json sj;
    sj.q("window", fo.window, "m").add("bins", std::to_string(fo.bins)).q("delta_min", fo.delta_min, "m")
        .q("fraction_of_length_failing_per_window_mean", mean_of(mf), "1")
        .q("fraction_of_length_failing_per_window_std_over_runs", std_of(mf), "1")
        .q("correlation_length_mean", mean_of(cl), "m").q("correlation_length_std_over_runs", std_of(cl), "m")
        .q("F_std_in_phase_II_mean_over_repeats", ph.F_std_II_mean, "N");
    write_text(out / "simultaneity.json", sj.str() + "\n");
    summary.add("simultaneity", sj.str(2));
  }
  write_text(out / "summary.json", summary.str() + "\n");
  std::cout << "analyze: set " << recs.front().meta.set << ", " << recs.size() << " repeat(s): delta_II = "
            << g(ph.delta_II) << " m, F_II = " << g(ph.F_II) << " N (std over delta " << g(ph.F_II_std_delta)
            << " N, over repeats " << g(ph.F_II_std_repeats) << " N) -> " << out.string() << "\n";
}

// ---------------------------------------------------------------------------------------------- thickness mode

std::string fit_json(const FitResult& f, const std::string& unit_a) {
  Json j;
  j.s("formula", f.formula).q("a", f.a, unit_a).q("a_std_error", f.a_se, unit_a).q("a_lo", f.a_lo, unit_a)
      .q("a_hi", f.a_hi, unit_a).q("intercept", f.b, "N/m").q("intercept_std_error", f.b_se, "N/m")
      .q("exponent", f.exponent, "1").q("exponent_std_error", f.exponent_se, "1").q("exponent_lo", f.exponent_lo, "1")
      .q("exponent_hi", f.exponent_hi, "1").q("pearson_r", f.r, "1").q("r2", f.r2, "1")
      .q("residual_sum_of_squares", f.sumsq, "N^2/m^2").add("converged", f.converged ? "true" : "false");
  return j.str(2);
}

void analyse_thickness(const std::vector<RunRecord>& runs, const Options& o, const fs::path& out) {
  // F_II/L scales with lambda^2: points of different scales cannot share one fit.
  for (const auto& r : runs)
    if (std::abs(r.force.meta.lambda - runs.front().force.meta.lambda) > 1e-12 * runs.front().force.meta.lambda)
      throw InputError("lambda", g(runs.front().force.meta.lambda) + " (" + runs.front().force.meta.source + ") and " +
                                     g(r.force.meta.lambda) + " (" + r.force.meta.source + ")",
                       "runs at different scales in one thickness ensemble; add --upscale");
  std::vector<ThicknessPoint> pts;
  for (const auto& r : runs) pts.push_back(thickness_point(r.force, phase_options(o, r.force.meta.lambda / o.lambda)));
  std::vector<double> h, q;
  for (const auto& p : pts) { h.push_back(p.h); q.push_back(p.q); }
  const ThicknessLawFit T = fit_thickness_law(h, q, o.confidence);
  const std::string note = header_note(runs, o);
  fs::create_directories(out);
  write_text(out / "inputs.csv", inputs_csv(runs));
  std::string s = note + "source,set,seed,commit,lambda [-],h [m],L [m],delta_II [m],F_II [N],F_II_std [N],F_II_per_L [N/m]\n";
  for (const auto& p : pts)
    s += p.source + "," + p.set + "," + std::to_string(p.seed) + "," + p.commit + "," + g(p.lambda) + "," + g(p.h) + "," +
         g(p.L) + "," + g(p.delta_II) + "," + g(p.F_II) + "," + g(p.F_II_std) + "," + g(p.q) + "\n";
  write_text(out / "thickness_points.csv", s);
  Json j;
  j.s("command", o.cmdline).s("ridgedem_commit", build_info::commit()).add("runs", std::to_string(T.n))
      .q("confidence", T.confidence, "1").add("origin", fit_json(T.origin, "N/m^2"))
      .add("linear", fit_json(T.linear, "N/m^2")).add("three_halves", fit_json(T.three_halves, "N/m^2.5"))
      .add("power", fit_json(T.power, "N/m^(1+p)")).add("power_loglog", fit_json(T.power_loglog, "N/m^(1+p)"))
      .s("verdict", T.verdict).add("synthetic", any_synthetic(runs) ? "true" : "false").add("inputs", inputs_json(runs));
  write_text(out / "thickness_fit.json", j.str() + "\n");
  write_text(out / "thickness_fit.gp",
             note + "a_origin = " + g(T.origin.a) + "  # [N/m^2]\na_linear = " + g(T.linear.a) + "  # [N/m^2]\nb_linear = " +
                 g(T.linear.b) + "  # [N/m]\na_32 = " + g(T.three_halves.a) + "  # [N/m^2.5]\nc_power = " + g(T.power.a) +
                 "  # [N/m^(1+p)]\np_power = " + g(T.power.exponent) + "\np_lo = " + g(T.power.exponent_lo) +
                 "\np_hi = " + g(T.power.exponent_hi) + "\nr_origin = " + g(T.origin.r) + "\nr_linear = " +
                 g(T.linear.r) + "\nr_32 = " + g(T.three_halves.r) + "\nr_power = " + g(T.power.r) + "\n");
  write_text(out / "fit_row.csv",
             "commit,runs,slope_origin [N/m^2],slope [N/m^2],intercept [N/m],exponent [-],exponent_lo [-],"
             "exponent_hi [-],r_origin [-],r_linear [-],r_three_halves [-],r_power [-]\n" +
                 std::string(build_info::commit()) + "," + std::to_string(T.n) + "," + g(T.origin.a) + "," +
                 g(T.linear.a) + "," + g(T.linear.b) + "," + g(T.power.exponent) + "," + g(T.power.exponent_lo) + "," +
                 g(T.power.exponent_hi) + "," + g(T.origin.r) + "," + g(T.linear.r) + "," + g(T.three_halves.r) + "," +
                 g(T.power.r) + "\n");
  std::cout << "analyze: thickness ensemble of " << T.n << " runs: " << T.verdict << " -> " << out.string() << "\n";
}

// ---------------------------------------------------------------------------------------------- synthetic data

void write_force_csv(const fs::path& p, const ForceRecord& r, const std::string& what) {
  std::string s = "# ridgedem force record csv 1\n# SYNTHETIC placeholder (" + what + "), written by: ridgedem analyze " +
                  "--synthetic\n# set = " + r.meta.set + "\n# seed = " + std::to_string(r.meta.seed) + "\n# commit = " +
                  r.meta.commit + "\n# lambda = " + g(r.meta.lambda) + "\n# h = " + g(r.meta.h) + "\n# ridge_length = " +
                  g(r.meta.L) + "\n# rigid_thickness = " + g(r.meta.rigid_thickness) + "\n# synthetic = true\n" +
                  "delta [m],F [N]\n";
  for (std::size_t i = 0; i < r.delta.size(); ++i) s += g(r.delta[i]) + "," + g(r.F[i]) + "\n";
  write_text(p, s);
}

/// A SYNTHETIC run at lab scale (lambda_case = 1) or full scale (lambda_case = lambda): force ramp to 4 m · scale,
/// plateau F_II = 2.2e3·h^1·L·(scale)^2 … chosen so that F_II/L ∝ h, profiles growing with δ, failures.
RunRecord synthetic_run(const std::string& set, double h_lab, double L_lab, double F_II_lab, double scale,
                        std::uint64_t seed, bool with_profiles, double step_lab, bool with_failures = false) {
  synthetic::ForceSpec fs;
  fs.delta_end = 10.0 * scale;
  fs.step = step_lab * scale;
  fs.delta_gap = 0.1 * scale;
  fs.delta_I = 4.0 * scale;
  fs.F_II = F_II_lab * scale * scale * scale;
  fs.noise = 0.12 * fs.F_II;
  fs.noise_corr = 3;
  fs.seed = seed;
  fs.meta.set = set;
  fs.meta.commit = std::string("synthetic@") + build_info::commit();
  fs.meta.lambda = scale;
  fs.meta.h = h_lab * scale;
  fs.meta.L = L_lab * scale;
  fs.meta.rigid_thickness = std::min(4 * h_lab * scale, 2.0);
  RunRecord r;
  r.force = synthetic::force_record(fs);
  const double h = fs.meta.h;
  if (with_profiles) {
    for (int k = 1; k <= 10; ++k) {
      const double d = k * scale;
      synthetic::ProfileSpec ps;
      ps.x_min = -40 * h;
      ps.x_max = 40 * h;
      ps.step = 0.5 * h;
      ps.rigid_thickness = fs.meta.rigid_thickness;
      ps.D = h * (1.5 + 1.1 * k) * (1 + 0.05 * std::sin(seed + k));
      const double W = h * (6 + 14 * (1 - std::exp(-k / 3.0)));
      ps.slope = 2 * (ps.D - 2 * h) / W;
      ps.level = -0.93 * h;
      ps.sail = 0.3 * ps.D;
      ps.jitter = 0.05;
      ps.delta = d;
      ps.seed = seed * 100 + k;
      r.profiles.push_back(synthetic::profile(ps));
    }
  }
  if (!with_failures) return r;
  synthetic::FailureSpec f;
  f.delta_min = 0.5 * scale;
  f.delta_max = 10 * scale;
  f.L = fs.meta.L;
  f.cluster_length = 0.08 * f.L;
  f.events_per_m = 60 / scale;
  f.seed = seed + 7;
  r.failures = synthetic::failures(f);
  return r;
}

void synthetic_paper(const fs::path& out, const Options& base) {
  const double lam = base.lambda;
  fs::create_directories(out / "records");
  struct Set { const char* name; double h, F_II; };
  // Lab-scale plateaus (N) loosely scaled as F_II ∝ h L (placeholders, not results).
  const Set sets[] = {{"S1", 0.095, 160.0}, {"S2", 0.089, 150.0}, {"S3", 0.078, 130.0}, {"S4", 0.048, 80.0}};
  std::map<std::string, std::vector<RunRecord>> lab, full;
  std::vector<RunRecord> lab_all;
  for (const auto& s : sets) {
    for (int k = 0; k < 5; ++k) {
      auto r = synthetic_run(s.name, s.h, 6.0, s.F_II, 1.0, 1000 + 10 * k + (&s - sets), true, 0.05,
                             std::string(s.name) == "S1");
      const std::string name = std::string("ls_") + s.name + "_r" + std::to_string(k + 1) + ".csv";
      r.force.meta.source = "records/" + name;
      write_force_csv(out / "records" / name, r.force, "lab-scale run");
      lab[s.name].push_back(r);
      lab_all.push_back(r);
    }
    if (std::string(s.name) == "S1" || std::string(s.name) == "S4")
      for (int k = 0; k < 3; ++k) {
        auto r = synthetic_run(s.name, s.h, 6.0, s.F_II * 1.03, lam, 2000 + 10 * k + (&s - sets), false, 0.05);
        const std::string name = std::string("fs_") + s.name + "_r" + std::to_string(k + 1) + ".csv";
        r.force.meta.source = "records/" + name;
        write_force_csv(out / "records" / name, r.force, "full-scale run");
        full[s.name].push_back(r);
      }
  }
  // Extra full-scale runs with thicker ice, S1 parameters, L/h of S1 (Fig. 7).
  std::vector<RunRecord> thick;
  for (const auto& [set, rs] : full)
    for (const auto& r : rs) thick.push_back(r);
  const double hx[] = {1.2, 1.5, 2.0, 2.5, 3.0};
  for (int k = 0; k < 5; ++k) {
    const double f = hx[k] / 0.95;  // relative to FS S1; F_II/L ∝ h → F_II ∝ h·L ∝ f²
    auto r = synthetic_run("S1x", 0.095 * f, 6.0 * f, 160.0 * f * f, lam, 3000 + k, false, 0.05);
    const std::string name = "fs_thick_h" + g(hx[k]) + ".csv";
    r.force.meta.source = "records/" + name;
    write_force_csv(out / "records" / name, r.force, "full-scale run, thicker ice");
    thick.push_back(r);
  }
  Options o = base;
  auto run_set = [&](const std::vector<RunRecord>& rs, const std::string& dir, bool up, const std::string& cmd) {
    Options oo = o;
    oo.upscale_all = up;
    oo.cmdline = cmd;
    std::vector<RunRecord> v;
    for (const auto& r : rs) v.push_back(maybe_upscale(r, oo));
    analyse_set(v, oo, out / dir);
  };
  const std::string syn = "ridgedem analyze --synthetic paper (in-memory runs incl. profiles); equivalent to ";
  run_set(lab["S1"], "fig3_S1", false, syn + "ridgedem analyze records/ls_S1_r*.csv");
  run_set(lab["S4"], "fig3_S4", false, syn + "ridgedem analyze records/ls_S4_r*.csv");
  run_set(lab["S2"], "fig4_S2", false, syn + "ridgedem analyze <S2 results with profiles>");
  for (const char* s : {"S1", "S4"}) {
    std::vector<RunRecord> v = lab[s];
    for (const auto& r : full[s]) v.push_back(r);
    std::vector<RunRecord> fsonly = full[s];
    run_set(v, std::string("figA1_") + s, true,
            syn + "ridgedem analyze records/ls_" + s + "_r*.csv records/fs_" + s + "_r*.csv --upscale");
    run_set(fsonly, std::string("figA1_") + s + "_fs", false, syn + "ridgedem analyze records/fs_" + s + "_r*.csv");
    std::vector<RunRecord> lsup;
    for (const auto& r : lab[s]) lsup.push_back(r);
    run_set(lsup, std::string("figA1_") + s + "_ls_up", true,
            syn + "ridgedem analyze records/ls_" + s + "_r*.csv --upscale");
  }
  {
    Options oo = o;
    oo.phase_start = 4.0 * lam;  // Fig. 7: F_II over delta > 40 m (full scale)
    oo.cmdline = "ridgedem analyze records/fs_*.csv --thickness-ensemble --phase-start 40";
    analyse_thickness(thick, oo, out / "fig7_fs");
    oo.upscale_all = true;
    oo.cmdline = "ridgedem analyze records/ls_*.csv --thickness-ensemble --upscale --phase-start 40";
    std::vector<RunRecord> v;
    for (const auto& r : lab_all) v.push_back(maybe_upscale(r, oo));
    analyse_thickness(v, oo, out / "fig7_ls_up");
  }
  // Fig. 2: top and side views at two δ (full scale, h = 0.95 m, L = 60 m).
  fs::create_directories(out / "fig2");
  for (double d : {20.0, 60.0}) {
    std::vector<synthetic::Polygon> top, side;
    synthetic::snapshot_views(0.95, 60.0, d, 42 + static_cast<std::uint64_t>(d), top, side);
    auto dump = [&](const std::vector<synthetic::Polygon>& P, const std::string& name, const char* ax) {
      std::string s = "# SYNTHETIC schematic snapshot (not a simulation): h = 0.95 m, L = 60 m, delta = " + g(d) +
                      " m; written by ridgedem analyze --synthetic paper\n# polygons separated by blank lines; " +
                      "index 0 (kind 1) rigid floe, index 1 (kind 0) deformable ice\n# x [m], " + ax + " [m], kind\n";
      for (int kind : {1, 0}) {  // index 0: rigid floe, index 1: deformable ice (gnuplot 'index')
        for (const auto& p : P) {
          if (p.kind != kind) continue;
          for (std::size_t i = 0; i <= p.u.size(); ++i)
            s += g(p.u[i % p.u.size()]) + " " + g(p.v[i % p.u.size()]) + " " + std::to_string(p.kind) + "\n";
          s += "\n";
        }
        s += "\n";
      }
      write_text(out / "fig2" / name, s);
    };
    dump(top, "top_d" + g(d) + ".dat", "y");
    dump(side, "side_d" + g(d) + ".dat", "z");
  }
  std::cout << "analyze: SYNTHETIC paper data written to " << out.string() << "\n";
}

void synthetic_regression(const fs::path& out, const Options& base) {
  // 8 full-scale runs, h = 0.6 … 2.4 m, F_II/L = 1.9e4·h^1 N/m with 12 % noise per sample (thickness law linear).
  fs::create_directories(out);
  std::string list;
  for (int k = 0; k < 8; ++k) {
    const double h = 0.6 + 0.25 * k, f = h / 0.95;
    auto r = synthetic_run("R", 0.095 * f, 6.0 * f, 160.0 * f * f, base.lambda, 5000 + k, false, 0.1);
    const std::string name = "run_h" + g(h) + ".csv";
    r.force.meta.source = name;
    write_force_csv(out / name, r.force, "regression ensemble run");
    list += name + "\n";
  }
  std::cout << "analyze: SYNTHETIC regression ensemble written to " << out.string() << "\n";
}

// ---------------------------------------------------------------------------------------------- entry

int run_analyze(const std::vector<std::string>& argv) {
  Args a("analyze", argv, {"--upscale", "--thickness-ensemble"},
         {"--out", "--lambda", "--phase-window", "--slope-interval", "--phase-criterion", "--phase-fraction",
          "--phase-start", "--grid-step", "--h", "--ridge-length", "--rigid-thickness", "--failure-window",
          "--failure-bins", "--confidence", "--synthetic"});
  Options o;
  o.cmdline = "ridgedem analyze";
  for (const auto& s : argv) o.cmdline += " " + s;
  auto out = a.value("--out");
  if (!out) throw UsageError("analyze: missing --out DIR");
  o.lambda = num_opt(a, "--lambda", 10.0);
  if (!(o.lambda > 0)) throw UsageError("analyze: --lambda must be positive");
  o.upscale_all = a.flag("--upscale");
  o.window = num_opt(a, "--phase-window", NAN);
  o.interval = num_opt(a, "--slope-interval", NAN);
  if (auto c = a.value("--phase-criterion")) o.criterion = parse_phase_criterion(*c);
  o.fraction = num_opt(a, "--phase-fraction", 0.15);
  o.phase_start = num_opt(a, "--phase-start", NAN);
  o.grid_step = num_opt(a, "--grid-step", 0.0);
  o.h = num_opt(a, "--h", NAN);
  o.L = num_opt(a, "--ridge-length", NAN);
  o.rigid = num_opt(a, "--rigid-thickness", NAN);
  o.failure_window = num_opt(a, "--failure-window", NAN);
  o.failure_bins = static_cast<int>(num_opt(a, "--failure-bins", 12));
  o.confidence = num_opt(a, "--confidence", 0.95);

  if (auto kind = a.value("--synthetic")) {
    a.expect_positional(0, 0, "");
    if (*kind == "paper") synthetic_paper(*out, o);
    else if (*kind == "regression") synthetic_regression(*out, o);
    else throw UsageError("analyze: --synthetic takes 'paper' or 'regression', got '" + *kind + "'");
    return kExitOk;
  }
  a.expect_positional(1, 100000, "RESULT file(s)");
  std::vector<RunRecord> runs;
  for (const auto& p : a.positional()) runs.push_back(maybe_upscale(to_run(io::read_result(p), o), o));
  if (a.flag("--thickness-ensemble")) analyse_thickness(runs, o, *out);
  else analyse_set(runs, o, *out);
  return kExitOk;
}

CommandRegistrar reg{Command{"analyze", "analyse ridging results: F-delta phases, F_II, profiles, thickness law",
                             kUsage, 40, run_analyze}};

}  // namespace
}  // namespace ridgedem::cli
