// One liquid-bridge configuration and the solver settings, dimensionless by the larger
// radius R2 (DESIGN.md, "Conventions"): r = R2/R1 >= 1, u* = Δu·R2/γ, θ the contact angle.
#pragma once

#include <string>

namespace pendular::bridge {

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double deg = pi / 180.0; ///< one degree in radians

/// Largest radius ratio accepted. Beyond ~1e3 the small sphere is a point for the large one and
/// the profile spans eight decades of length; nothing in the DEM needs it.
inline constexpr double max_radius_ratio = 1000.0;
/// Largest u* accepted: the bridge at contact then has a filling angle ~ sqrt(2/u*) ≈ 0.08°.
inline constexpr double max_suction_star = 1e6;
/// Largest contact angle a bridge table (and so the DEM's capillary law, and the scene key
/// capillary.contact_angle_deg) accepts: the table covers θ in [0°, 89°]. Up to θ = 89° the
/// exact solver finds the rupture and the whole stable branch at every (r, u*) of the domain
/// (r in [1, 1000], u* in [0, 1e6]; docs/bridge.md §4.5). Closer to 90° the filling angles are
/// bounded by δ1 + δ2 < 180° − 2θ and the solver's limit varies with (r, u*): lowest at r = 1,
/// u* <= 1 (89.43°), rising with u* and r (89.82° at r = 1.5, u* = 14).
inline constexpr double max_table_contact_angle_deg = 89.0;

struct BridgeCase {
  double radius_ratio = 1.0;  ///< r = R2/R1, in [1, max_radius_ratio]
  double suction_star = 0.0;  ///< u* = Δu·R2/γ, in [0, max_suction_star]; 0 = zero pressure
  double contact_angle = 0.0; ///< θ in radians, in [0, π/2)
};

/// Accuracy and work bounds of one profile integration.
struct SolverOptions {
  /// Local error tolerance of the Dormand-Prince 5(4) integrator, relative to the natural length
  /// scale of the profile (its meridional radius of curvature) and absolute on the tangent angle.
  double tolerance = 1e-10;
  int max_steps = 20000; ///< steps per profile; more means "no bridge", never a hang
};

/// Empty if valid, else a message naming the quantity, its value and the accepted range.
std::string validate(const BridgeCase& c);
std::string validate(const SolverOptions& o);

} // namespace pendular::bridge
