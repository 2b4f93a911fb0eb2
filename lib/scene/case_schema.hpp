// ridgedem/scene/case_schema.hpp — the case-file schema as data (one KeyDef per key: type, default, range, words,
// unit, dimension M^a L^b T^c with its Cauchy–Froude exponent 3a + b + c/2, doc) and its generic validation:
// resolve() refuses unknown, ill-typed, out-of-range, missing and inapplicable (`when`) keys and fills defaults.
// The only place defaults live; `ridgedem schema --markdown` prints it. Scaling: lib/MODEL.md §7.4.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

namespace ridgedem::scene {

/// Physical dimension as exponents of mass, length and time.
struct Dim {
  int M = 0, L = 0, T = 0;
  bool operator==(const Dim&) const = default;
};

enum class ValueType : std::uint8_t {
  number,             ///< floating point (an integer literal is accepted)
  integer,            ///< 64-bit integer
  string,             ///< free text, or one of `allowed` if that list is non-empty
  boolean,
  number_or_keyword,  ///< a number or one of the words in `allowed` (e.g. dt = "auto")
  vector,             ///< array of numbers; `length` entries if length > 0, else at least `min_length`
  matrix,             ///< array of arrays of numbers (rows of `length` entries), at least `min_length` rows
};

const char* type_name(ValueType t);

/// A resolved value. Vectors and matrices hold numbers only.
using Value = std::variant<std::monostate, double, std::int64_t, std::string, bool, std::vector<double>,
                           std::vector<std::vector<double>>>;

/// Human-readable rendering of a value in TOML syntax (for messages and the resolved case text).
/// Doubles are written in the shortest form that reads back to the same bits.
std::string format_value(const Value& v);
std::string format_number(double x);

struct KeyDef {
  std::string section;  ///< "run", "body", ...
  std::string name;     ///< "dt", "position", ...
  ValueType type = ValueType::number;
  Value default_value;  ///< std::monostate = no default
  bool required = false;
  std::optional<double> min, max;  ///< inclusive bounds unless *_exclusive (numbers, integers, vector entries)
  bool min_exclusive = false, max_exclusive = false;
  std::vector<std::string> allowed;  ///< permitted words (string, number_or_keyword)
  int length = 0;      ///< vector length / matrix row length (0 = any)
  int min_length = 0;  ///< minimum vector length / number of matrix rows
  std::string unit;    ///< SI unit text, "" for dimensionless
  Dim dim;             ///< physical dimension
  bool scaled = true;  ///< false for counts, seeds, wall-clock times, names
  std::string when_key, when_value;  ///< applies only if key `when_key` of the same table equals `when_value`
  std::string doc;

  std::string path() const { return section + "." + name; }
  /// Exponent of λ under Cauchy–Froude scaling: 3 M + L + T/2 (0 when !scaled).
  double scale_exponent() const { return scaled ? 3.0 * dim.M + dim.L + 0.5 * dim.T : 0.0; }
  /// "a number in (0, 1]", "one of free, fixed, kinematic", ... for error messages.
  std::string expectation() const;
};

struct SectionDef {
  std::string name;
  bool array = false;  ///< [[name]] (array of tables) rather than [name]
  int min_count = 0;   ///< minimum number of tables (arrays only)
  std::string doc;
  bool optional = false;  ///< plain section that may be absent altogether (then no defaults are filled in)
  std::vector<std::string> implied_by; ///< optional section created with its defaults whenever one of these
                                       ///< other sections is present (non-empty)
};

/// One table of values: key name -> value.
using TableValues = std::map<std::string, Value>;

/// All values of a case, by section; a plain section has exactly one table (possibly empty before resolve).
struct CaseValues {
  std::map<std::string, std::vector<TableValues>> sections;
  /// Display paths ("run.dt", "floe[1].density") of the keys Schema::resolve filled with their default.
  std::set<std::string> defaulted;

  /// Resolved value of section[index].key; throws std::out_of_range if absent.
  const Value& at(const std::string& section, const std::string& key, std::size_t index = 0) const;
  bool has(const std::string& section, const std::string& key, std::size_t index = 0) const;
  std::size_t count(const std::string& section) const;
  double number(const std::string& section, const std::string& key, std::size_t index = 0) const;
  std::int64_t integer(const std::string& section, const std::string& key, std::size_t index = 0) const;
  const std::string& string(const std::string& section, const std::string& key, std::size_t index = 0) const;
  bool boolean(const std::string& section, const std::string& key, std::size_t index = 0) const;
  const std::vector<double>& vector(const std::string& section, const std::string& key, std::size_t index = 0) const;
  const std::vector<std::vector<double>>& matrix(const std::string& section, const std::string& key,
                                                 std::size_t index = 0) const;
};

class Schema {
 public:
  Schema(std::vector<SectionDef> sections, std::vector<KeyDef> keys);

  const std::vector<SectionDef>& sections() const { return sections_; }
  const std::vector<KeyDef>& keys() const { return keys_; }
  const SectionDef* section(const std::string& name) const;
  const KeyDef* key(const std::string& section, const std::string& name) const;
  /// Keys of a section in declaration order.
  std::vector<const KeyDef*> keys_of(const std::string& section) const;

  /// The closest known name (edit distance ≤ 2, or a prefix) among sections (if section empty) or the keys of
  /// `section`; "" if none is close.
  std::string suggest(const std::string& section, const std::string& name) const;

  /// Key path for messages: "run.dt", or "body[2].density" for arrays of tables.
  std::string display_path(const std::string& section, std::size_t index, const std::string& key) const;

  /// Checks every value (range, allowed words, lengths, conditions), refuses missing required keys and keys
  /// that do not apply, fills defaults, and adds an empty table for absent plain sections. Types are assumed
  /// already checked by the reader. Throws InputError naming the key path, the value and what was expected.
  void resolve(CaseValues& values) const;

  /// Markdown documentation of every section and key (for cases/README.md: `ridgedem schema --markdown`).
  std::string markdown() const;

 private:
  std::vector<SectionDef> sections_;
  std::vector<KeyDef> keys_;
};

/// The case schema of ridgedem (case_schema.cpp).
const Schema& case_schema();

/// Dimension as text, e.g. "M L^-1 T^-2" or "1".
std::string format_dim(const Dim& d);

}  // namespace ridgedem::scene
