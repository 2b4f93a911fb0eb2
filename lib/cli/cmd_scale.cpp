// `ridgedem scale` — writes the Cauchy–Froude twin of a case scaled by λ (paper Eq. 2; scene/case_scaling.hpp
// does the work) as a full resolved case (every value explicit) on stdout, with a header comment naming the
// source, λ and the command. --set overrides apply to the SCALED case (values at the new scale, not scaled) and
// are marked on their lines. A fixed run.dt above the scaled scene's stable-step estimate is refused (the scene
// is built, scene::check_time_step), suggesting run.dt = "auto".
#include <cmath>
#include <iostream>
#include <sstream>

#include "cli/args.hpp"
#include "core/build_info.hpp"
#include "io/case_reader.hpp"
#include "scene/case_scaling.hpp"

namespace ridgedem::cli {
namespace {

double parse_lambda(const std::string& s) {
  try {
    std::size_t pos = 0;
    const double v = std::stod(s, &pos);
    if (pos == s.size() && v > 0.0 && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw UsageError("scale: option --lambda needs a positive number, got '" + s + "'");
}

std::string shell_word(const std::string& a) {
  if (!a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=./,:[]@%") ==
                        std::string::npos)
    return a;
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// "section.key" (index stripped) of an override "section[i].key=value".
std::string override_path(const std::string& o) {
  std::string p = o.substr(0, o.find('='));
  while (!p.empty() && p.back() == ' ') p.pop_back();
  while (!p.empty() && p.front() == ' ') p.erase(p.begin());
  if (auto b = p.find('['); b != std::string::npos && b < p.find('.')) p.erase(b, p.find(']', b) - b + 1);
  return p;
}

/// Appends a marker comment to the lines of the keys set by --set.
std::string mark_overrides(const std::string& text, const std::vector<std::string>& overrides) {
  std::vector<std::string> paths;
  for (const auto& o : overrides) paths.push_back(override_path(o));
  std::istringstream in(text);
  std::ostringstream out;
  std::string line, section;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '[') {
      section = line.substr(line.find_first_not_of('['));
      section = section.substr(0, section.find(']'));
    } else if (auto eq = line.find(" = "); eq != std::string::npos && line[0] != '#') {
      const std::string path = section + "." + line.substr(0, eq);
      for (const auto& p : paths)
        if (p == path) {
          line += line.find('#') == std::string::npos ? "  # <- --set override after scaling (not scaled)"
                                                      : " <- --set override after scaling (not scaled)";
          break;
        }
    }
    out << line << "\n";
  }
  return out.str();
}

int run_scale(const std::vector<std::string>& argv) {
  Args args("scale", argv, {}, {"--lambda"}, {"--set"});
  args.expect_positional(1, 1, "case file (usage: ridgedem scale CASE.toml --lambda L)");
  const auto lam_text = args.value("--lambda");
  if (!lam_text) throw UsageError("scale: missing --lambda L");
  const double lambda = parse_lambda(*lam_text);
  const std::string path = args.positional()[0];
  const auto overrides = args.values("--set");

  const scene::CaseSpec source = io::read_case_file(path);
  const scene::ScaledCase scaled = scene::scale_case(source.values, scene::case_schema(), lambda);
  // Re-read the scaled case through the ordinary reader: the overrides pass the same checks as in any case.
  const scene::CaseSpec out = io::read_case_text(io::resolved_case_text(scaled.values), "scaled " + path,
                                                 source.base_dir, overrides, source.info.name);
  if (out.run.dt) scene::check_time_step(out);

  std::string command = "ridgedem scale";
  for (const auto& a : argv) command += " " + shell_word(a);
  std::ostringstream h;
  h << "# Cauchy-Froude scaled case written by `ridgedem scale` (ridgedem " << build_info::version() << ").\n"
    << "# source: " << path << " (case.lambda " << scene::format_number(source.info.lambda) << " -> "
    << scene::format_number(out.info.lambda) << ")\n"
    << "# lambda = " << scene::format_number(lambda)
    << ": every dimensional key x lambda^(3M + L + T/2) of its dimension (paper Eq. 2): lengths, h, E, strengths,\n"
    << "#   plastic limit x lambda; velocities, times, output intervals x sqrt(lambda); G_f, areas x lambda^2;\n"
    << "#   densities, g, friction, ratios, angles, k_V (N m^-3) unchanged; unscaled keys (counts, seeds, names) "
       "untouched.\n"
    << "# command: " << command << "\n";
  for (const auto& n : scaled.notes) {
    bool overridden = false;  // a note on a key that --set replaced would mislead
    for (const auto& o : overrides) overridden = overridden || n.rfind(override_path(o) + " ", 0) == 0;
    if (!overridden) h << "# " << n << "\n";
  }
  if (!overrides.empty()) {
    h << "# overrides applied AFTER scaling (values at the new scale, not scaled); derived values above are not\n"
      << "#   re-derived from them (pass e.g. --set ice.G_f=auto for that):\n";
    for (const auto& o : overrides) h << "#   --set " << o << "\n";
  }
  std::cout << h.str() << mark_overrides(io::resolved_case_text(out.values), overrides);
  return kExitOk;
}

CommandRegistrar reg{Command{
    "scale", "write the Cauchy-Froude scaled twin of a case (paper Eq. 2)",
    "usage: ridgedem scale CASE.toml --lambda L [--set section.key=value ...] > SCALED.toml\n\n"
    "Multiplies every dimensional value of the case by L^(3M + L + T/2) of its dimension (lengths x L,\n"
    "stresses and strengths x L, velocities and times x sqrt(L), fracture energy x L^2; densities, g,\n"
    "friction and ratios unchanged) and writes the full resolved case (every value explicit) to stdout.\n"
    "Derived \"auto\" values (ice.tau_f, ice.G_f, contact.stiffness) are resolved to numbers before scaling;\n"
    "run.dt = \"auto\" and contact.a_ref = \"auto\" stay. case.lambda is multiplied by L.\n\n"
    "  --lambda L             length scale factor (> 0; 10 = lab to full scale in the paper)\n"
    "  --set section.key=V    override a value of the SCALED case (repeatable; marked in the output)\n\n"
    "A fixed run.dt above the scaled case's stable-step estimate is refused (exit 1): use run.dt = \"auto\".",
    35, run_scale}};

}  // namespace
}  // namespace ridgedem::cli
