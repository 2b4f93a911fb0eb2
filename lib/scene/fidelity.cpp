// ridgedem/scene/fidelity.cpp — the presets of run.fidelity (one line an entry: key, value, reason) and
// apply_fidelity() (see fidelity.hpp). P = Muchow & Polojärvi (2024), The Cryosphere 18, 4765.
#include "scene/fidelity.hpp"

#include "core/error.hpp"

namespace ridgedem::scene {

const std::vector<FidelityPreset>& fidelity_presets() {
  static const std::vector<FidelityPreset> presets = {
      {"paper", false,
       "the case as written (the case files carry the paper's values, marked [P]), and the paper's own model "
       "choices where the case file leaves a key out",
       {
           {"contact.torque", std::string("centroid"),
            "the whole contact force acts at the centroid of the overlap volume [P §2.1: \"the point of application "
            "of the force located at the centroid of this overlap volume\"], the model of Polojärvi (2022, Comput. "
            "Struct. 269, 106828) that P uses"},
       }},
      {"fast", true,
       "the knee of the accuracy-vs-speed chart (validation/accuracy-speed/, 30 paired seeds a knob on cases/mini): "
       "its values replace the case's even where the case file gives them",
       {
           {"run.dt", std::string("auto"),
            "dt_safety x the spectral stable-step estimate instead of the paper's fixed step: 8.8x fewer steps for "
            "lab/S1, 1.2x for lab/S4 (cases/README.md \"Time steps\"); on cases/mini, 30 paired seeds against half "
            "this step: F_mean -0.3 % [-1.5, +0.9], D* +4.6 % [-1.8, +10.9], broken beams -2.8 % [-5.4, -0.2] "
            "(validation/accuracy-speed/README.md)"},
           {"run.damping_velocity", std::string("midpoint"),
            "the beams' damping at the mid-step velocity (lib/MODEL.md 6.5): the explicit limit becomes 2/omega "
            "instead of 0.38-0.40 x 2/omega, 2.6x fewer steps at the same dt_safety (lab/S1 auto step 4.6e-4 s "
            "instead of 1.75e-4 s); on cases/mini, 30 paired seeds against the reference (lagged, half the auto "
            "step): F_mean -0.3 % [-1.4, +0.8], D* +5.0 % [-1.0, +11.0], broken beams +0.8 % [-1.8, +3.4] at 4.3x "
            "fewer particle-steps (validation/accuracy-speed/README.md)"},
           // An entry is one line {key, value, reason}; the key must be a plain-section key of case_schema.cpp
           // (test_fidelity checks every entry against the schema).
           {"ridging.far_field", std::string("kinematic"),
            "the intact floe more than 5 flexural lengths behind the ridge moves with the pusher until the ridge "
            "comes close (lib/MODEL.md 7.5): half the cost of a step on lab/S1's first window "
            "(validation/speed/README.md); 30 paired seeds on an 8 m floe resolve no bias (F_mean +0.3 % [-1.5, "
            "+2.0], D* +2.1 % [-2.3, +6.6]: validation/accuracy-speed/far-field/)"},
           {"water.drag_interval", std::int64_t{8},
            "the drag evaluated every 8 steps and held in between (lib/MODEL.md 5): 6-11 % less wall time on lab/S1 "
            "at delta = 4 m (validation/speed/README.md); on cases/mini, 30 paired seeds against the every-step "
            "drag of the same settings: F_mean -0.2 % [-1.4, +0.9], D* -2.2 % [-9.6, +5.2], broken beams -0.7 % "
            "[-3.0, +1.5] (validation/accuracy-speed/README.md)"},
           {"contact.torque", std::string("exact"),
            "the library default: the elastic torque is -dW/dtheta, so contacts conserve energy in rotation too "
            "(contact rung test_energy); the centroid lever is not cheaper per contact (the overlap's moments are "
            "computed either way, contact/pair_force.cpp), and 30 paired seeds on cases/mini show no difference "
            "from it (F_mean -0.4 % [-2.0, +1.1], D* -3.6 % [-8.8, +1.6]: validation/accuracy-speed/README.md)"},
       }},
  };
  return presets;
}

const FidelityPreset* fidelity_preset(const std::string& name) {
  for (const auto& p : fidelity_presets())
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> fidelity_names() {
  std::vector<std::string> names;
  for (const auto& p : fidelity_presets()) names.push_back(p.name);
  return names;
}

std::string FidelityChange::note(const std::string& fidelity) const {
  return "from run.fidelity = " + fidelity + (case_gave ? " (the case gives " : " (the default is ") +
         format_value(was) + ")";
}

std::string FidelityResolution::summary() const {
  std::string o;
  for (const FidelityChange& c : changes) o += c.path + " = " + format_value(c.value) + " " + c.note(name) + "\n";
  for (const std::string& k : kept) o += k + ": --set wins over run.fidelity = " + name + "\n";
  return o;
}

FidelityResolution apply_fidelity(CaseValues& values, const std::set<std::string>& command_line) {
  const Schema& schema = case_schema();
  FidelityResolution r;
  r.name = values.string("run", "fidelity");
  const FidelityPreset* preset = fidelity_preset(r.name);
  // The schema's allowed words are fidelity_names(), so this is a defect of the table, not of the case.
  if (!preset) throw Error("run.fidelity = \"" + r.name + "\" has no preset (scene/fidelity.cpp)");
  for (const FidelityEntry& e : preset->entries) {
    const auto dot = e.path.find('.');
    const std::string sec = e.path.substr(0, dot), key = e.path.substr(dot + 1);
    const SectionDef* sd = schema.section(sec);
    if (!sd || sd->array || !schema.key(sec, key))
      throw Error("run.fidelity = \"" + r.name + "\": entry " + e.path + " is not a key of a plain section");
    if (!values.has(sec, key)) continue;  // the key does not apply to this case
    if (command_line.count(e.path)) {
      r.kept.push_back(e.path);
      continue;
    }
    const bool from_default = values.defaulted.count(e.path) > 0;
    if (!preset->over_case && !from_default) continue;
    Value& v = values.sections[sec][0][key];
    if (format_value(v) == format_value(e.value)) continue;  // already the preset's value: no change
    r.changes.push_back({e.path, e.value, v, !from_default, e.reason});
    v = e.value;
    values.defaulted.erase(e.path);
  }
  schema.resolve(values);  // the entries' values pass the same checks as the user's (idempotent otherwise)
  return r;
}

}  // namespace ridgedem::scene
