// ridgedem/scene/case_scaling.hpp — Cauchy–Froude scaling of a whole case by a length factor λ (paper §2.2.2,
// Eq. 2; lib/MODEL.md §7.4): a key of dimension M^a L^b T^c is multiplied by λ^(3a + b + c/2), computed exactly
// (no std::pow; λ = 4 is exact both ways). Derived "auto" values are resolved first by the rules of resolve();
// run.dt and contact.a_ref "auto" stay (they follow the scaled scene). OBJ bodies are refused. No files, no printing.
#pragma once
#include <string>
#include <vector>

#include "scene/case_schema.hpp"
#include "scene/case_spec.hpp"

namespace ridgedem::scene {

/// λ^e for an integer or half-integer e (throws std::invalid_argument otherwise, or if λ <= 0):
/// repeated multiplication by λ and at most one factor sqrt(λ); e < 0 gives 1 / λ^|e|.
double scale_power(double lambda, double exponent);

/// x · λ^e, where a negative e divides by λ^|e| (one rounding per step instead of a reciprocal's two).
double scale_number(double x, double lambda, double exponent);

/// How a keyword of a number-or-word key is treated by scaling.
struct KeywordRule {
  std::string path;     ///< "ice.G_f"
  std::string keyword;  ///< "auto"
  bool derived;         ///< true: resolved to a number (then scaled); false: kept as the keyword
  std::string reason;   ///< formula or why it stays (for the output's comments)
};

/// Every keyword of every number-or-word key of the ridgedem schema, classified.
const std::vector<KeywordRule>& keyword_rules();

/// Replaces the derived "auto" defaults (tau_f, G_f, floe cell_size, contact.stiffness) by the numbers resolve()
/// computes. Resolved values of a valid case expected. Returns one note per resolved key ("ice.G_f = 0.000... (auto: sigma_f^2 d / E)").
std::vector<std::string> resolve_derived_defaults(CaseValues& values);

struct ScaledCase {
  CaseValues values;               ///< every value explicit; case.lambda = old × λ
  std::vector<std::string> notes;  ///< derived defaults resolved, keywords kept (one line each)
};

/// The case scaled by λ (> 0): derived defaults resolved first, then every `scaled` number, vector and matrix
/// multiplied by λ^(scale_exponent) (λ^e exact in the sense above), keywords kept per keyword_rules(), unscaled
/// keys untouched, case.lambda multiplied by λ. Throws InputError for an OBJ body or an unclassified keyword.
ScaledCase scale_case(const CaseValues& values, const Schema& schema, double lambda);

/// Builds the scene of `spec` (build_scene: no Simulation), so that a fixed run.dt above the stable-step estimate
/// is refused as for any case; rethrows that refusal as InputError("run.dt", ...) suggesting run.dt = "auto".
/// Returns the step that would be used [s]. (Costs the scene set-up: tessellation + Lloyd.)
double check_time_step(const CaseSpec& spec);

}  // namespace ridgedem::scene
