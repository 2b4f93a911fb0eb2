// ridgedem/analysis/upscaling.hpp — Cauchy–Froude upscaling of a record from one scale to a λ times larger one.
//
// Muchow & Polojärvi (2024), Eqs. 2–3: lengths ×λ (δ, h, L, profile coordinates), forces ×λ³ (F_FS = λ³ F_LS);
// hence F/L ×λ². The factors are formed once (λ·λ·λ) and applied by one multiplication per value, so the result
// is the correctly rounded product (bit-exact for powers of two). meta.lambda is multiplied by λ.
#pragma once
#include "analysis/records.hpp"

namespace ridgedem::analysis {

/// F×λ³, δ×λ, h×λ, L×λ, rigid thickness ×λ, meta.lambda×λ. Throws InputError unless λ > 0 and finite.
ForceRecord upscale(const ForceRecord& r, double lambda);
/// Profile coordinates and δ ×λ.
ProfileSnapshot upscale(const ProfileSnapshot& p, double lambda);
/// Failure positions and δ ×λ.
FailureRecord upscale(const FailureRecord& f, double lambda);
/// All parts of a run.
RunRecord upscale(const RunRecord& r, double lambda);

}  // namespace ridgedem::analysis
