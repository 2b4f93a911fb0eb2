// ridgedem/scene/case_schema.cpp — the case schema table and its generic validation (see case_schema.hpp).
// Defaults with a physical value cite their source: [P Table 2] = Muchow & Polojärvi 2024, Table 2.
#include "scene/case_schema.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "contact/contact_params.hpp"
#include "core/error.hpp"
#include "integrate/simulation.hpp"
#include "scene/fidelity.hpp"
#include "scene/ridging_setup.hpp"

namespace ridgedem::scene {

const char* type_name(ValueType t) {
  switch (t) {
    case ValueType::number: return "number";
    case ValueType::integer: return "integer";
    case ValueType::string: return "string";
    case ValueType::boolean: return "bool";
    case ValueType::number_or_keyword: return "number or word";
    case ValueType::vector: return "array";
    case ValueType::matrix: return "array of arrays";
  }
  return "?";
}

std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

namespace {
std::string quote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      case '\r': o += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", c);
          o += b;
        } else {
          o += c;
        }
    }
  }
  return o + "\"";
}

std::string format_vector(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_number(v[i]);
  return s + "]";
}
}  // namespace

std::string format_value(const Value& v) {
  struct V {
    std::string operator()(std::monostate) const { return "(missing)"; }
    std::string operator()(double x) const { return format_number(x); }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(const std::string& s) const { return quote(s); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::vector<double>& a) const { return format_vector(a); }
    std::string operator()(const std::vector<std::vector<double>>& m) const {
      std::string s = "[";
      for (std::size_t i = 0; i < m.size(); ++i) s += (i ? ", " : "") + format_vector(m[i]);
      return s + "]";
    }
  };
  return std::visit(V{}, v);
}

std::string format_dim(const Dim& d) {
  std::string s;
  auto add = [&](const char* sym, int e) {
    if (!e) return;
    if (!s.empty()) s += " ";
    s += sym;
    if (e != 1) s += "^" + std::to_string(e);
  };
  add("M", d.M);
  add("L", d.L);
  add("T", d.T);
  return s.empty() ? "1" : s;
}

// ---------------------------------------------------------------------------------------------------------
// KeyDef

namespace {
std::string range_text(const KeyDef& k) {
  std::string s;
  auto format_number = [&](double x) {
    return k.type == ValueType::integer ? std::to_string(static_cast<long long>(x)) : scene::format_number(x);
  };
  if (k.min && k.max) {
    s = std::string(k.min_exclusive ? "(" : "[") + format_number(*k.min) + ", " + format_number(*k.max) +
        (k.max_exclusive ? ")" : "]");
    return "in " + s;
  }
  if (k.min) return std::string(k.min_exclusive ? "> " : ">= ") + format_number(*k.min);
  if (k.max) return std::string(k.max_exclusive ? "< " : "<= ") + format_number(*k.max);
  return "";
}

std::string words(const std::vector<std::string>& w) {
  std::string s;
  for (std::size_t i = 0; i < w.size(); ++i) s += (i ? ", " : "") + quote(w[i]);
  return s;
}
}  // namespace

