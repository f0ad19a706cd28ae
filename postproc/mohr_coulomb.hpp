#pragma once
// Mohr-Coulomb envelope of a group of peak states.
//
// The criterion τ = σ·tanΦ + c, written for the extreme principal stresses of each
// peak state, is the straight line
//     t = s·sinΦ + c·cosΦ,   s = (σ1 + σ3)/2,  t = (σ1 − σ3)/2
// in the s–t plane (the Mohr circle of radius t centred at s touches the envelope).
// It is fitted by ordinary least squares, t = a·s + b, so a = sinΦ and b = c·cosΦ.
//
// Statistical model (what the standard errors mean): s is taken as exact and t carries
// independent errors of one common variance, estimated from the residuals with n − 2
// degrees of freedom. The reported ±1 standard error is then a 1-sigma interval whose
// coverage is P(|T_dof| ≤ 1) for Student's T with `dof` degrees of freedom: 68.3% for
// many points, 64.4% for 8 points. Use the Student quantile for a stated confidence.
//
// Φ < 0 or c < 0 are reported as fitted, never clamped: on a dry group, c scattering
// around 0 within its error is the expected answer, and clamping would bias it.
//
// Units: stresses in Pa, positive in compression (DESIGN.md, Conventions); Φ in degrees.
#include <cstddef>
#include <vector>

namespace pendular::post {

/// Principal stresses at peak, Pa, compression positive, sigma1 ≥ sigma3.
struct PeakState {
  double sigma1 = 0.0;
  double sigma3 = 0.0;
};

/// Least-squares Mohr-Coulomb envelope.
struct EnvelopeFit {
  std::size_t n = 0;   // peak states fitted
  std::size_t dof = 0; // n − 2: degrees of freedom of the residual variance
  double phi_deg = 0.0;
  double c = 0.0; // Pa
  // false for exactly two points: the line through them is exact and nothing is left to
  // estimate an error from. The standard errors below are then 0 and must not be read
  // as "no error"; check this flag first.
  bool has_uncertainty = false;
  double phi_se_deg = 0.0;
  double c_se = 0.0;             // Pa
  double slope = 0.0;            // a = sinΦ
  double intercept = 0.0;        // b = c·cosΦ, Pa
  std::vector<double> residuals; // t_i − (a·s_i + b), Pa, in input order
  double r_squared = 1.0;        // 1 − SSR/SST; 1 when all t are equal (then SSR = SST = 0)
};

/// Fits the envelope to `peaks`. Throws std::invalid_argument, naming the problem, for
/// fewer than two states, a non-finite stress, σ1 < σ3, all states at one mean stress s
/// (slope undefined), or a slope with |a| ≥ 1 (no angle has sinΦ = a).
EnvelopeFit fit_mohr_coulomb(const std::vector<PeakState>& peaks);

/// Cohesion with the friction angle fixed (e.g. to the dry value: the paper finds Φ
/// independent of the saturation and reads its cohesion this way).
struct FixedPhiFit {
  std::size_t n = 0;
  std::size_t dof = 0;  // n − 1
  double phi_deg = 0.0; // as given
  double c = 0.0;       // Pa
  // false for exactly one point: c is then determined exactly, c_se is left at 0.
  bool has_uncertainty = false;
  double c_se = 0.0;             // Pa
  std::vector<double> residuals; // t_i − (s_i·sinΦ + c·cosΦ), Pa; they sum to zero
};

/// c = mean(t_i − s_i·sinΦ)/cosΦ, the least-squares cohesion for a given Φ, with its
/// standard error sd(t − s·sinΦ)/(√n·cosΦ). Throws std::invalid_argument for no states,
/// a non-finite stress, σ1 < σ3, or Φ outside [0°, 90°).
FixedPhiFit fit_cohesion_fixed_phi(const std::vector<PeakState>& peaks, double phi_deg);

} // namespace pendular::post
