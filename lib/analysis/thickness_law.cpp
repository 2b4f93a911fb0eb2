// ridgedem/analysis/thickness_law.cpp — least-squares fits of F̄_II/L against h with GSL (see the header).
#include "analysis/thickness_law.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_statistics_double.h>
#include <gsl/gsl_vector.h>

#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace ridgedem::analysis {
namespace {

struct Data {
  const std::vector<double>* h;
  const std::vector<double>* q;
};

int power_f(const gsl_vector* p, void* data, gsl_vector* f) {
  const auto* d = static_cast<Data*>(data);
  const double c = gsl_vector_get(p, 0), e = gsl_vector_get(p, 1);
  for (std::size_t i = 0; i < d->h->size(); ++i) gsl_vector_set(f, i, c * std::pow((*d->h)[i], e) - (*d->q)[i]);
  return GSL_SUCCESS;
}

int power_df(const gsl_vector* p, void* data, gsl_matrix* J) {
  const auto* d = static_cast<Data*>(data);
  const double c = gsl_vector_get(p, 0), e = gsl_vector_get(p, 1);
  for (std::size_t i = 0; i < d->h->size(); ++i) {
    const double hp = std::pow((*d->h)[i], e);
    gsl_matrix_set(J, i, 0, hp);
    gsl_matrix_set(J, i, 1, c * hp * std::log((*d->h)[i]));
  }
  return GSL_SUCCESS;
}

void score(FitResult& f, const std::vector<double>& q, const std::vector<double>& qhat) {
  f.r = pearson_r(q, qhat);
  const double m = gsl_stats_mean(q.data(), 1, q.size());
  double ss = 0, st = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    ss += (q[i] - qhat[i]) * (q[i] - qhat[i]);
    st += (q[i] - m) * (q[i] - m);
  }
  f.sumsq = ss;
  f.r2 = st > 0 ? 1 - ss / st : 0;
}

FitResult fit_mul(const std::vector<double>& h, const std::vector<double>& q, double expo, double t1,
                  const std::string& name, const std::string& formula) {
  FitResult f;
  f.name = name;
  f.formula = formula;
  std::vector<double> x(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) x[i] = expo == 1.0 ? h[i] : std::pow(h[i], expo);
  double c1, cov11, sumsq;
  gsl_fit_mul(x.data(), 1, q.data(), 1, h.size(), &c1, &cov11, &sumsq);
  f.a = c1;
  f.a_se = std::sqrt(cov11);
  // Through the origin the residual has n − 1 degrees of freedom.
  const double t = gsl_cdf_tdist_Pinv(0.5 + 0.5 * t1, static_cast<double>(h.size() - 1));
  f.a_lo = c1 - t * f.a_se;
  f.a_hi = c1 + t * f.a_se;
  f.exponent = f.exponent_lo = f.exponent_hi = expo;
  std::vector<double> qh(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) qh[i] = c1 * x[i];
  score(f, q, qh);
  return f;
}

std::string fmt(double v, int p = 3) {
  std::ostringstream s;
  s.precision(p);
  s << std::fixed << v;
  return s.str();
}

}  // namespace

double pearson_r(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) throw InputError("pearson r", std::to_string(x.size()), "need n >= 2 pairs");
  const double sx = gsl_stats_sd(x.data(), 1, x.size()), sy = gsl_stats_sd(y.data(), 1, y.size());
  if (!(sx > 0) || !(sy > 0)) throw InputError("pearson r", "variance 0", "a series has no spread");
  return gsl_stats_correlation(x.data(), 1, y.data(), 1, x.size());
}