std::string KeyDef::expectation() const {
  const std::string r = range_text(*this);
  const std::string u = unit.empty() ? "" : " [" + unit + "]";
  auto with_range = [&](std::string base) { return r.empty() ? base : base + " " + r; };
  switch (type) {
    case ValueType::number: return with_range("a number") + u;
    case ValueType::integer: return with_range("an integer") + u;
    case ValueType::boolean: return "true or false";
    case ValueType::string:
      if (!allowed.empty()) return allowed.size() == 1 ? quote(allowed[0]) : "one of " + words(allowed);
      return "a string";
    case ValueType::number_or_keyword: return words(allowed) + " or " + with_range("a number") + u;
    case ValueType::vector: {
      std::string base = length > 0 ? "an array of " + std::to_string(length) + " numbers"
                                    : "an array of at least " + std::to_string(min_length) + " numbers";
      return (r.empty() ? base : base + ", each " + r) + u;
    }
    case ValueType::matrix: {
      std::string base = "an array of at least " + std::to_string(min_length) + " arrays of " +
                         std::to_string(length) + " numbers";
      return (r.empty() ? base : base + ", each " + r) + u;
    }
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------------------
// CaseValues

const Value& CaseValues::at(const std::string& section, const std::string& key, std::size_t index) const {
  auto s = sections.find(section);
  if (s == sections.end() || index >= s->second.size())
    throw std::out_of_range("case value " + section + "[" + std::to_string(index) + "] absent");
  auto k = s->second[index].find(key);
  if (k == s->second[index].end()) throw std::out_of_range("case value " + section + "." + key + " absent");
  return k->second;
}

bool CaseValues::has(const std::string& section, const std::string& key, std::size_t index) const {
  auto s = sections.find(section);
  if (s == sections.end() || index >= s->second.size()) return false;
  return s->second[index].count(key) > 0;
}

std::size_t CaseValues::count(const std::string& section) const {
  auto s = sections.find(section);
  return s == sections.end() ? 0 : s->second.size();
}

double CaseValues::number(const std::string& s, const std::string& k, std::size_t i) const {
  const Value& v = at(s, k, i);
  if (auto* d = std::get_if<double>(&v)) return *d;
  if (auto* n = std::get_if<std::int64_t>(&v)) return static_cast<double>(*n);
  throw std::invalid_argument("case value " + s + "." + k + " is not a number");
}
std::int64_t CaseValues::integer(const std::string& s, const std::string& k, std::size_t i) const {
  return std::get<std::int64_t>(at(s, k, i));
}
const std::string& CaseValues::string(const std::string& s, const std::string& k, std::size_t i) const {
  return std::get<std::string>(at(s, k, i));
}
bool CaseValues::boolean(const std::string& s, const std::string& k, std::size_t i) const {
  return std::get<bool>(at(s, k, i));
}
const std::vector<double>& CaseValues::vector(const std::string& s, const std::string& k, std::size_t i) const {
  return std::get<std::vector<double>>(at(s, k, i));
}
const std::vector<std::vector<double>>& CaseValues::matrix(const std::string& s, const std::string& k,
                                                           std::size_t i) const {
  return std::get<std::vector<std::vector<double>>>(at(s, k, i));
}

// ---------------------------------------------------------------------------------------------------------
// Schema

Schema::Schema(std::vector<SectionDef> sections, std::vector<KeyDef> keys)
    : sections_(std::move(sections)), keys_(std::move(keys)) {}

const SectionDef* Schema::section(const std::string& name) const {
  for (const auto& s : sections_)
    if (s.name == name) return &s;
  return nullptr;
}

const KeyDef* Schema::key(const std::string& section, const std::string& name) const {
  for (const auto& k : keys_)
    if (k.section == section && k.name == name) return &k;
  return nullptr;
}

std::vector<const KeyDef*> Schema::keys_of(const std::string& section) const {
  std::vector<const KeyDef*> out;
  for (const auto& k : keys_)
    if (k.section == section) out.push_back(&k);
  return out;
}

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

std::string Schema::suggest(const std::string& section, const std::string& name) const {
  std::vector<std::string> candidates;
  if (section.empty())
    for (const auto& s : sections_) candidates.push_back(s.name);
  else
    for (const auto* k : keys_of(section)) candidates.push_back(k->name);
  std::string best;
  std::size_t best_d = 3;
  for (const auto& c : candidates) {
    std::size_t d = edit_distance(name, c);
    if (d < best_d || (d == best_d && best.empty())) {
      if (d < 3) { best = c; best_d = d; }
    }
    if (best.empty() && name.size() >= 3 && c.rfind(name, 0) == 0) best = c;
  }
  return best;
}

std::string Schema::display_path(const std::string& section, std::size_t index, const std::string& key) const {
  const SectionDef* s = this->section(section);
  std::string p = section;
  if (s && s->array) p += "[" + std::to_string(index) + "]";
  if (!key.empty()) p += "." + key;
  return p;
}

namespace {
bool in_range(const KeyDef& k, double x) {
  if (!std::isfinite(x)) return false;
  if (k.min && (k.min_exclusive ? !(x > *k.min) : !(x >= *k.min))) return false;
  if (k.max && (k.max_exclusive ? !(x < *k.max) : !(x <= *k.max))) return false;
  return true;
}

void check_value(const KeyDef& k, const std::string& path, const Value& v) {
  auto fail = [&]() { throw InputError(path, format_value(v), "expected " + k.expectation()); };
  switch (k.type) {
    case ValueType::number:
      if (auto* d = std::get_if<double>(&v)) { if (!in_range(k, *d)) fail(); } else fail();
      break;
    case ValueType::integer:
      if (auto* n = std::get_if<std::int64_t>(&v)) { if (!in_range(k, static_cast<double>(*n))) fail(); } else fail();
      break;
    case ValueType::boolean:
      if (!std::holds_alternative<bool>(v)) fail();
      break;
    case ValueType::string:
      if (auto* s = std::get_if<std::string>(&v)) {
        if (!k.allowed.empty() && std::find(k.allowed.begin(), k.allowed.end(), *s) == k.allowed.end()) fail();
      } else {
        fail();
      }
      break;
    case ValueType::number_or_keyword:
      if (auto* s = std::get_if<std::string>(&v)) {
        if (std::find(k.allowed.begin(), k.allowed.end(), *s) == k.allowed.end()) fail();
      } else if (auto* d = std::get_if<double>(&v)) {
        if (!in_range(k, *d)) fail();
      } else {
        fail();
      }
      break;
    case ValueType::vector:
      if (auto* a = std::get_if<std::vector<double>>(&v)) {
        if (k.length > 0 && static_cast<int>(a->size()) != k.length) fail();
        if (static_cast<int>(a->size()) < k.min_length) fail();
        for (double x : *a)
          if (!in_range(k, x)) fail();
      } else {
        fail();
      }
      break;
    case ValueType::matrix:
      if (auto* m = std::get_if<std::vector<std::vector<double>>>(&v)) {
        if (static_cast<int>(m->size()) < k.min_length) fail();
        for (const auto& row : *m) {
          if (k.length > 0 && static_cast<int>(row.size()) != k.length) fail();
          for (double x : row)
            if (!in_range(k, x)) fail();
        }
      } else {
        fail();
      }
      break;
  }
}
}  // namespace

void Schema::resolve(CaseValues& values) const {
  for (const auto& [name, tables] : values.sections) {
    if (!section(name)) {
      std::string hint = suggest("", name);
      throw InputError(name, "[" + name + "]", "unknown section" + (hint.empty() ? "" : " (did you mean [" + hint + "]?)"));
    }
  }
  for (const auto& sec : sections_) {
    auto& tables = values.sections[sec.name];
    if (!sec.array) {
      if (tables.empty()) {
        bool implied = false;
        for (const auto& other : sec.implied_by)
          implied = implied || (values.sections.count(other) && !values.sections[other].empty());
        if (sec.optional && !implied) {
          values.sections.erase(sec.name);
          continue;
        }
        tables.emplace_back();
      }
      if (tables.size() > 1) throw InputError(sec.name, "[[" + sec.name + "]]", "expected a single [" + sec.name + "] table");
    } else if (static_cast<int>(tables.size()) < sec.min_count) {
      throw InputError(sec.name, "(none)", "at least " + std::to_string(sec.min_count) + " [[" + sec.name +
                                               "]] table" + (sec.min_count > 1 ? "s are" : " is") + " required");
    }
    const auto defs = keys_of(sec.name);
    for (std::size_t ti = 0; ti < tables.size(); ++ti) {
      TableValues& t = tables[ti];
      for (const auto& [kname, val] : t) {
        if (!key(sec.name, kname)) {
          std::string hint = suggest(sec.name, kname);
          throw InputError(display_path(sec.name, ti, kname), format_value(val),
                           "unknown key" + (hint.empty() ? "" : " (did you mean " + sec.name + "." + hint + "?)"));
        }
      }
      for (const KeyDef* k : defs) {
        const std::string path = display_path(sec.name, ti, k->name);
        bool applies = true;
        if (!k->when_key.empty()) {
          auto c = t.find(k->when_key);
          applies = c != t.end() && std::holds_alternative<std::string>(c->second) &&
                    std::get<std::string>(c->second) == k->when_value;
        }
        auto it = t.find(k->name);
        if (!applies) {
          if (it != t.end())
            throw InputError(path, format_value(it->second),
                             "only used when " + sec.name + "." + k->when_key + " = " + quote(k->when_value));
          continue;
        }
        if (it == t.end()) {
          if (!std::holds_alternative<std::monostate>(k->default_value)) {
            t[k->name] = k->default_value;
            values.defaulted.insert(path);
          } else if (k->required) {
            throw InputError(path, "(missing)", "required: " + k->expectation());
          }
          continue;
        }
        check_value(*k, path, it->second);
      }
    }
  }
}

std::string Schema::markdown() const {
  std::ostringstream o;
  auto esc = [](std::string s) {
    std::string r;
    for (char c : s) r += (c == '|') ? std::string("\\|") : std::string(1, c);
    return r;
  };
  for (const auto& sec : sections_) {
    o << "### " << (sec.array ? "[[" + sec.name + "]]" : "[" + sec.name + "]") << "\n\n" << sec.doc << "\n\n";
    o << "| key | type | default | allowed / range | unit | dimension | description |\n";
    o << "|---|---|---|---|---|---|---|\n";
    for (const KeyDef* k : keys_of(sec.name)) {
      std::string def;
      if (std::holds_alternative<std::monostate>(k->default_value)) {
        def = k->required ? "**required**" : "(none)";
      } else {
        def = "`";
        def += format_value(k->default_value);
        def += "`";
      }
      std::string allowed;
      if (!k->allowed.empty()) allowed = words(k->allowed);
      std::string r = range_text(*k);
      if (!r.empty()) allowed += (allowed.empty() ? "" : "; ") + r;
      if (k->type == ValueType::vector && k->length > 0) allowed += (allowed.empty() ? "" : "; ") + std::to_string(k->length) + " entries";
      if (k->type == ValueType::matrix)
        allowed += (allowed.empty() ? "" : "; ") + std::string("≥ ") + std::to_string(k->min_length) + " rows of " +
                   std::to_string(k->length);
      std::string doc = k->doc;
      if (!k->when_key.empty()) doc = "(only when `" + k->when_key + " = \"" + k->when_value + "\"`) " + doc;
      std::string dim = format_dim(k->dim) + (k->scaled ? "" : " (not scaled)");
      o << "| `" << k->name << "` | " << type_name(k->type) << " | " << esc(def) << " | " << esc(allowed) << " | "
        << (k->unit.empty() ? "–" : k->unit) << " | " << dim << " | " << esc(doc) << " |\n";
    }
    o << "\n";
  }
  return o.str();
}

// ---------------------------------------------------------------------------------------------------------
// The ridgedem case schema

namespace {
constexpr Dim kNone{0, 0, 0};
constexpr Dim kLength{0, 1, 0};
constexpr Dim kTime{0, 0, 1};
constexpr Dim kVelocity{0, 1, -1};
constexpr Dim kRate{0, 0, -1};
constexpr Dim kAcceleration{0, 1, -2};
constexpr Dim kDensity{1, -3, 0};

KeyDef number(std::string sec, std::string name, Value def, std::string unit, Dim dim, std::string doc) {
  KeyDef k;
  k.section = std::move(sec);
  k.name = std::move(name);
  k.type = ValueType::number;
  k.default_value = std::move(def);
  k.required = std::holds_alternative<std::monostate>(k.default_value);
  k.unit = std::move(unit);
  k.dim = dim;
  k.doc = std::move(doc);
  return k;
}
KeyDef typed(ValueType t, std::string sec, std::string name, Value def, std::string doc) {
  KeyDef k = number(std::move(sec), std::move(name), std::move(def), "", kNone, std::move(doc));
  k.type = t;
  return k;
}
KeyDef& positive(KeyDef& k) { k.min = 0.0; k.min_exclusive = true; return k; }
KeyDef& nonneg(KeyDef& k) { k.min = 0.0; return k; }
KeyDef unscaled(KeyDef k) { k.scaled = false; return k; }
KeyDef when(KeyDef k, std::string key, std::string value) {
  k.when_key = std::move(key);
  k.when_value = std::move(value);
  return k;
}
KeyDef vec3(std::string sec, std::string name, std::vector<double> def, std::string unit, Dim dim, std::string doc) {
  KeyDef k = number(std::move(sec), std::move(name), Value{std::move(def)}, std::move(unit), dim, std::move(doc));
  k.type = ValueType::vector;
  k.length = 3;
  return k;
}

/// The Lloyd iteration keys of a tessellated floe, shared by [ridging] and [[floe]].
void add_lloyd_keys(std::vector<KeyDef>& k, const std::string& sec) {
  const RidgingParams lib;  // the library's defaults (one literal each, in ridging_setup.hpp)
  KeyDef lt = number(sec, "lloyd_tol", lib.lloyd_tol, "", kNone, "Lloyd stops when the RMS generator move < this × cell size");
  k.push_back(positive(lt));
  KeyDef li = typed(ValueType::integer, sec, "lloyd_max_iter", std::int64_t{lib.lloyd_max_iter}, "cap on Lloyd iterations");
  k.push_back(unscaled(positive(li)));
  KeyDef lr = number(sec, "lloyd_relaxation", lib.lloyd_relaxation, "", kNone,
                     "over-relaxation ω of the Lloyd moves z += ω (c − z) (1 = plain Lloyd, which needs more than 200 "
                     "iterations on lab-scale floes); a step that does not lower the CVT energy is redone plainly");
  lr.min = 1.0;
  lr.max = 2.0;
  lr.max_exclusive = true;
  k.push_back(lr);
}

/// The ice material keys, shared by [ice] (ridging) and every [[floe]] table.
void add_material_keys(std::vector<KeyDef>& k, const std::string& sec) {
    constexpr Dim kStress{1, -1, -2};
    constexpr Dim kFractureEnergy{1, 0, -2};
    KeyDef rho = number(sec, "density", 930.0, "kg m^-3", kDensity, "ice density ρ_i [P Table 2]");
    k.push_back(positive(rho));
    KeyDef E = number(sec, "E", Value{}, "Pa", kStress, "Young's modulus [P Table 1]");
    k.push_back(positive(E));
    KeyDef nu = number(sec, "nu", 0.3, "", kNone, "Poisson's ratio [P Table 2]");
    nu.min = -1.0;
    nu.min_exclusive = true;
    nu.max = 0.5;
    nu.max_exclusive = true;
    k.push_back(nu);
    KeyDef sf = number(sec, "sigma_f", Value{}, "Pa", kStress, "tensile strength of the beams [P Table 1]");
    k.push_back(positive(sf));
    KeyDef tf = number(sec, "tau_f", std::string("auto"), "Pa", kStress, "shear strength; \"auto\" = sigma_f [P Table 2]");
    tf.type = ValueType::number_or_keyword;
    tf.allowed = {"auto"};
    k.push_back(positive(tf));
    KeyDef gf = number(sec, "G_f", std::string("auto"), "J m^-2", kFractureEnergy,
                       "fracture energy (total dissipated per unit beam section area); \"auto\" = sigma_f² d̄ / E "
                       "(MODEL.md §3.5 option B: w_c = u_0 at the mean beam length d̄), which scales as λ²");
    gf.type = ValueType::number_or_keyword;
    gf.allowed = {"auto"};
    k.push_back(positive(gf));
    KeyDef z = number(sec, "damping_ratio", 0.75, "", kNone, "beam damping ratio ζ of the two-particle axial mode [P Table 2]");
    k.push_back(nonneg(z));
    const bonds::BeamSetOptions lib;  // the library's model defaults (beam_set.hpp)
    k.push_back(unscaled(typed(ValueType::string, sec, "damping", lib.damping,
                               "beam damping model (registry key in bonds/)")));
    k.push_back(unscaled(typed(ValueType::string, sec, "criterion", lib.criterion,
                               "beam failure criterion (registry key in bonds/)")));
    k.push_back(unscaled(typed(ValueType::string, sec, "softening", lib.softening,
                               "cohesive softening law (registry key in bonds/)")));
  }

/// The sections, in the order of the resolved case text.
std::vector<SectionDef> schema_sections() {
  return {
      {"case", false, 0, "What the case is: labels copied into the result's /meta."},
      {"run", false, 0, "Time stepping: step, duration, reproducibility."},
      {"water", false, 0,
       "Still water with a flat surface at z = level: buoyancy (clip at the surface) and quadratic face drag "
       "(MODEL.md §5)."},
      {"gravity", false, 0, "Uniform gravity g·direction acting at every centroid."},
      {"body", true, 0,
       "One rigid convex body per table. Its mass and inertia follow from the shape and density (exact polyhedral "
       "mass properties); the body frame is its principal frame at the centroid."},
      {"output", false, 0, "What is written to the result file, and when checkpoints are written."},
      {"ridging", false, 0,
       "The ridging experiment of the paper §2.2 (scene/ridging_setup.hpp): a tessellated, bonded floe pushed by a "
       "kinematic rear strip against a fixed rigid floe with an undercut 30° edge, between fixed side floes. "
       "Needs [ice]; [contact] is optional (defaults). A case has [ridging] or at least one [[body]].",
       true},
      {"ice", false, 0, "Material of the deformable ice: density, elasticity, strength, fracture energy, beam models "
                        "(bonds/, MODEL.md §2–3).", true},
      {"floe", true, 0,
       "One deformable ice floe per table (scene/floe_builder.hpp, MODEL.md §1.2, §2): the rectangle x ∈ [0, "
       "length], y ∈ [0, width] of the floe's own frame, cut into CVT Voronoi prisms of the given thickness and "
       "joined across every shared face by a co-rotational Timoshenko beam of the floe's ice material. The frame's "
       "origin is the rear-left corner AT THE WATERLINE of a floe floating at rest (bottom at −ρ_i/ρ_w·thickness; at "
       "the bottom when water.enabled = false), placed at `position` and turned by the axis-angle orientation about "
       "it. All floes share one beam set, so their beam models (damping, criterion, softening, damping_ratio) must "
       "agree. Floes and [[body]] bodies touch through [contact]."},
      {"contact", false, 0, "Polyhedral contact (contact/, MODEL.md §4): force law, stiffness, damping, plastic "
                            "limit, friction. Used with [ridging] or [[floe]] (present with its defaults when "
                            "omitted), or with [[body]] bodies alone when given.", true,
       {"ridging", "floe"}},
  };
}

/// The keys of [case].
void case_keys(std::vector<KeyDef>& k) {
  k.push_back(unscaled(typed(ValueType::string, "case", "name", std::string(""), "case name; empty = the case file's folder name")));
  k.push_back(unscaled(typed(ValueType::string, "case", "description", std::string(""), "free text")));
  k.push_back(unscaled(typed(ValueType::string, "case", "set", std::string(""), "parameter-set label, e.g. \"S1\"")));
  {
    KeyDef l = number("case", "lambda", 1.0, "", kNone,
                      "Cauchy–Froude scale factor this case represents (label only; 1 = not scaled)");
    k.push_back(unscaled(positive(l)));
  }
}

/// The keys of [run].
void run_keys(std::vector<KeyDef>& k) {
  {
    KeyDef dt = number("run", "dt", std::string("auto"), "s", kTime,
                       "time step; \"auto\" = dt_safety × the stable-step estimate");
    dt.type = ValueType::number_or_keyword;
    dt.allowed = {"auto"};
    k.push_back(positive(dt));
    KeyDef sf = number("run", "dt_safety", integrate::SimulationParams{}.dt_safety, "", kNone,
                       "fraction of the stable-step estimate used by dt = \"auto\" (the spectral estimate is 0.85 of "
                       "the linear limit and 0.81–0.95 of the measured one on tessellated floes, so 0.8 runs at ≈ 0.7 "
                       "of the measured limit; MODEL.md §6.2)");
    sf.min = 0.0;
    sf.min_exclusive = true;
    sf.max = 1.0;
    k.push_back(sf);
    KeyDef se = typed(ValueType::string, "run", "stable_step", std::string("spectral"),
                      "the stable-step estimate: \"spectral\" = the highest mode of the assembled lattice and contacts "
                      "(Lanczos, within a few % of the linear limit) with the hints it cannot see (contacts not yet "
                      "open, buoyancy); \"bound\" = the per-particle lattice bound (the estimate before 0.1.0 + spectral, at "
                      "0.53–0.58 of the measured limit; MODEL.md §6.2)");
    se.allowed = {"spectral", "bound"};
    k.push_back(unscaled(se));
    KeyDef si = number("run", "stable_step_interval", 1.0, "s", kTime,
                       "simulated time between repeats of the stable-step estimate during a run (series column dt_crit, "
                       "/meta dt_crit_min; it never changes the step); 0 = only at the start");
    k.push_back(nonneg(si));
    KeyDef dv = typed(ValueType::string, "run", "damping_velocity", std::string("lagged"),
                      "velocity of the beams' viscous damping: \"lagged\" = v^{n-1/2}, standard explicit DEM, whose "
                      "step limit shrinks with the damping ratio ((2/omega)(sqrt(1+zeta^2) - zeta), 0.38 x 2/omega "
                      "for the lattice's top mode at zeta = 1.13); \"midpoint\" = the average of v^{n-1/2} and "
                      "v^{n+1/2} (solved for by run.damping_iterations conjugate-gradient iterations per step), "
                      "whose limit is 2/omega (MODEL.md §6.5)");
    dv.allowed = {"lagged", "midpoint"};
    k.push_back(unscaled(dv));
    KeyDef di = typed(ValueType::integer, "run", "damping_iterations",
                      std::int64_t{integrate::SimulationParams{}.damping_iterations},
                      "conjugate-gradient iterations of the mid-step damping solve per step (run.damping_velocity = "
                      "\"midpoint\"; MODEL.md §6.5)");
    di.min = 1;
    di.max = 50;
    k.push_back(unscaled(di));
    k.push_back(typed(ValueType::boolean, "run", "allow_unstable", false,
                      "run even if dt exceeds the stable-step estimate (otherwise the case is refused)"));
    // 10 %: stable runs drift by -0.9 ... +2.8 % (cases/mini at the auto step and 2.1x it: never above 0; a floe
    // thrown into a fixed pier from an initial overlap: +2.8 % at the impact, then flat), unstable ones of
    // cases/mini exceed it within 0.02-0.04 s (2.8e-4 s: +36 %, 3.0e-4: +95 %, 3.2e-4: +62 %) (lib/MODEL.md §6).
    KeyDef lt = number("run", "ledger_tolerance", 0.10, "", kNone,
                       "stop a run whose energy ledger has made up more than this share of the energy put in "
                       "(H(t) - H(0) > tol (work_in + initial stored energy)); 0 = off");
    k.push_back(unscaled(nonneg(lt)));
    KeyDef d = number("run", "duration", Value{}, "s", kTime, "simulated time to run");
    k.push_back(positive(d));
    KeyDef seed = typed(ValueType::integer, "run", "seed", std::int64_t{0}, "seed of every random choice of the set-up");
    k.push_back(unscaled(nonneg(seed)));
    KeyDef th = typed(ValueType::integer, "run", "threads", std::int64_t{0},
                      "OpenMP threads; 0 = OMP_NUM_THREADS or all cores (the command line's --threads wins). "
                      "Results are bit-identical for the same thread count");
    th.max = 4096;
    k.push_back(unscaled(nonneg(th)));
    // The presets and their semantics live in scene/fidelity.cpp; the words allowed here are its table's names.
    std::string presets;
    for (const auto& p : fidelity_presets())
      presets += (presets.empty() ? "" : "; ") + ("\"" + p.name + "\" = " + p.doc);
    KeyDef fi = typed(ValueType::string, "run", "fidelity", fidelity_names().front(),
                      "named preset of model and step settings: " + presets +
                          ". A key given with --set always wins; `ridgedem info` lists what the preset changed "
                          "(cases/README.md \"Fidelity and defaults\")");
    fi.allowed = fidelity_names();
    k.push_back(unscaled(fi));
  }
}

/// The keys of [water].
void water_keys(std::vector<KeyDef>& k) {
  k.push_back(typed(ValueType::boolean, "water", "enabled", true, "false = no water (no buoyancy, no drag)"));
  {
    KeyDef rho = number("water", "density", 1000.0, "kg m^-3", kDensity, "water density ρ_w [P Table 2]");
    k.push_back(positive(rho));
    k.push_back(number("water", "level", 0.0, "m", kLength, "height of the still-water surface"));
    KeyDef cd = number("water", "drag_coefficient", 1.0, "", kNone, "quadratic drag coefficient C_d [P Table 2]");
    k.push_back(nonneg(cd));
    KeyDef di = typed(ValueType::integer, "water", "drag_interval", std::int64_t{hydro::WaterParams{}.drag_interval},
                      "steps between evaluations of the drag, held in between (a zero-order hold of a force that "
                      "changes on the time scale of the body's motion, not of the step; MODEL.md §5); 1 = every "
                      "step");
    di.min = 1;
    di.max = 100;
    k.push_back(unscaled(di));
  }
}

/// The keys of [gravity].
void gravity_keys(std::vector<KeyDef>& k) {
  {
    KeyDef g = number("gravity", "g", 9.81, "m s^-2", kAcceleration, "magnitude of gravity [P Table 2]");
    k.push_back(nonneg(g));
    k.push_back(vec3("gravity", "direction", {0.0, 0.0, -1.0}, "", kNone,
                     "direction of gravity (normalised; must be non-zero); the water surface stays normal to z"));
  }
}

/// The keys of [[body]].
void body_keys(std::vector<KeyDef>& k) {
  {
    k.push_back(unscaled(typed(ValueType::string, "body", "name", std::string(""), "label used in messages")));
    KeyDef shape = typed(ValueType::string, "body", "shape", Value{}, "shape kind");
    shape.required = true;
    shape.allowed = {"box", "prism", "obj"};
    k.push_back(unscaled(shape));
    KeyDef size = vec3("body", "size", {}, "m", kLength, "box edge lengths along the body's x, y, z");
    size.default_value = {};
    size.required = true;
    k.push_back(when(positive(size), "shape", "box"));
    KeyDef poly = number("body", "polygon", Value{}, "m", kLength,
                         "prism cross-section: convex polygon [[x, y], ...], counter-clockwise, in the xy plane");
    poly.type = ValueType::matrix;
    poly.length = 2;
    poly.min_length = 3;
    k.push_back(when(poly, "shape", "prism"));
    KeyDef th = number("body", "thickness", Value{}, "m", kLength, "prism height, extruded from z = -t/2 to t/2");
    k.push_back(when(positive(th), "shape", "prism"));
    KeyDef of = typed(ValueType::string, "body", "obj_file", Value{},
                      "Wavefront OBJ file (path relative to the case file)");
    of.required = true;
    k.push_back(when(unscaled(of), "shape", "obj"));
    k.push_back(when(unscaled(typed(ValueType::string, "body", "obj_object", std::string(""),
                                    "object (o/g name) in the OBJ file; empty = the file's only object")),
                     "shape", "obj"));
    KeyDef anchor = typed(ValueType::string, "body", "anchor", std::string("centroid"),
                          "what `position` places: \"centroid\" = the body's centroid; \"origin\" = the origin of "
                          "the shape's own coordinates (box centre, prism polygon origin at mid-height, OBJ origin)");
    anchor.allowed = {"centroid", "origin"};
    k.push_back(unscaled(anchor));
    k.push_back(vec3("body", "position", {0.0, 0.0, 0.0}, "m", kLength, "world position of the anchor point"));
    k.push_back(vec3("body", "orientation_axis", {0.0, 0.0, 1.0}, "", kNone,
                     "axis-angle orientation: rotation axis (normalised; non-zero), applied about the anchor point"));
    k.push_back(number("body", "orientation_angle", 0.0, "deg", kNone,
                       "axis-angle orientation: rotation angle (right-handed about orientation_axis), degrees"));
    k.push_back(vec3("body", "velocity", {0.0, 0.0, 0.0}, "m s^-1", kVelocity,
                     "initial centroid velocity; for motion = \"kinematic\" the prescribed constant velocity"));
    k.push_back(vec3("body", "angular_velocity", {0.0, 0.0, 0.0}, "rad s^-1", kRate,
                     "initial angular velocity (world frame); prescribed for \"kinematic\""));
    KeyDef rho = number("body", "density", 930.0, "kg m^-3", kDensity, "density ρ_i [P Table 2]");
    k.push_back(positive(rho));
    KeyDef motion = typed(ValueType::string, "body", "motion", std::string("free"),
                          "\"free\" = integrated; \"fixed\" = never moves; \"kinematic\" = moves with its prescribed "
                          "velocity and angular velocity");
    motion.allowed = {"free", "fixed", "kinematic"};
    k.push_back(unscaled(motion));
  }
}

/// The keys of [[floe]].
void floe_keys(std::vector<KeyDef>& k) {
  {
    auto len = [&](const char* name, const char* doc) {
      KeyDef d = number("floe", name, Value{}, "m", kLength, doc);
      d.required = true;
      k.push_back(positive(d));
    };
    k.push_back(unscaled(typed(ValueType::string, "floe", "name", std::string(""), "label used in messages")));
    len("length", "extent along the floe's own x (the uneven edge, if any, is at x = length) [m]");
    len("width", "extent along the floe's own y");
    len("thickness", "ice thickness h (the prisms' height)");
    KeyDef cs = number("floe", "cell_size", std::string("auto"), "m", kLength,
                       "mean neighbour distance d̄ of the Voronoi cells; \"auto\" = 1.5 × thickness [P Table 2]");
    cs.type = ValueType::number_or_keyword;
    cs.allowed = {"auto"};
    k.push_back(positive(cs));
    KeyDef seed = typed(ValueType::integer, "floe", "seed", std::int64_t{-1},
                        "seed of the tessellation and the uneven edge; -1 = run.seed + the table's index");
    seed.min = -1.0;
    k.push_back(unscaled(seed));
    KeyDef fa = number("floe", "front_amplitude_ratio", 0.0, "", kNone,
                       "max deviation of the uneven edge at x = length / cell size (0 = straight)");
    k.push_back(nonneg(fa));
    KeyDef fc = number("floe", "front_correlation_ratio", 3.0, "", kNone,
                       "spacing of the uneven edge's random nodes / cell size");
    k.push_back(positive(fc));
    add_lloyd_keys(k, "floe");
    k.push_back(vec3("floe", "position", {0.0, 0.0, 0.0}, "m", kLength,
                     "world position of the floe frame's origin (rear-left corner at the waterline, see the section)"));
    k.push_back(vec3("floe", "orientation_axis", {0.0, 0.0, 1.0}, "", kNone,
                     "axis-angle orientation of the floe frame about its origin: rotation axis (non-zero)"));
    k.push_back(number("floe", "orientation_angle", 0.0, "deg", kNone, "axis-angle orientation: angle, degrees"));
    k.push_back(vec3("floe", "velocity", {0.0, 0.0, 0.0}, "m s^-1", kVelocity,
                     "initial velocity of every cell; for motion = \"kinematic\" the prescribed constant velocity"));
    KeyDef motion = typed(ValueType::string, "floe", "motion", std::string("free"),
                          "every cell: \"free\" = integrated; \"fixed\" = never moves; \"kinematic\" = moves with "
                          "`velocity` (a fixed or kinematic floe still carries its beams' forces as reactions)");
    motion.allowed = {"free", "fixed", "kinematic"};
    k.push_back(unscaled(motion));
    add_material_keys(k, "floe");
  }
}

/// The keys of [output].
void output_keys(std::vector<KeyDef>& k) {
  {
    KeyDef si = number("output", "series_interval", 0.01, "s", kTime,
                       "interval of the scalar series (energies, counts); 0 = every step");
    k.push_back(nonneg(si));
    KeyDef sn = number("output", "snapshot_interval", 0.1, "s", kTime,
                       "interval of snapshots (pose and velocity of every body); 0 = only the first and last state");
    k.push_back(nonneg(sn));
    KeyDef ce = typed(ValueType::integer, "output", "checkpoint_every", std::int64_t{0},
                      "write a checkpoint every this many STEPS; 0 = off");
    ce.unit = "steps";
    k.push_back(unscaled(nonneg(ce)));
    KeyDef cw = number("output", "checkpoint_wall_interval", 300.0, "s", kTime,
                       "also write a checkpoint every this many WALL-CLOCK seconds (a kill loses at most this much work); 0 = off");
    k.push_back(unscaled(nonneg(cw)));
    k.push_back(unscaled(typed(ValueType::string, "output", "checkpoint_file", std::string(""),
                               "checkpoint path; empty = RESULT.checkpoint.h5 beside the result")));
    k.push_back(typed(ValueType::boolean, "output", "xdmf", true,
                      "write RESULT.xdmf beside the result so ParaView shows the bodies over time"));
    k.push_back(typed(ValueType::boolean, "output", "vertices", true,
                      "store world vertex positions in every snapshot (needed by the XDMF file)"));
  }
}

/// The keys of [ridging].
void ridging_keys(std::vector<KeyDef>& k) {
  {
    auto req_len = [&](const char* name, const char* doc) {
      KeyDef d = number("ridging", name, Value{}, "m", kLength, doc);
      k.push_back(positive(d));
    };
    auto ratio = [&](const char* sec, const char* name, double def, const char* doc, bool pos = true) {
      KeyDef d = number(sec, name, def, "", kNone, doc);
      k.push_back(pos ? positive(d) : nonneg(d));
    };
    req_len("h", "thickness h of the deformable ice [P Table 1]");
    req_len("floe_length", "length L_f of the deformable floe along x (18–25 m at lab scale [P Table 2])");
    req_len("floe_width", "width of the deformable floe = ridge length L (6 m at lab scale [P Table 2])");
    ratio("ridging", "cell_size_ratio", 1.5,
          "mean neighbour distance of the Voronoi cells / h (1.5 at lab scale [P Table 2]; 1 at full scale [P §2.2.2])");
    ratio("ridging", "front_amplitude_ratio", 1.0, "max deviation of the uneven front edge / cell size (0 = straight) [I]",
          false);
    ratio("ridging", "front_correlation_ratio", 3.0, "spacing of the front profile's random nodes / cell size [I]");
    add_lloyd_keys(k, "ridging");
    KeyDef v = number("ridging", "velocity", Value{}, "m s^-1", kVelocity,
                      "pushing speed of the deformable floe (0.05 m/s in the paper's lab-scale runs [P §2.2.1])");
    k.push_back(positive(v));
    ratio("ridging", "pusher_strip_ratio", 1.0,
          "depth of the kinematic rear strip / cell size: cells with centroid x below it move with the set velocity");
    ratio("ridging", "rigid_thickness_ratio", 4.0, "rigid floe thickness / h (4 [P §2.2.1])");
    KeyDef tm = number("ridging", "rigid_thickness_max", std::string("none"), "m", kLength,
                       "cap on the rigid floe thickness (\"none\" at lab scale; 2 m at full scale [P §2.2.2])");
    tm.type = ValueType::number_or_keyword;
    tm.allowed = {"none"};
    k.push_back(positive(tm));
    req_len("rigid_length", "horizontal extent of the rigid floe from its top front corner (≥ 2× the keel width) [I]");
    KeyDef sl = number("ridging", "rigid_slope", RidgingParams{}.rigid_slope_deg, "deg", kNone,
                       "slope of the rigid floe's even front edge from the horizontal, running down and away [P §2.2.1]");
    sl.min = 0.0;
    sl.min_exclusive = true;
    sl.max = 90.0;
    k.push_back(sl);
    ratio("ridging", "initial_gap_ratio", 1.0, "gap between the floe's furthest front point and the rigid floe / cell size [I]",
          false);
    KeyDef lat = typed(ValueType::string, "ridging", "lateral", std::string("side_floes"),
                       "lateral boundary: \"side_floes\" = fixed side floes with a gap [P §2.2.1]; \"periodic\" = "
                       "periodic along y with period floe_width (bodies, beams and contacts wrap across y = 0 / W; "
                       "no side floes; the rigid floe spans y from −W to 2W), the cheaper alternative");
    lat.allowed = {"side_floes", "periodic"};
    k.push_back(unscaled(lat));
    KeyDef sg = number("ridging", "side_gap", Value{}, "m", kLength,
                       "lateral gap between the deformable floe and each side floe (1 cm at lab scale [P §2.2.1])");
    k.push_back(when(positive(sg), "lateral", "side_floes"));
    KeyDef sw = number("ridging", "side_width_ratio", 4.0, "", kNone, "width of each side floe / cell size [I]");
    k.push_back(when(positive(sw), "lateral", "side_floes"));
    KeyDef pd = number("ridging", "profile_delta", Value{std::vector<double>{}}, "m", kLength,
                       "pushed distances δ at which ridge profiles are recorded (/profiles); D and W are in /series always");
    pd.type = ValueType::vector;
    k.push_back(nonneg(pd));
    ratio("ridging", "profile_bin_ratio", 0.5, "profile bin width and line half-width / cell size (MODEL.md §7.3)");
    KeyDef ff = typed(ValueType::string, "ridging", "far_field", std::string("lattice"),
                      "the intact floe far behind the ridge: \"lattice\" = simulated in full [P]; \"kinematic\" = cells "
                      "more than far_field_distance behind the ridge's footprint move with the pusher and are set free, "
                      "with their lattice state, when the footprint comes that close (MODEL.md §7.5)");
    ff.allowed = {"lattice", "kinematic"};
    k.push_back(unscaled(ff));
    KeyDef fd = number("ridging", "far_field_distance", std::string("auto"), "m", kLength,
                       "distance behind the ridge's footprint (the rearmost ice touching the rigid floe or rubble, or with a "
                       "damaged beam) beyond which cells stay kinematic; \"auto\" = 5 flexural lengths l_c");
    fd.type = ValueType::number_or_keyword;
    fd.allowed = {"auto"};
    k.push_back(when(positive(fd), "far_field", "kinematic"));
    KeyDef fi = number("ridging", "far_field_interval", std::string("auto"), "s", kTime,
                       "time between the checks for cells to set free; \"auto\" = cell size / (4 velocity)");
    fi.type = ValueType::number_or_keyword;
    fi.allowed = {"auto"};
    k.push_back(when(positive(fi), "far_field", "kinematic"));
  }
}

/// The keys of [ice].
void ice_keys(std::vector<KeyDef>& k) {
  add_material_keys(k, "ice");
}

/// The keys of [contact].
void contact_keys(std::vector<KeyDef>& k) {
  {
    constexpr Dim kStress{1, -1, -2};
    constexpr Dim kVolStiffness{1, -2, -2};
    constexpr Dim kArea{0, 2, 0};
    const contact::ContactParams lib;  // the library's defaults (contact_params.hpp)
    KeyDef law = typed(ValueType::string, "contact", "law", lib.law,
                       "elastic force law: volume_potential (energy conserving) or volume_linear (Hopkins/Yade type)");
    law.allowed = {"volume_potential", "volume_linear"};
    k.push_back(unscaled(law));
    KeyDef kv = number("contact", "stiffness", std::string("auto"), "N m^-3", kVolStiffness,
                       "volumetric stiffness k_V; \"auto\" = E / d̄ (MODEL.md §4.3)");
    kv.type = ValueType::number_or_keyword;
    kv.allowed = {"auto"};
    k.push_back(positive(kv));
    KeyDef ar = number("contact", "a_ref", std::string("auto"), "m^2", kArea,
                       "reference area of the volume potential; \"auto\" = the floe's mean shared-face area");
    ar.type = ValueType::number_or_keyword;
    ar.allowed = {"auto"};
    k.push_back(positive(ar));
    KeyDef z = number("contact", "damping_ratio", 0.3, "", kNone, "contact damping ratio ζ_c (not in the paper; MODEL.md §4.3)");
    k.push_back(nonneg(z));
    KeyDef sp = number("contact", "plastic_limit", 40e3, "Pa", kStress, "plastic limit σ_p on the contact area [P Table 2]");
    k.push_back(nonneg(sp));
    KeyDef mu = number("contact", "friction", 0.6, "", kNone, "ice–ice Coulomb friction μ [P Table 2]");
    k.push_back(nonneg(mu));
    KeyDef at = number("contact", "tangential_ratio", lib.tangential_ratio, "", kNone, "tangential / normal contact stiffness (MODEL.md §4.3)");
    k.push_back(nonneg(at));
    KeyDef tq = typed(ValueType::string, "contact", "torque", lib.torque,
                      "elastic torque: exact derivative of the potential, or the paper's centroid lever arm");
    tq.allowed = {"exact", "centroid"};
    k.push_back(unscaled(tq));
    KeyDef sk = number("contact", "skin_ratio", 0.1, "", kNone, "Verlet skin of the broad phase / cell size");
    k.push_back(positive(sk));
  }
}

Schema make_schema() {
  std::vector<KeyDef> k;
  case_keys(k);
  run_keys(k);
  water_keys(k);
  gravity_keys(k);
  body_keys(k);
  floe_keys(k);
  output_keys(k);
  ridging_keys(k);
  ice_keys(k);
  contact_keys(k);
  return Schema(schema_sections(), std::move(k));
}
}  // namespace

const Schema& case_schema() {
  static const Schema s = make_schema();
  return s;
}

}  // namespace ridgedem::scene
