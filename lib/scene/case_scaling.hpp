// ridgedem/scene/case_scaling.hpp — Cauchy–Froude scaling of a whole case by a length factor λ.
//
// Model: Muchow & Polojärvi (2024) §2.2.2, Eq. 2 (h, σ, E ×λ; v ×√λ; densities, friction and g unchanged),
// generalised by dimension (MODEL.md §7.4): a quantity of dimension M^a L^b T^c is multiplied by λ^e with
// e = 3a + b + c/2 (KeyDef::scale_exponent(); masses scale as λ³ because densities are kept). So lengths ×λ,
// stresses, moduli and strengths ×λ, velocities ×√λ, rates ×λ^(-1/2), fracture energy ×λ², areas ×λ², times ×√λ,
// volumetric contact stiffness ×1, densities, g, ratios and angles ×1. Which keys scale follows from the schema
// (dimension and `scaled` flag) only; there is no hand-kept list of scaled keys.
//
// Keyword values ("auto", "none") of number-or-word keys are not numbers and are handled by one small table
// (derived_keywords()):
//   * derived defaults whose value follows from other keys of the same case are resolved to numbers BEFORE
//     scaling and then scaled like any number: ice.tau_f = sigma_f, ice.G_f = sigma_f² (cell_size_ratio·h)/E,
//     contact.stiffness = E/(cell_size_ratio·h) (the formulas of case_spec.cpp and ridging_setup.cpp; the
//     verification rung checks them bit for bit against both);
//   * keywords that stay: run.dt = "auto" (dt_safety × the stable-step estimate of the scaled scene, which
//     itself scales as √λ), contact.a_ref = "auto" (mean shared-face area of the tessellation: geometry-derived,
//     it scales exactly as λ² with the scaled case), ridging.rigid_thickness_max = "none".
//
// Exactness: λ^e is computed without std::pow, by repeated multiplication by λ and by sqrt(λ) (correctly
// rounded), and a negative exponent DIVIDES by λ^|e| — so for λ = 4 every factor is an exact power of two and
// the scaled values are exact; scaling by λ then by 1/λ returns the original bits for λ = 4 and agrees to
// round-off (a few ulp) for λ = 10.
//
// Assumptions: the case has been resolved (Schema::resolve: every default filled). OBJ bodies are refused (the
// vertices in the file would not be scaled). Pure functions; no files, no printing.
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

/// Replaces the derived "auto" defaults (ice.tau_f, ice.G_f, contact.stiffness) by their numbers. Resolved
/// values expected. Returns one note per resolved key ("ice.G_f = 0.000... (auto: sigma_f^2 d / E)").
std::vector<std::string> resolve_derived_defaults(CaseValues& values);

struct ScaledCase {
  CaseValues values;               ///< every value explicit; case.lambda = old × λ
  std::vector<std::string> notes;  ///< derived defaults resolved, keywords kept (one line each)
};

/// The case scaled by λ (> 0): derived defaults resolved first, then every `scaled` number, vector and matrix
/// multiplied by λ^(scale_exponent) (λ^e exact in the sense above), keywords kept per keyword_rules(), unscaled
/// keys untouched, case.lambda multiplied by λ. Throws InputError for an OBJ body or an unclassified keyword.
ScaledCase scale_case(const CaseValues& values, const Schema& schema, double lambda);

/// Builds the scene of `spec` and constructs its Simulation, so that a fixed run.dt above the stable-step
/// estimate is refused as for any case; rethrows that refusal as InputError("run.dt", ...) suggesting
/// run.dt = "auto". Returns the step that would be used [s]. (Costs the scene set-up: tessellation + Lloyd.)
double check_time_step(const CaseSpec& spec);

}  // namespace ridgedem::scene