ThicknessLawFit fit_thickness_law(const std::vector<double>& h, const std::vector<double>& q, double confidence) {
  if (h.size() != q.size()) throw InputError("thickness ensemble", "h/q", "need one force per thickness");
  if (h.size() < 3)
    throw InputError("thickness ensemble", std::to_string(h.size()) + " runs", "need at least 3 runs to fit h-laws");
  if (!(confidence > 0 && confidence < 1))
    throw InputError("confidence", std::to_string(confidence), "must lie in (0, 1)");
  for (std::size_t i = 0; i < h.size(); ++i)
    if (!(h[i] > 0) || !(q[i] > 0) || !std::isfinite(h[i]) || !std::isfinite(q[i]))
      throw InputError("thickness ensemble", "run " + std::to_string(i), "h and F_II/L must be positive and finite");
  if (!(gsl_stats_sd(h.data(), 1, h.size()) > 0))
    throw InputError("thickness ensemble", "h", "all runs have the same thickness; nothing to fit");

  gsl_set_error_handler_off();
  ThicknessLawFit T;
  T.n = h.size();
  T.confidence = confidence;
  const double n = static_cast<double>(h.size());
  const double t2 = gsl_cdf_tdist_Pinv(0.5 + 0.5 * confidence, n - 2);

  T.origin = fit_mul(h, q, 1.0, confidence, "origin", "q = a*h");
  T.three_halves = fit_mul(h, q, 1.5, confidence, "three_halves", "q = a*h^1.5");

  {
    FitResult& f = T.linear;
    f.name = "linear";
    f.formula = "q = a*h + b";
    double c0, c1, c00, c01, c11, ss;
    gsl_fit_linear(h.data(), 1, q.data(), 1, h.size(), &c0, &c1, &c00, &c01, &c11, &ss);
    f.a = c1;
    f.a_se = std::sqrt(c11);
    f.a_lo = c1 - t2 * f.a_se;
    f.a_hi = c1 + t2 * f.a_se;
    f.b = c0;
    f.b_se = std::sqrt(c00);
    std::vector<double> qh(h.size());
    for (std::size_t i = 0; i < h.size(); ++i) qh[i] = c0 + c1 * h[i];
    score(f, q, qh);
  }

  std::vector<double> lh(h.size()), lq(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) { lh[i] = std::log(h[i]); lq[i] = std::log(q[i]); }
  {
    FitResult& f = T.power_loglog;
    f.name = "power_loglog";
    f.formula = "ln q = ln c + p*ln h";
    double c0, c1, c00, c01, c11, ss;
    gsl_fit_linear(lh.data(), 1, lq.data(), 1, h.size(), &c0, &c1, &c00, &c01, &c11, &ss);
    f.a = std::exp(c0);
    f.a_se = f.a * std::sqrt(c00);
    f.a_lo = std::exp(c0 - t2 * std::sqrt(c00));
    f.a_hi = std::exp(c0 + t2 * std::sqrt(c00));
    f.exponent = c1;
    f.exponent_se = std::sqrt(c11);
    f.exponent_lo = c1 - t2 * f.exponent_se;
    f.exponent_hi = c1 + t2 * f.exponent_se;
    std::vector<double> qh(h.size());
    for (std::size_t i = 0; i < h.size(); ++i) qh[i] = f.a * std::pow(h[i], c1);
    score(f, q, qh);
  }

  {
    FitResult& f = T.power;
    f.name = "power";
    f.formula = "q = c*h^p";
    Data d{&h, &q};
    gsl_multifit_nlinear_fdf fdf;
    fdf.f = power_f;
    fdf.df = power_df;
    fdf.fvv = nullptr;
    fdf.n = h.size();
    fdf.p = 2;
    fdf.params = &d;
    gsl_multifit_nlinear_parameters par = gsl_multifit_nlinear_default_parameters();
    gsl_multifit_nlinear_workspace* w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &par, h.size(), 2);
    gsl_vector* p0 = gsl_vector_alloc(2);
    gsl_vector_set(p0, 0, T.power_loglog.a);  // start from the log-log fit
    gsl_vector_set(p0, 1, T.power_loglog.exponent);
    gsl_multifit_nlinear_init(p0, &fdf, w);
    int info = 0;
    const int status = gsl_multifit_nlinear_driver(200, 1e-12, 1e-12, 1e-12, nullptr, nullptr, &info, w);
    f.converged = status == GSL_SUCCESS;
    gsl_matrix* J = gsl_multifit_nlinear_jac(w);
    gsl_matrix* cov = gsl_matrix_alloc(2, 2);
    gsl_multifit_nlinear_covar(J, 0.0, cov);
    const gsl_vector* res = gsl_multifit_nlinear_residual(w);
    double chi2 = 0;
    gsl_blas_ddot(res, res, &chi2);
    const double s2 = chi2 / (n - 2);
    const gsl_vector* x = gsl_multifit_nlinear_position(w);
    f.a = gsl_vector_get(x, 0);
    f.exponent = gsl_vector_get(x, 1);
    f.a_se = std::sqrt(s2 * gsl_matrix_get(cov, 0, 0));
    f.exponent_se = std::sqrt(s2 * gsl_matrix_get(cov, 1, 1));
    f.a_lo = f.a - t2 * f.a_se;
    f.a_hi = f.a + t2 * f.a_se;
    f.exponent_lo = f.exponent - t2 * f.exponent_se;
    f.exponent_hi = f.exponent + t2 * f.exponent_se;
    std::vector<double> qh(h.size());
    for (std::size_t i = 0; i < h.size(); ++i) qh[i] = f.a * std::pow(h[i], f.exponent);
    score(f, q, qh);
    gsl_matrix_free(cov);
    gsl_vector_free(p0);
    gsl_multifit_nlinear_free(w);
  }

  // Verdict from the free exponent's interval, with the r values for context.
  const FitResult& P = T.power;
  const bool has1 = P.exponent_lo <= 1.0 && 1.0 <= P.exponent_hi;
  const bool has32 = P.exponent_lo <= 1.5 && 1.5 <= P.exponent_hi;
  std::string iv = "power-law exponent p = " + fmt(P.exponent) + " [" + fmt(P.exponent_lo) + ", " +
                   fmt(P.exponent_hi) + "] (" + fmt(100 * confidence, 0) + " % interval, n = " + std::to_string(T.n) + ")";
  std::string v;
  if (has1 && !has32) v = iv + " contains 1 and excludes 3/2: the data support F_II/L proportional to h (linear), not h^(3/2).";
  else if (has32 && !has1) v = iv + " contains 3/2 and excludes 1: the data support F_II/L proportional to h^(3/2), not h.";
  else if (has1 && has32) v = iv + " contains both 1 and 3/2: the data cannot distinguish a linear law from h^(3/2).";
  else v = iv + " contains neither 1 nor 3/2: neither law fits; the exponent is " + fmt(P.exponent) + ".";
  v += " Pearson r: origin " + fmt(T.origin.r, 4) + ", linear " + fmt(T.linear.r, 4) + ", h^1.5 " +
       fmt(T.three_halves.r, 4) + ", power " + fmt(T.power.r, 4) + ".";
  if (!P.converged) v += " (the nonlinear power fit did not converge; see power_loglog)";
  T.verdict = v;
  return T;
}

}  // namespace ridgedem::analysis
